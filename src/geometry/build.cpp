#include "fuzzyforce/geometry/build.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <list>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <string>

#include "fuzzyforce/core/error.hpp"
#include "fuzzyforce/core/registry.hpp"
#include "fuzzyforce/geometry/heightfield.hpp"
#include "fuzzyforce/geometry/registry.hpp"
#include "fuzzyforce/geometry/mesh.hpp"
#include "fuzzyforce/geometry/surface3d.hpp"

namespace fuzzyforce {

namespace {

// the planar surfaces take 2-D points and directions
Eigen::Vector2d planar(const std::vector<double>& v, const char* key) {
  if (v.size() != 2) {
    throw std::invalid_argument(std::string("surface.") + key + ": expected 2 values, got " +
                                std::to_string(v.size()));
  }
  return {v[0], v[1]};
}

// the surfaces of a 3-D task take 3-D points and directions
Eigen::Vector3d spatial(const std::vector<double>& v, const char* key) {
  if (v.size() != 3) {
    throw std::invalid_argument(std::string("surface.") + key + ": expected 3 values, got " +
                                std::to_string(v.size()));
  }
  return {v[0], v[1], v[2]};
}

// a surface read from spec.file: a reader's message ("PATH[:LINE]: ...", the readers name the
// file themselves) or a factory's (the file stands in for the factory's name) as surface.file's
template <class Read, class Build>
std::unique_ptr<Surface> from_file(const SurfaceSpec& spec, Read read, Build build) {
  constexpr const char* kKey = "surface.file";
  if (spec.file.empty()) throw SpecError(kKey, "expected a file path, got an empty string");
  const auto data = [&] {
    try {
      return read(spec.file);
    } catch (const std::invalid_argument& e) {
      throw SpecError(kKey, e.what());
    }
  }();
  try {
    return build(data);
  } catch (const SpecError& e) {
    throw SpecError(kKey, spec.file + ": " + e.message());
  } catch (const std::invalid_argument& e) {
    throw SpecError(kKey, spec.file + ": " + e.what());
  }
}

// what decides a surface read from a file: every field of the spec, and the file's size and
// modification time (a file rewritten in place is read again)
struct FileSurfaceKey {
  SurfaceSpec spec;
  std::uintmax_t size = 0;
  std::filesystem::file_time_type modified;
  bool operator==(const FileSurfaceKey&) const = default;
};

class FileSurfaceCache {
 public:
  template <class Build>
  std::shared_ptr<const Surface> get(const SurfaceSpec& spec, Build build) {
    std::error_code ec;
    FileSurfaceKey key{spec, std::filesystem::file_size(spec.file, ec), {}};
    if (!ec) key.modified = std::filesystem::last_write_time(spec.file, ec);
    if (ec) return build();  // the reader says what is wrong with the file
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      for (auto it = entries_.begin(); it != entries_.end(); ++it) {
        if (it->first == key) {
          entries_.splice(entries_.begin(), entries_, it);  // most recently used first
          return it->second;
        }
      }
    }
    // built outside the lock (two threads may build the same file once each; both results are
    // equal)
    std::shared_ptr<const Surface> surface = build();
    const std::lock_guard<std::mutex> lock(mutex_);
    entries_.emplace_front(std::move(key), surface);
    if (entries_.size() > static_cast<std::size_t>(kSurfaceCacheSize)) entries_.pop_back();
    return surface;
  }

 private:
  std::mutex mutex_;
  std::list<std::pair<FileSurfaceKey, std::shared_ptr<const Surface>>> entries_;
};

FileSurfaceCache& file_surfaces() {
  static FileSurfaceCache cache;
  return cache;
}

}  // namespace

