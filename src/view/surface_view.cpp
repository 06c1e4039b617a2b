// The workpiece drawn for the run viewer: each built-in kind from its spec, any other kind (one
// registered from outside the library) sampled through its closest-point query.
#include "surface_view.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <vector>

#include "fuzzyforce/geometry/build.hpp"
#include "fuzzyforce/geometry/heightfield.hpp"
#include "fuzzyforce/geometry/mesh.hpp"
#include "fuzzyforce/view/json.hpp"

namespace fuzzyforce::view::detail {

void append_point(std::string& out, const Eigen::Vector3d& p, int n) {
  for (int i = 0; i < n; ++i) {
    if (out.back() != '[') out += ',';
    out += json_number(p[i]);
  }
}

namespace {

constexpr std::size_t kMaxMeshTriangles = 200000;

// a triangle soup for three.js: positions (x y z per vertex), indices (3 per triangle)
struct Soup {
  std::vector<double> positions;
  std::vector<double> indices;
  int vertex(const Eigen::Vector3d& p) {
    positions.insert(positions.end(), {p.x(), p.y(), p.z()});
    return static_cast<int>(positions.size() / 3 - 1);
  }
  void tri(int a, int b, int c) { indices.insert(indices.end(), {double(a), double(b), double(c)}); }
  // a grid of (nu + 1) x (nv + 1) vertices from f(u, v), u, v in [0, 1]
  template <class F>
  void grid(int nu, int nv, F&& f) {
    const int first = static_cast<int>(positions.size() / 3);
    for (int j = 0; j <= nv; ++j) {
      for (int i = 0; i <= nu; ++i) vertex(f(double(i) / nu, double(j) / nv));
    }
    for (int j = 0; j < nv; ++j) {
      for (int i = 0; i < nu; ++i) {
        const int a = first + j * (nu + 1) + i, b = a + 1, c = a + nu + 1, d = c + 1;
        tri(a, b, d);
        tri(a, d, c);
      }
    }
  }
};

void tangent_basis(const Eigen::Vector3d& n, Eigen::Vector3d& u, Eigen::Vector3d& v) {
  u = (std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY()).cross(n).normalized();
  v = n.cross(u);
}

Eigen::Vector3d vec3(const std::vector<double>& v) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < std::min<std::size_t>(3, v.size()); ++i) p[static_cast<Eigen::Index>(i)] = v[i];
  return p;
}

// {"kind":"mesh","type":..,"positions":[..],"indices":[..]}
std::string mesh_json(const std::string& type, const Soup& soup) {
  std::string out = "{\"kind\":\"mesh\",\"type\":" + json_string(type);
  out += ",\"positions\":" + json_numbers(soup.positions);
  out += ",\"indices\":[";
  for (std::size_t i = 0; i < soup.indices.size(); ++i) {
    if (i > 0) out += ',';
    out += fmt::format("{}", static_cast<long>(soup.indices[i]));
  }
  return out + "]}";
}

// A kind the viewer has no drawing of (one registered from outside the library,
// geometry/registry.hpp): the surface sampled through its own closest-point query, around the
// region `box`: 2-D, the closest points of a ring of 360 points about the box's centre (a
// polyline); 3-D, of a 48 x 48 grid on the tangent plane at the centre's closest point.
std::string sampled_surface_json(const SurfaceSpec& s, const Box& box, double pad) {
  const auto surface = make_surface(s);
  const int dim = surface->dim();
  SurfaceQuery q = make_surface_query(dim);
  const Eigen::Vector3d c = box.center();
  auto closest = [&](const Eigen::Vector3d& p) {
    VectorX x(dim);
    for (int i = 0; i < dim; ++i) x[i] = p[i];
    surface->query(x, q);
    Eigen::Vector3d out = Eigen::Vector3d::Zero();
    for (int i = 0; i < dim; ++i) out[i] = q.closest[i];
    return out;
  };
  if (dim == 2) {
    std::string out = "{\"kind\":\"curve\",\"solid\":";
    out += s.solid == Solid::kInside ? "\"inside\"" : "\"outside\"";
    out += ",\"closed\":false,\"points\":[";
    const int k = 360;
    for (int i = 0; i < k; ++i) {
      const double a = 2.0 * M_PI * i / k;
      append_point(out, closest(c + 2.0 * pad * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0)), 2);
    }
    return out + "]}";
  }
  const Eigen::Vector3d o = closest(c);
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) n[i] = q.normal[i];
  Eigen::Vector3d u, v;
  tangent_basis(n, u, v);
  Soup soup;
  soup.grid(48, 48, [&](double a, double b) {
    return closest(o + (2 * a - 1) * pad * u + (2 * b - 1) * pad * v);
  });
  return mesh_json(s.type, soup);
}

}  // namespace

