/// \file mesh.cpp
/// The triangle mesh surface: welding, the watertight checks, pseudo-normals, the AABB tree and
/// the closest-triangle query (mesh.hpp has the conventions).

#include "fuzzyforce/geometry/mesh.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <tuple>
#include <unordered_map>

#include "frame3d.hpp"

namespace fuzzyforce {

namespace {

using geometry_detail::fill_frame;
using geometry_detail::fill_invalid3;
using geometry_detail::tangent_frame;

/// Corners nearer than this fraction of the bounding-box diagonal are one vertex (float32
/// coordinates written twice agree to about 6e-8 of their size).
constexpr double kWeldTolerance = 1e-7;
/// A triangle whose |(b - a) x (c - a)| is below this fraction of its longest edge squared has
/// collinear corners (its normal would be noise).
constexpr double kMinSine = 1e-12;
/// Two face normals (or a vertex's weighted sum) shorter than this when added: folded flat.
constexpr double kMinPseudoNormal = 1e-9;
/// Triangles per leaf of the tree.
constexpr int kLeafSize = 4;
/// Depth bound of the tree; a median split gives log2(n / kLeafSize) + 1 (22 for
/// kMaxMeshTriangles).
constexpr int kMaxTreeDepth = 60;
/// Size of the traversal stack: one pending sibling a level and the root.
constexpr int kStackSize = kMaxTreeDepth + 2;
/// |p - c| below this fraction of the mesh's size (and coordinates) is on the surface.
constexpr double kOnSurface = 1e-12;

/// Where the closest point of a triangle lies: its interior, an edge (slot k: corner k to corner
/// k + 1) or a corner.
enum Feature : int { kFace = 0, kVertex0 = 1, kEdge0 = 4 };

/// Closest point of the triangle (a, b, c) to p by the Voronoi regions of its corners, edges and
/// face (the barycentric region tests of Ericson, "Real-Time Collision Detection", 5.1.5).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                    int& feature) noexcept {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) {
    feature = kVertex0;
    return a;
  }
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) {
    feature = kVertex0 + 1;
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    feature = kEdge0;
    return a + (d1 / (d1 - d3)) * ab;
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) {
    feature = kVertex0 + 2;
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    feature = kEdge0 + 2;  // the edge c -> a
    return a + (d2 / (d2 - d6)) * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
    feature = kEdge0 + 1;
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  feature = kFace;
  const double scale = 1.0 / (va + vb + vc);
  return a + ab * (vb * scale) + ac * (vc * scale);
}

double box_distance2(const Eigen::Vector3d& p, const Eigen::Vector3d& lo,
                     const Eigen::Vector3d& hi) noexcept {
  double s = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double t = std::max({lo[a] - p[a], 0.0, p[a] - hi[a]});
    s += t * t;
  }
  return s;
}

std::string show_point(const Eigen::Vector3d& v) {
  return fmt::format("({:.6g}, {:.6g}, {:.6g})", v.x(), v.y(), v.z());
}