namespace {

using schema::Field;
using schema::Reader;

// points and directions: 2 values for the curves of a planar task, 3 for the surfaces
constexpr std::size_t kPlane = 2;
constexpr std::size_t kSpace = 3;
// largest workpiece file read (a heightfield CSV, an STL mesh; the readers have the same bounds
// and check them again)
constexpr std::uintmax_t kMaxWorkpieceBytes = std::uintmax_t{128} << 20;

std::vector<double> point(const Reader& r, const Field& f, std::string_view key, std::size_t dim) {
  return r.numbers(r.child(f, key), dim, schema::any_number("m"));
}

std::string joined(const std::vector<double>& v) { return fmt::format("{}", fmt::join(v, ", ")); }
std::string file_name(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

std::deque<SurfaceKind> builtin_kinds() {
  using S = SurfaceSpec;
  std::deque<SurfaceKind> k;
  k.push_back({"circle", "a circle (the paper's workpiece)", 2, {"center", "radius", "solid"},
               [](const Reader& r, const Field& f, S& s) {
                 s.center = point(r, f, "center", kPlane);
                 s.radius = r.number(r.child(f, "radius"), schema::positive("m"));
               },
               [](const S& s) {
                 return make_circle(planar(s.center, "center"), s.radius, s.solid);
               },
               [](const S& s) {
                 return fmt::format("circle, centre ({}), radius {} m", joined(s.center), s.radius);
               }});
  k.push_back({"line", "a straight line through a point", 2, {"point", "normal", "solid"},
               [](const Reader& r, const Field& f, S& s) {
                 s.point = point(r, f, "point", kPlane);
                 s.normal = r.nonzero_vector(r.child(f, "normal"), kPlane, "");
               },
               [](const S& s) {
                 return make_line(planar(s.point, "point"), planar(s.normal, "normal"), s.solid);
               },
               [](const S& s) {
                 return fmt::format("line through ({}), outward normal ({})", joined(s.point),
                                    joined(s.normal));
               }});
  k.push_back({"ellipse", "an ellipse of given semi-axes, turned by an angle", 2,
               {"center", "semi_axes", "angle", "solid"},
               [](const Reader& r, const Field& f, S& s) {
                 s.center = point(r, f, "center", kPlane);
                 s.semi_axes = r.numbers(r.child(f, "semi_axes"), kPlane, schema::positive("m"));
                 s.angle = r.number(r.child(f, "angle"), schema::any_number("rad"));
               },
               [](const S& s) {
                 return make_ellipse(planar(s.center, "center"), planar(s.semi_axes, "semi_axes"),
                                     s.angle, s.solid);
               },
               [](const S& s) {
                 return fmt::format("ellipse, centre ({}), semi-axes {} m and {} m, angle {} rad",
                                    joined(s.center), s.semi_axes[0], s.semi_axes[1], s.angle);
               }});
  k.push_back({"plane", "a plane through a point", 3, {"point", "normal", "solid"},
               [](const Reader& r, const Field& f, S& s) {
                 s.point = point(r, f, "point", kSpace);
                 s.normal = r.nonzero_vector(r.child(f, "normal"), kSpace, "");
               },
               [](const S& s) {
                 return make_plane(spatial(s.point, "point"), spatial(s.normal, "normal"), s.solid);
               },
               [](const S& s) {
                 return fmt::format("plane through ({}), outward normal ({})", joined(s.point),
                                    joined(s.normal));
               }});
  k.push_back({"sphere", "a sphere", 3, {"center", "radius", "solid"},
               [](const Reader& r, const Field& f, S& s) {
                 s.center = point(r, f, "center", kSpace);
                 s.radius = r.number(r.child(f, "radius"), schema::positive("m"));
               },
               [](const S& s) {
                 return make_sphere(spatial(s.center, "center"), s.radius, s.solid);
               },
               [](const S& s) {
                 return fmt::format("sphere, centre ({}), radius {} m", joined(s.center), s.radius);
               }});
  k.push_back({"cylinder", "an infinite circular cylinder about an axis", 3,
               {"point", "axis", "radius", "solid"},
               [](const Reader& r, const Field& f, S& s) {
                 s.point = point(r, f, "point", kSpace);
                 s.axis = r.nonzero_vector(r.child(f, "axis"), kSpace, "");
                 s.radius = r.number(r.child(f, "radius"), schema::positive("m"));
               },
               [](const S& s) {
                 return make_cylinder(spatial(s.point, "point"), spatial(s.axis, "axis"), s.radius,
                                      s.solid);
               },
               [](const S& s) {
                 return fmt::format("cylinder, axis through ({}) along ({}), radius {} m",
                                    joined(s.point), joined(s.axis), s.radius);
               }});
  k.push_back({"heightfield", "heights on a regular grid (CSV), a bicubic spline between nodes", 3,
               {"file", "origin", "spacing", "solid"},
               [](const Reader& r, const Field& f, S& s) {
                 s.file = schema::read_file_path(r, r.child(f, "file"), "a CSV grid of heights",
                                                 kMaxWorkpieceBytes);
                 s.origin = point(r, f, "origin", kSpace);
                 s.spacing = r.numbers(r.child(f, "spacing"), 2, schema::positive("m"));
               },
               [](const S& spec) -> std::shared_ptr<const Surface> {
                 const Eigen::Vector3d origin = spatial(spec.origin, "origin");
                 if (spec.spacing.size() != 2) {
                   throw std::invalid_argument("surface.spacing: expected 2 values, got " +
                                               std::to_string(spec.spacing.size()));
                 }
                 const Eigen::Vector2d spacing(spec.spacing[0], spec.spacing[1]);
                 return file_surfaces().get(spec, [&] {
                   return from_file(spec, read_height_csv, [&](const HeightGrid& grid) {
                     return make_heightfield(grid, origin, spacing, spec.solid);
                   });
                 });
               },
               [](const S& s) {
                 return fmt::format("heightfield {}, node (0, 0) at ({}), spacing ({}) m",
                                    file_name(s.file), joined(s.origin), joined(s.spacing));
               }});
  k.push_back({"mesh", "a closed triangle mesh (STL, binary or ASCII)", 3,
               {"file", "scale", "origin", "solid", "crease_angle"},
               [](const Reader& r, const Field& f, S& s) {
                 s.file = schema::read_file_path(r, r.child(f, "file"), "an STL file",
                                                 kMaxWorkpieceBytes);
                 s.scale = r.number_or(r.child(f, "scale"), schema::positive("m per file unit"),
                                       s.scale);
                 s.crease_angle =
                     r.number_or(r.child(f, "crease_angle"),
                                 schema::between(0.0, true, 180.0, false, "deg", ""), s.crease_angle);
                 const Field origin = r.child(f, "origin");
                 if (origin.node) s.origin = point(r, f, "origin", kSpace);
               },
               [](const S& spec) -> std::shared_ptr<const Surface> {
                 const Eigen::Vector3d origin = spatial(spec.origin, "origin");
                 if (!(spec.scale > 0.0) || !std::isfinite(spec.scale)) {
                   throw std::invalid_argument(
                       "surface.scale: expected a positive finite number, got " +
                       std::to_string(spec.scale));
                 }
                 if (!(spec.crease_angle > 0.0 && spec.crease_angle <= 180.0)) {
                   throw std::invalid_argument(
                       "surface.crease_angle: expected degrees in (0, 180], got " +
                       std::to_string(spec.crease_angle));
                 }
                 return file_surfaces().get(spec, [&] {
                   return from_file(spec, read_stl, [&](const TriangleSoup& soup) {
                     return make_mesh(soup, spec.solid, spec.scale, origin,
                                      spec.crease_angle * std::numbers::pi / 180.0);
                   });
                 });
               },
               [](const S& s) {
                 return fmt::format("mesh {}, scale {}, offset ({}) m", file_name(s.file), s.scale,
                                    joined(s.origin));
               }});
  return k;
}

Registry<SurfaceKind>& kinds() {
  static Registry<SurfaceKind> rows(builtin_kinds());
  return rows;
}

}  // namespace

const std::deque<SurfaceKind>& surface_kinds() { return kinds().rows(); }

const SurfaceKind* find_surface_kind(std::string_view name) { return kinds().find(name); }

void register_surface_kind(SurfaceKind kind) {
  constexpr std::string_view kWho = "register_surface_kind";
  kinds().check_name(kWho, "surface", kind.name);
  if (kind.space != 2 && kind.space != 3) {
    kinds().refuse(kWho, "space 2 (a planar curve) or 3 (a surface)", kind.name);
  }
  if (!kind.read || !kind.build) kinds().refuse(kWho, "a row with a reader and a builder", kind.name);
  kinds().add(std::move(kind));
}

std::string surface_kind_list(std::string_view last_separator) {
  return kinds().names(last_separator);
}

std::shared_ptr<const Surface> make_surface(const SurfaceSpec& spec) {
  const SurfaceKind* kind = find_surface_kind(spec.type);
  if (kind == nullptr) {
    throw std::invalid_argument("surface.type: expected " + surface_kind_list() + ", got " +
                                spec.type);
  }
  return kind->build(spec);
}

}  // namespace fuzzyforce
