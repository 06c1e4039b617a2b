#pragma once
/// \file mesh.hpp
/// A closed triangle mesh as the surface of a 3-D task (a workpiece from an STL file): signed
/// distance by the closest triangle in an AABB tree, its sign by angle-weighted pseudo-normals
/// (Baerentzen and Aanaes, "Signed distance computation using the angle weighted pseudonormal",
/// IEEE TVCG 11(3), 2005).
///
/// Building (may allocate and throw):
///  - vertices are welded: two corners within 1e-7 of the bounding-box diagonal are one vertex;
///    a triangle whose corners weld together (a sliver) is dropped, one of zero area with three
///    distinct corners is refused;
///  - the mesh must be watertight: every edge shared by exactly two triangles, which traverse it
///    in opposite directions (consistent orientation), one fan of triangles around every vertex,
///    and no two triangles folded flat onto each other; anything else is refused with one line
///    saying what and where;
///  - orientation: counter-clockwise seen from outside (the STL convention; the facet normals of
///    the file are ignored). A mesh that encloses a negative volume is turned inside out as a
///    whole. Several closed shells are allowed (a nested, inward-facing shell is a cavity).
///
/// Query (allocation-free, a fixed-size traversal stack):
///  - the closest point c on the closest triangle, and its feature: the face's interior, an edge
///    or a vertex; d = -+|p - c| with the sign of (p - c)^T N_f, N_f the feature's pseudo-normal
///    (the face normal; the sum of the two face normals of an edge; the angle-weighted sum of
///    the face normals around a vertex): positive inside the closed surface for Solid::kInside;
///  - normal: the gradient form n = (p - c) / |p - c| (times the side), so grad d = -n exactly off
///    the surface; on it (|p - c| below 1e-12 of the mesh's size) the feature's unit pseudo-normal.
///    It is continuous off the surface except where two features are equally near (the medial
///    axis: inside a convex edge, outside a concave one), and it turns smoothly around convex
///    edges and vertices outside the solid (the level sets are rounded there);
///  - hessian from the closest feature: 0 on a face's interior; around an edge the cylinder form
///    -+(I - e e^T - u u^T) / |p - c| (e the edge direction, u = (p - c) / |p - c|); around a
///    vertex the sphere form -+(I - u u^T) / |p - c|; |p - c| is floored at 1e-6 of the mean edge
///    length so the Hessian stays finite on the surface;
///  - curvature: a mesh has none at a face and an infinite one at an edge or vertex, so this is
///    the mean curvature of the level set of d through p, -trace(H) / 2 (0 on a face, 1/(2|p - c|)
///    around a convex edge and 1/|p - c| around a convex vertex, seen from outside);
///  - tangents: the smallest rotation taking +z to n applied to (x, y), continuous except where n
///    points straight down;
///  - smooth_normal: Phong's interpolation of the vertex pseudo-normals at the closest point
///    (smooth_normal_at), the normal of the smooth part the facets approximate. The gradient
///    form above jumps by the dihedral angle where the closest point crosses an edge from inside
///    (the medial axis); this one does not. The contact force acts along `normal` (so it stays
///    conservative and the rigid constraint consistent with d); a controller reads this one.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "fuzzyforce/geometry/spec.hpp"
#include "fuzzyforce/geometry/surface.hpp"

namespace fuzzyforce {

/// Triangles as read from a file: three corners each, in the file's order, m.
struct TriangleSoup {
  std::vector<std::array<Eigen::Vector3d, 3>> triangles;
};

/// The default crease angle of a mesh's smooth normal, rad (30 degrees, `surface.crease_angle`).
inline constexpr double kDefaultCreaseAngle = std::numbers::pi / 6.0;

/// Largest number of triangles a mesh accepts.
inline constexpr long kMaxMeshTriangles = 2'000'000;

/// Reads an STL file, binary (80-byte header, a little-endian triangle count, 50 bytes a
/// triangle) or ASCII (solid / facet normal / outer loop / 3 vertex lines / endloop / endfacet /
/// endsolid); a file whose size is exactly 84 + 50 n bytes for the n its header declares is binary.
/// \throws std::invalid_argument "PATH:LINE: expected ..., found ..." (ASCII) or "PATH: ...".
TriangleSoup read_stl(const std::string& path);

/// Writes a binary STL (used by tests and the workpiece scripts' checks).
/// \throws std::invalid_argument if the file cannot be written.
void write_binary_stl(const std::string& path, const TriangleSoup& soup);

/// The point of a mesh nearest to a query point, and the feature it lies on.
struct MeshHit {
  /// Where on the triangle: its interior, an edge, a corner.
  enum class Feature { kFace, kEdge, kVertex };
  int triangle = 0;  ///< index into TriangleMesh::triangles()
  Feature feature = Feature::kFace;
  int index = 0;  ///< kEdge: slot k, corner k to corner k + 1; kVertex: corner k
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< the closest point, m
  double distance = 0.0;                            ///< |p - point|, m
};

/// The mesh surface (dim 3).
class TriangleMesh final : public Surface {
 public:
  /// Welds, checks and orients the soup and builds the tree (see the file comment). The soup's
  /// coordinates are scaled by `scale` > 0 about the origin, then moved by `offset`:
  /// x = scale x_file + offset (m); messages give the soup's own coordinates.
  /// \throws std::invalid_argument "make_mesh: expected ..., found ..." on a refused mesh.
  /// `crease_angle` (rad, in (0, pi]): an edge whose faces' normals differ by more is a crease
  /// the smooth normal does not smooth across (smooth_normal_at).
  TriangleMesh(const TriangleSoup& soup, Solid solid, double scale = 1.0,
               const Eigen::Vector3d& offset = Eigen::Vector3d::Zero(),
               double crease_angle = kDefaultCreaseAngle);

