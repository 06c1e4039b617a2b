#include "fuzzyforce/geometry/build.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <list>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <string>

#include "fuzzyforce/core/error.hpp"
#include "fuzzyforce/geometry/heightfield.hpp"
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

std::shared_ptr<const Surface> make_surface(const SurfaceSpec& spec) {
  if (spec.type == "circle") return make_circle(planar(spec.center, "center"), spec.radius, spec.solid);
  if (spec.type == "line") {
    return make_line(planar(spec.point, "point"), planar(spec.normal, "normal"), spec.solid);
  }
  if (spec.type == "ellipse") {
    return make_ellipse(planar(spec.center, "center"), planar(spec.semi_axes, "semi_axes"),
                        spec.angle, spec.solid);
  }
  if (spec.type == "plane") {
    return make_plane(spatial(spec.point, "point"), spatial(spec.normal, "normal"), spec.solid);
  }
  if (spec.type == "sphere") {
    return make_sphere(spatial(spec.center, "center"), spec.radius, spec.solid);
  }
  if (spec.type == "cylinder") {
    return make_cylinder(spatial(spec.point, "point"), spatial(spec.axis, "axis"), spec.radius,
                         spec.solid);
  }
  if (spec.type == "heightfield") {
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
  }
  if (spec.type == "mesh") {
    const Eigen::Vector3d origin = spatial(spec.origin, "origin");
    if (!(spec.scale > 0.0) || !std::isfinite(spec.scale)) {
      throw std::invalid_argument("surface.scale: expected a positive finite number, got " +
                                  std::to_string(spec.scale));
    }
    if (!(spec.crease_angle > 0.0 && spec.crease_angle <= 180.0)) {
      throw std::invalid_argument("surface.crease_angle: expected degrees in (0, 180], got " +
                                  std::to_string(spec.crease_angle));
    }
    return file_surfaces().get(spec, [&] {
      return from_file(spec, read_stl, [&](const TriangleSoup& soup) {
        return make_mesh(soup, spec.solid, spec.scale, origin,
                         spec.crease_angle * std::numbers::pi / 180.0);
      });
    });
  }
  throw std::invalid_argument(
      "surface.type: expected circle, line, ellipse, plane, sphere, cylinder, heightfield or "
      "mesh, got " +
      spec.type);
}

}  // namespace fuzzyforce