struct CellKey {
  std::int64_t x, y, z;
  bool operator==(const CellKey&) const = default;
};
struct CellHash {
  std::size_t operator()(const CellKey& k) const noexcept {
    std::uint64_t h = static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(k.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(k.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};

/// One traversal of an edge: from vertex `from` to `to`, by slot `slot` of triangle `tri`.
struct EdgeUse {
  int lo, hi;  // the vertices, sorted
  int tri, slot;
  bool forward;  // from == lo
};

[[noreturn]] void refuse(const std::string& message) {
  throw SpecError("make_mesh", message);
}

}  // namespace

TriangleMesh::TriangleMesh(const TriangleSoup& soup, Solid solid, double scale,
                           const Eigen::Vector3d& offset, double crease_angle)
    : side_(solid == Solid::kInside ? 1.0 : -1.0) {
  geometry_detail::require_solid3("make_mesh", solid);
  geometry_detail::require_positive3("make_mesh", "scale", scale);
  geometry_detail::require_finite3("make_mesh", "offset", offset);
  if (!(crease_angle > 0.0 && crease_angle <= std::numbers::pi)) {
    refuse(fmt::format("expected a crease angle in (0, pi] rad, found {}", crease_angle));
  }
  // a point of the mesh in the soup's own coordinates, for messages
  const auto show = [&](const Eigen::Vector3d& x) { return show_point((x - offset) / scale); };
  const auto placed = [&](const Eigen::Vector3d& v) -> Eigen::Vector3d {
    return scale * v + offset;
  };
  const long count = static_cast<long>(soup.triangles.size());
  if (count < 4 || count > kMaxMeshTriangles) {
    refuse(fmt::format("expected a closed mesh of 4 to {} triangles, found {}", kMaxMeshTriangles,
                       count));
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (long t = 0; t < count; ++t) {
    for (const Eigen::Vector3d& v : soup.triangles[static_cast<std::size_t>(t)]) {
      if (!v.allFinite()) {
        refuse(fmt::format("expected finite vertex coordinates, found {} on triangle {}",
                           show_point(v), t + 1));
      }
      lo = lo.cwiseMin(placed(v));
      hi = hi.cwiseMax(placed(v));
    }
  }
  const double diagonal = (hi - lo).norm();
  if (!(diagonal > 0.0) || !std::isfinite(diagonal)) {
    refuse(fmt::format("expected a mesh of finite nonzero size, found a bounding box from {} to {}",
                       show(lo), show(hi)));
  }

  // weld: each corner joins the lowest-numbered vertex within the tolerance, looked up in the
  // 27 cells of a grid of the tolerance's size around it
  const double tolerance = kWeldTolerance * diagonal;
  std::unordered_map<CellKey, std::vector<int>, CellHash> cells;
  std::vector<int> file_index;  // 1-based triangle number in the file, for messages
  for (long t = 0; t < count; ++t) {
    std::array<int, 3> ids{};
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d v =
          placed(soup.triangles[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)]);
      const Eigen::Vector3d g = (v - lo) / tolerance;
      const CellKey key{static_cast<std::int64_t>(std::floor(g.x())),
                        static_cast<std::int64_t>(std::floor(g.y())),
                        static_cast<std::int64_t>(std::floor(g.z()))};
      int found = -1;
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dz = -1; dz <= 1; ++dz) {
            const auto it = cells.find({key.x + dx, key.y + dy, key.z + dz});
            if (it == cells.end()) continue;
            for (int id : it->second) {
              if ((vertices_[static_cast<std::size_t>(id)] - v).norm() <= tolerance &&
                  (found < 0 || id < found)) {
                found = id;
              }
            }
          }
        }
      }
      if (found < 0) {
        found = static_cast<int>(vertices_.size());
        vertices_.push_back(v);
        cells[key].push_back(found);
      }
      ids[static_cast<std::size_t>(k)] = found;
    }
    // a sliver whose corners welded together has no area and no edges of its own: dropped
    if (ids[0] == ids[1] || ids[1] == ids[2] || ids[2] == ids[0]) continue;
    tris_.push_back(ids);
    file_index.push_back(static_cast<int>(t + 1));
  }
  const auto corner = [&](std::size_t t, int k) -> const Eigen::Vector3d& {
    return vertices_[static_cast<std::size_t>(tris_[t][static_cast<std::size_t>(k)])];
  };
  const std::size_t n = tris_.size();
  if (n < 4) {
    refuse(
        fmt::format("expected a closed mesh of at least 4 triangles, found {} after welding "
                    "corners within {:.3g} m",
                    n, tolerance));
  }

  // face normals and the enclosed volume (the divergence theorem over the oriented faces)
  face_normal_.resize(n);
  volume_ = 0.0;
  for (std::size_t t = 0; t < n; ++t) {
    const Eigen::Vector3d& a = corner(t, 0);
    const Eigen::Vector3d& b = corner(t, 1);
    const Eigen::Vector3d& c = corner(t, 2);
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    const double longest =
        std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    const double length = cross.norm();
    if (!(length > kMinSine * longest)) {
      refuse(
          fmt::format("expected triangles of nonzero area, found triangle {} with collinear "
                      "corners {}, {}, {}",
                      file_index[t], show(a), show(b), show(c)));
    }
    face_normal_[t] = cross / length;
    volume_ += a.dot(b.cross(c)) / 6.0;
  }
  if (volume_ < 0.0) {
    // inside out as a whole: reverse every triangle
    for (std::size_t t = 0; t < n; ++t) {
      std::swap(tris_[t][1], tris_[t][2]);
      face_normal_[t] = -face_normal_[t];
    }
    volume_ = -volume_;
  }

  // every edge exactly twice, once each way
  std::vector<EdgeUse> uses;
  uses.reserve(3 * n);
  for (std::size_t t = 0; t < n; ++t) {
    for (int k = 0; k < 3; ++k) {
      const int from = tris_[t][static_cast<std::size_t>(k)];
      const int to = tris_[t][static_cast<std::size_t>((k + 1) % 3)];
      uses.push_back({std::min(from, to), std::max(from, to), static_cast<int>(t), k, from < to});
    }
  }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& a, const EdgeUse& b) {
    return std::tie(a.lo, a.hi, a.tri, a.slot) < std::tie(b.lo, b.hi, b.tri, b.slot);
  });
  // neighbour[t][k]: the triangle across edge slot k, and its slot for that edge
  std::vector<std::array<std::pair<int, int>, 3>> neighbour(n);
  long open = 0;
  std::size_t first_open = 0;
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) ++j;
    const EdgeUse& u = uses[i];
    const std::string where =
        fmt::format("from {} to {}", show(vertices_[static_cast<std::size_t>(u.lo)]),
                    show(vertices_[static_cast<std::size_t>(u.hi)]));
    if (j - i == 1) {
      if (open++ == 0) first_open = i;
    } else if (j - i > 2) {
      std::string list;
      for (std::size_t k = i; k < j; ++k) {
        list += fmt::format("{}{}", k > i ? ", " : "",
                            file_index[static_cast<std::size_t>(uses[k].tri)]);
      }
      refuse(
          fmt::format("expected a watertight mesh (every edge shared by exactly two "
                      "triangles), found the edge {} shared by {} triangles ({})",
                      where, j - i, list));
    } else {
      const EdgeUse& v = uses[i + 1];
      if (u.forward == v.forward) {
        refuse(fmt::format(
            "expected consistently oriented triangles (the two triangles of an edge traverse it "
            "in opposite directions), found triangles {} and {} both traversing the edge {} the "
            "same way",
            file_index[static_cast<std::size_t>(u.tri)],
            file_index[static_cast<std::size_t>(v.tri)], where));
      }
      neighbour[static_cast<std::size_t>(u.tri)][static_cast<std::size_t>(u.slot)] = {v.tri,
                                                                                      v.slot};
      neighbour[static_cast<std::size_t>(v.tri)][static_cast<std::size_t>(v.slot)] = {u.tri,
                                                                                      u.slot};
    }
    i = j;
  }
  if (open > 0) {
    const EdgeUse& u = uses[first_open];
    refuse(fmt::format(
        "expected a watertight mesh (every edge shared by exactly two triangles), found {} open "
        "edge{}, the first from {} to {} on triangle {} only",
        open, open == 1 ? "" : "s", show(vertices_[static_cast<std::size_t>(u.lo)]),
        show(vertices_[static_cast<std::size_t>(u.hi)]),
        file_index[static_cast<std::size_t>(u.tri)]));
  }

  // one fan around every vertex: walking from one triangle across the edges leaving the vertex
  // must visit all of its triangles
  std::vector<int> incident(vertices_.size(), 0), first(vertices_.size(), -1);
  for (std::size_t t = 0; t < n; ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::size_t v = static_cast<std::size_t>(tris_[t][static_cast<std::size_t>(k)]);
      ++incident[v];
      if (first[v] < 0) first[v] = static_cast<int>(t);
    }
  }
  for (std::size_t v = 0; v < vertices_.size(); ++v) {
    if (incident[v] == 0) continue;  // only on dropped slivers
    int t = first[v];
    int k = 0;
    while (tris_[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)] != static_cast<int>(v))
      ++k;
    int steps = 0;
    do {
      // the edge leaving v in t is slot k; across it v is the far end of the neighbour's slot
      const auto [nt, ns] = neighbour[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)];
      t = nt;
      k = (ns + 1) % 3;
      ++steps;
    } while (t != first[v] && steps <= incident[v]);
    if (steps != incident[v]) {
      refuse(
          fmt::format("expected one fan of triangles around each vertex, found the vertex {} "
                      "where separate sheets of the surface touch ({} of its {} triangles in "
                      "one fan)",
                      show(vertices_[v]), steps, incident[v]));
    }
  }

  // pseudo-normals: an edge's two faces weigh pi each, a vertex's faces their angle at it
  edge_normal_.resize(n);
  for (std::size_t t = 0; t < n; ++t) {
    for (int k = 0; k < 3; ++k) {
      const auto [nt, ns] = neighbour[t][static_cast<std::size_t>(k)];
      (void)ns;
      const Eigen::Vector3d sum = face_normal_[t] + face_normal_[static_cast<std::size_t>(nt)];
      const double length = sum.norm();
      if (!(length > kMinPseudoNormal)) {
        refuse(
            fmt::format("expected a solid of nonzero thickness, found triangles {} and {} "
                        "folded flat onto each other along the edge from {} to {}",
                        file_index[t], file_index[static_cast<std::size_t>(nt)], show(corner(t, k)),
                        show(corner(t, (k + 1) % 3))));
      }
      edge_normal_[t][static_cast<std::size_t>(k)] = sum / length;
    }
  }
  // each triangle's angle at each corner: the weights of the vertex and corner normals
  std::vector<std::array<double, 3>> angle(n);
  for (std::size_t t = 0; t < n; ++t) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e1 = corner(t, (k + 1) % 3) - corner(t, k);
      const Eigen::Vector3d e2 = corner(t, (k + 2) % 3) - corner(t, k);
      angle[t][static_cast<std::size_t>(k)] = std::atan2(e1.cross(e2).norm(), e1.dot(e2));
    }
  }
  vertex_normal_.assign(vertices_.size(), Eigen::Vector3d::Zero());
  for (std::size_t t = 0; t < n; ++t) {
    for (int k = 0; k < 3; ++k) {
      vertex_normal_[static_cast<std::size_t>(tris_[t][static_cast<std::size_t>(k)])] +=
          angle[t][static_cast<std::size_t>(k)] * face_normal_[t];
    }
  }
  for (std::size_t v = 0; v < vertices_.size(); ++v) {
    if (incident[v] == 0) continue;
    const double length = vertex_normal_[v].norm();
    if (!(length > kMinPseudoNormal)) {
      refuse(
          fmt::format("expected a solid of nonzero thickness, found the faces around vertex {} "
                      "folded onto each other",
                      show(vertices_[v])));
    }
    vertex_normal_[v] /= length;
  }

  // the smooth normal's corner normals: around each corner of each triangle, the angle-weighted
  // face normals of the fan reached from the triangle without crossing a crease (an edge whose
  // two faces' normals differ by more than crease_angle), the smoothing groups of a renderer
  const double cos_crease = std::cos(crease_angle);
  const auto weighted = [&](std::size_t t, int k) -> Eigen::Vector3d {
    return angle[t][static_cast<std::size_t>(k)] * face_normal_[t];
  };
  // one way around the vertex at corner k of t, adding each face reached before a crease;
  // forward crosses the edge leaving the vertex (slot c; in the neighbour the vertex is the far
  // end of its slot ns, so the next edge leaving it is slot ns + 1), backward the edge arriving
  // at it (slot c + 2; in the neighbour that edge is slot ns, leaving the vertex, its corner ns).
  // Returns true if the walk came back to t (no crease around the vertex)
  const auto walk = [&](std::size_t t, int k, bool forward, Eigen::Vector3d& sum) {
    const int faces = incident[static_cast<std::size_t>(tris_[t][static_cast<std::size_t>(k)])];
    std::size_t u = t;
    int c = k;
    for (int steps = 0; steps < faces; ++steps) {
      const auto [nt, ns] = neighbour[u][static_cast<std::size_t>(forward ? c : (c + 2) % 3)];
      if (face_normal_[u].dot(face_normal_[static_cast<std::size_t>(nt)]) < cos_crease) break;
      u = static_cast<std::size_t>(nt);
      c = forward ? (ns + 1) % 3 : ns;
      if (u == t) return true;
      sum += weighted(u, c);
    }
    return false;
  };
  corner_normal_.resize(n);
  for (std::size_t t = 0; t < n; ++t) {
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d sum = weighted(t, k);
      if (!walk(t, k, true, sum)) walk(t, k, false, sum);
      const double length = sum.norm();
      corner_normal_[t][static_cast<std::size_t>(k)] =
          length > kMinPseudoNormal ? Eigen::Vector3d(sum / length) : face_normal_[t];
    }
  }
  if (!(volume_ > 1e-12 * diagonal * diagonal * diagonal)) {
    refuse(fmt::format("expected a closed mesh enclosing a volume, found {:.3g} m^3", volume_));
  }

  // the tree over the triangles' centroids; the triangles are stored in its leaf order
  std::vector<Eigen::Vector3d> centroids(n);
  for (std::size_t t = 0; t < n; ++t)
    centroids[t] = (corner(t, 0) + corner(t, 1) + corner(t, 2)) / 3.0;
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  nodes_.reserve(2 * n / kLeafSize + 2);
  build(order, 0, static_cast<int>(n), 0, centroids);
  const auto permute = [&](auto& items) {
    auto sorted = items;
    for (std::size_t i = 0; i < n; ++i) sorted[i] = items[static_cast<std::size_t>(order[i])];
    items = std::move(sorted);
  };
  permute(tris_);
  permute(face_normal_);
  permute(edge_normal_);
  permute(corner_normal_);

  double edge_sum = 0.0;
  for (std::size_t t = 0; t < n; ++t) {
    for (int k = 0; k < 3; ++k) edge_sum += (corner(t, (k + 1) % 3) - corner(t, k)).norm();
  }
  min_radius_ = geometry_detail::kMinFocalFactor3 * edge_sum / (3.0 * static_cast<double>(n));
  on_surface_ = kOnSurface * (diagonal + lo.cwiseAbs().cwiseMax(hi.cwiseAbs()).maxCoeff());
}