  int dim() const noexcept override { return 3; }
  const char* type_name() const noexcept override { return "mesh"; }
  void query(const VectorX& p, SurfaceQuery& out) const noexcept override;
  bool has_smooth_normal() const noexcept override { return true; }

  /// The smooth normal at a hit (outward from the enclosed volume, unit): its triangle's three
  /// corner normals weighed by the closest point's barycentric coordinates (Phong's normal
  /// interpolation). A corner normal is the angle-weighted mean of the face normals around the
  /// corner's vertex that are reached from the triangle without crossing a crease (an edge
  /// whose faces differ by more than the crease angle): where no crease is near, the vertex's
  /// pseudo-normal. So it is continuous across every edge that is not a crease (and jumps across
  /// a crease, as a sharp edge of the part does), and it is the face normal on a face all of
  /// whose edges are creases (a box). query() returns it times the side as smooth_normal.
  Eigen::Vector3d smooth_normal_at(const MeshHit& hit) const noexcept;

  /// The closest point of the surface to p (finite) by the tree; ties go to the triangle found
  /// first, deterministically. Allocation-free.
  MeshHit closest(const Eigen::Vector3d& p) const noexcept;

  /// The welded vertices, m.
  const std::vector<Eigen::Vector3d>& vertices() const noexcept { return vertices_; }
  /// The triangles as vertex indices, oriented outward (in the tree's order, not the file's).
  const std::vector<std::array<int, 3>>& triangles() const noexcept { return tris_; }
  /// The volume the surface encloses (> 0 after orientation), m^3.
  double volume() const noexcept { return volume_; }

 private:
  struct Node {
    Eigen::Vector3d lo, hi;  // bounding box of the node's triangles
    int first = 0;           // leaf: first triangle; inner: index of the right child
    int count = 0;           // leaf: number of triangles (> 0); inner: 0 (left child is next)
  };
  int build(std::vector<int>& order, int begin, int end, int depth,
            const std::vector<Eigen::Vector3d>& centroids);
  const Eigen::Vector3d& vertex(int i) const noexcept {
    return vertices_[static_cast<std::size_t>(i)];
  }

  double side_ = 1.0;  // +1: the solid is the enclosed volume, -1: it is the outside
  std::vector<Eigen::Vector3d> vertices_;
  std::vector<std::array<int, 3>> tris_;
  std::vector<Eigen::Vector3d> face_normal_;                 // unit, per triangle
  std::vector<std::array<Eigen::Vector3d, 3>> edge_normal_;  // unit pseudo-normal per edge slot
  std::vector<Eigen::Vector3d> vertex_normal_;               // unit pseudo-normal per vertex
  std::vector<std::array<Eigen::Vector3d, 3>> corner_normal_;  // the smooth normal's, per corner
  std::vector<Node> nodes_;
  double volume_ = 0.0;
  double on_surface_ = 0.0;  // |p - c| below this: p is on the surface
  double min_radius_ = 0.0;  // floor of |p - c| in the Hessian
};

/// A mesh surface from a soup (see TriangleMesh).
std::unique_ptr<Surface> make_mesh(const TriangleSoup& soup, Solid solid, double scale = 1.0,
                                   const Eigen::Vector3d& offset = Eigen::Vector3d::Zero(),
                                   double crease_angle = kDefaultCreaseAngle);

}  // namespace fuzzyforce