std::string surface_json(const SurfaceSpec& s, const Box& box) {
  const double pad = std::max(0.1, 0.6 * box.size());
  const Eigen::Vector3d c = box.center();
  static const std::set<std::string> kDrawn{"circle",   "ellipse",     "line", "plane", "sphere",
                                            "cylinder", "heightfield", "mesh"};
  if (kDrawn.count(s.type) == 0) return sampled_surface_json(s, box, pad);
  if (s.type == "circle" || s.type == "ellipse" || s.type == "line") {
    std::string out = "{\"kind\":\"curve\",\"solid\":";
    out += s.solid == Solid::kInside ? "\"inside\"" : "\"outside\"";
    out += ",\"closed\":";
    out += s.type == "line" ? "false" : "true";
    out += ",\"points\":[";
    const Eigen::Vector3d ctr = vec3(s.center);
    if (s.type == "line") {
      Eigen::Vector3d n = vec3(s.normal).normalized(), p = vec3(s.point);
      const Eigen::Vector3d t(-n.y(), n.x(), 0.0);
      const double along = t.dot(c - p);
      append_point(out, p + (along - 2 * pad) * t, 2);
      append_point(out, p + (along + 2 * pad) * t, 2);
    } else {
      const int k = 240;
      for (int i = 0; i < k; ++i) {
        const double a = 2.0 * M_PI * i / k;
        Eigen::Vector3d p;
        if (s.type == "circle") {
          p = ctr + s.radius * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
        } else {
          const double ca = std::cos(s.angle), sa = std::sin(s.angle);
          const double ex = s.semi_axes[0] * std::cos(a), ey = s.semi_axes[1] * std::sin(a);
          p = ctr + Eigen::Vector3d(ca * ex - sa * ey, sa * ex + ca * ey, 0.0);
        }
        append_point(out, p, 2);
      }
    }
    return out + "]}";
  }
  Soup soup;
  if (s.type == "plane") {
    const Eigen::Vector3d n = vec3(s.normal).normalized(), p = vec3(s.point);
    Eigen::Vector3d u, v;
    tangent_basis(n, u, v);
    const Eigen::Vector3d o = c - n.dot(c - p) * n;
    soup.grid(1, 1, [&](double a, double b) { return Eigen::Vector3d(o + (2 * a - 1) * pad * u + (2 * b - 1) * pad * v); });
  } else if (s.type == "sphere") {
    const Eigen::Vector3d ctr = vec3(s.center);
    soup.grid(48, 24, [&](double a, double b) {
      const double th = M_PI * b, ph = 2 * M_PI * a;
      return Eigen::Vector3d(ctr + s.radius * Eigen::Vector3d(std::sin(th) * std::cos(ph),
                                                               std::sin(th) * std::sin(ph), std::cos(th)));
    });
  } else if (s.type == "cylinder") {
    const Eigen::Vector3d ax = vec3(s.axis).normalized(), p = vec3(s.point);
    Eigen::Vector3d u, v;
    tangent_basis(ax, u, v);
    const double mid = ax.dot(c - p), half = std::max(pad, 0.5 * (box.hi - box.lo).norm() + 0.05);
    soup.grid(64, 1, [&](double a, double b) {
      const double ph = 2 * M_PI * a;
      return Eigen::Vector3d(p + (mid + (2 * b - 1) * half) * ax +
                             s.radius * (std::cos(ph) * u + std::sin(ph) * v));
    });
  } else if (s.type == "heightfield") {
    const auto surface = make_surface(s);
    const auto* hf = dynamic_cast<const Heightfield*>(surface.get());
    const HeightGrid g = read_height_csv(s.file);
    const double x0 = s.origin[0], y0 = s.origin[1];
    const double x1 = x0 + s.spacing[0] * (g.columns - 1), y1 = y0 + s.spacing[1] * (g.rows - 1);
    const int nu = std::min(g.columns - 1, 120), nv = std::min(g.rows - 1, 120);
    soup.grid(nu, nv, [&](double a, double b) {
      const double x = x0 + a * (x1 - x0), y = y0 + b * (y1 - y0);
      return Eigen::Vector3d(x, y, hf != nullptr ? hf->height(x, y).z : s.origin[2]);
    });
  } else if (s.type == "mesh") {
    const auto surface = make_surface(s);
    const auto* mesh = dynamic_cast<const TriangleMesh*>(surface.get());
    if (mesh != nullptr && mesh->triangles().size() <= kMaxMeshTriangles) {
      for (const auto& v : mesh->vertices()) soup.vertex(v);
      for (const auto& t : mesh->triangles()) soup.tri(t[0], t[1], t[2]);
    }
  }
  return mesh_json(s.type, soup);
}

}  // namespace fuzzyforce::view::detail