int TriangleMesh::build(std::vector<int>& order, int begin, int end, int depth,
                        const std::vector<Eigen::Vector3d>& centroids) {
  if (depth > kMaxTreeDepth) refuse("internal error: the triangle tree is too deep");
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  Eigen::Vector3d clo = lo, chi = hi;
  for (int i = begin; i < end; ++i) {
    const std::size_t t = static_cast<std::size_t>(order[static_cast<std::size_t>(i)]);
    for (int k : tris_[t]) {
      lo = lo.cwiseMin(vertices_[static_cast<std::size_t>(k)]);
      hi = hi.cwiseMax(vertices_[static_cast<std::size_t>(k)]);
    }
    clo = clo.cwiseMin(centroids[t]);
    chi = chi.cwiseMax(centroids[t]);
  }
  nodes_[static_cast<std::size_t>(index)].lo = lo;
  nodes_[static_cast<std::size_t>(index)].hi = hi;
  if (end - begin <= kLeafSize) {
    nodes_[static_cast<std::size_t>(index)].first = begin;
    nodes_[static_cast<std::size_t>(index)].count = end - begin;
    return index;
  }
  // median split along the longest extent of the centroids (ties by triangle number)
  int axis = 0;
  const Eigen::Vector3d extent = chi - clo;
  if (extent.y() > extent[axis]) axis = 1;
  if (extent.z() > extent[axis]) axis = 2;
  const int mid = begin + (end - begin) / 2;
  std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                   [&](int a, int b) {
                     const double ca = centroids[static_cast<std::size_t>(a)][axis];
                     const double cb = centroids[static_cast<std::size_t>(b)][axis];
                     return ca < cb || (ca == cb && a < b);
                   });
  build(order, begin, mid, depth + 1, centroids);  // the left child is index + 1
  const int right = build(order, mid, end, depth + 1, centroids);
  nodes_[static_cast<std::size_t>(index)].first = right;
  nodes_[static_cast<std::size_t>(index)].count = 0;
  return index;
}

MeshHit TriangleMesh::closest(const Eigen::Vector3d& x) const noexcept {
  // nearest-first depth-first search; a box no nearer than the best triangle is skipped
  struct Pending {
    int node;
    double d2;
  };
  std::array<Pending, kStackSize> stack;
  int top = 0;
  stack[top++] = {0, box_distance2(x, nodes_[0].lo, nodes_[0].hi)};
  double best = std::numeric_limits<double>::infinity();
  int best_tri = 0;
  int best_feature = kFace;
  Eigen::Vector3d best_point = Eigen::Vector3d::Zero();
  while (top > 0) {
    const Pending item = stack[static_cast<std::size_t>(--top)];
    if (item.d2 >= best) continue;
    const Node& node = nodes_[static_cast<std::size_t>(item.node)];
    if (node.count > 0) {
      for (int t = node.first; t < node.first + node.count; ++t) {
        const std::array<int, 3>& tri = tris_[static_cast<std::size_t>(t)];
        int feature = kFace;
        const Eigen::Vector3d c =
            closest_on_triangle(x, vertex(tri[0]), vertex(tri[1]), vertex(tri[2]), feature);
        const double d2 = (x - c).squaredNorm();
        if (d2 < best) {
          best = d2;
          best_tri = t;
          best_feature = feature;
          best_point = c;
        }
      }
      continue;
    }
    const int left = item.node + 1;
    const int right = node.first;
    const double dl = box_distance2(x, nodes_[static_cast<std::size_t>(left)].lo,
                                    nodes_[static_cast<std::size_t>(left)].hi);
    const double dr = box_distance2(x, nodes_[static_cast<std::size_t>(right)].lo,
                                    nodes_[static_cast<std::size_t>(right)].hi);
    // the nearer child is searched first: pushed last
    const Pending near = dl <= dr ? Pending{left, dl} : Pending{right, dr};
    const Pending far = dl <= dr ? Pending{right, dr} : Pending{left, dl};
    if (far.d2 < best) stack[static_cast<std::size_t>(top++)] = far;
    if (near.d2 < best) stack[static_cast<std::size_t>(top++)] = near;
  }
  MeshHit hit;
  hit.triangle = best_tri;
  if (best_feature == kFace) {
    hit.feature = MeshHit::Feature::kFace;
  } else if (best_feature < kEdge0) {
    hit.feature = MeshHit::Feature::kVertex;
    hit.index = best_feature - kVertex0;
  } else {
    hit.feature = MeshHit::Feature::kEdge;
    hit.index = best_feature - kEdge0;
  }
  hit.point = best_point;
  hit.distance = std::sqrt(best);
  return hit;
}

Eigen::Vector3d TriangleMesh::smooth_normal_at(const MeshHit& hit) const noexcept {
  // Phong's interpolation: the barycentric coordinates of the closest point weigh the three
  // corner normals; on an edge it depends on that edge's two corners alone, which are the same
  // on both faces unless the edge or one of its ends is on a crease: continuous across every
  // smooth edge
  const std::size_t t = static_cast<std::size_t>(hit.triangle);
  const std::array<int, 3>& tri = tris_[t];
  const Eigen::Vector3d& a = vertex(tri[0]);
  const Eigen::Vector3d e1 = vertex(tri[1]) - a, e2 = vertex(tri[2]) - a, r = hit.point - a;
  const double d11 = e1.dot(e1), d12 = e1.dot(e2), d22 = e2.dot(e2);
  const double r1 = r.dot(e1), r2 = r.dot(e2);
  const double det = d11 * d22 - d12 * d12;  // > 0: no triangle of zero area is kept
  // the closest point lies on the triangle, so the coordinates are in [0, 1] up to rounding
  const double b1 = std::clamp((d22 * r1 - d12 * r2) / det, 0.0, 1.0);
  const double b2 = std::clamp((d11 * r2 - d12 * r1) / det, 0.0, 1.0 - b1);
  const std::array<Eigen::Vector3d, 3>& corner = corner_normal_[t];
  const Eigen::Vector3d sum = (1.0 - b1 - b2) * corner[0] + b1 * corner[1] + b2 * corner[2];
  const double length = sum.norm();
  // the face's own normal if the three cancel (they cannot where each vertex's pseudo-normal is
  // within 90 degrees of the normals of its faces)
  return length > kMinPseudoNormal ? Eigen::Vector3d(sum / length) : face_normal_[t];
}

void TriangleMesh::query(const VectorX& p, SurfaceQuery& out) const noexcept {
  if (p.size() != 3 || !p.allFinite()) {
    fill_invalid3(out);
    return;
  }
  const Eigen::Vector3d x = p.head<3>();
  const MeshHit hit = closest(x);
  const std::array<int, 3>& tri = tris_[static_cast<std::size_t>(hit.triangle)];
  const std::size_t t = static_cast<std::size_t>(hit.triangle);
  const std::size_t k = static_cast<std::size_t>(hit.index);
  const Eigen::Vector3d& pseudo = hit.feature == MeshHit::Feature::kFace ? face_normal_[t]
                                  : hit.feature == MeshHit::Feature::kEdge
                                      ? edge_normal_[t][k]
                                      : vertex_normal_[static_cast<std::size_t>(tri[k])];
  const Eigen::Vector3d m = x - hit.point;
  const double delta = hit.distance;
  // +1 outside the closed surface, -1 inside (Baerentzen and Aanaes)
  const double outside = m.dot(pseudo) >= 0.0 ? 1.0 : -1.0;
  const double sign = side_ * outside;
  const bool on = !(delta > on_surface_);
  // u: the unit direction from the closest point to p (the feature's pseudo-normal on it)
  const Eigen::Vector3d u = on ? Eigen::Vector3d(outside * pseudo) : Eigen::Vector3d(m / delta);
  const Eigen::Vector3d n = sign * u;
  out.distance = -sign * delta;
  out.closest.resize(3);
  out.closest = hit.point;
  Eigen::Vector3d t1, t2;
  tangent_frame(n, 1.0, t1, t2);
  fill_frame(n, t1, t2, out);
  out.smooth_normal.resize(3);
  out.smooth_normal = side_ * smooth_normal_at(hit);
  if (hit.feature == MeshHit::Feature::kFace) return;
  // the level sets around an edge are cylinders about it, around a vertex spheres
  const double radius = std::max(delta, min_radius_);
  Eigen::Matrix3d shape = Eigen::Matrix3d::Identity() - u * u.transpose();
  if (hit.feature == MeshHit::Feature::kEdge) {
    const Eigen::Vector3d edge = vertex(tri[(k + 1) % 3]) - vertex(tri[k]);
    const Eigen::Vector3d e = edge / edge.norm();
    shape -= e * e.transpose();
  }
  out.hessian = (-sign / radius) * shape;
  out.curvature = -0.5 * out.hessian.trace();
}

std::unique_ptr<Surface> make_mesh(const TriangleSoup& soup, Solid solid, double scale,
                                   const Eigen::Vector3d& offset, double crease_angle) {
  return std::make_unique<TriangleMesh>(soup, solid, scale, offset, crease_angle);
}

}  // namespace fuzzyforce
