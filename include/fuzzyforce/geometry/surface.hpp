#pragma once
/// \file surface.hpp
/// Constraint surfaces: signed distance, closest point, outward normal, a tangent basis,
/// curvature and the Hessian of the signed distance, all the contact models and the controllers
/// need. The interface is dimension-free (the surface of a 3-D task has two tangents); the
/// surfaces here are curves of a planar task.
///
/// Conventions (one place for each fact):
///  - the signed distance d(p) is positive inside the solid (penetration), negative in free space;
///  - the outward unit normal n points from the solid into free space; grad d = -n;
///  - the contact force on the robot acts along +n (it can only push the tool out of the solid);
///  - curvature is kappa > 0 where the solid is convex at the closest point (a disc seen from
///    outside), kappa < 0 where it is concave (the inside of a hole), 0 for a line;
///  - hessian is the Hessian of d at p (not at the closest point): for a curve,
///    H = -kappa / (1 - kappa d) t t^T with t the unit tangent; it is what the rigid constraint
///    needs for its acceleration-level equation d_ddot = -n^T p_ddot + p_dot^T H p_dot.

#include <memory>

#include "fuzzyforce/core/types.hpp"
#include "fuzzyforce/geometry/spec.hpp"

namespace fuzzyforce {

/// Everything a query returns; every field is sized to the surface dimension.
struct SurfaceQuery {
  double distance = 0.0;  ///< signed distance d(p), m (positive inside the solid)
  VectorX closest;        ///< closest point on the surface, m
  VectorX normal;         ///< outward unit normal at the closest point
  /// orthonormal basis of the tangent space at the closest point (dim x dim - 1); a curve's
  /// one tangent is the normal rotated by +90 degrees
  MatrixXT tangents;
  double curvature = 0.0; ///< signed (mean) curvature at the closest point, 1/m
  MatrixX hessian;        ///< Hessian of d at p, 1/m
  /// Only where Surface::has_smooth_normal() (the triangle mesh): the outward unit normal of the
  /// smooth surface the facets approximate, at the closest point, continuous across the facets'
  /// edges. `normal` stays the gradient form (grad d = -normal), which the contact force acts
  /// along; this one is for what a controller knows of the workpiece (its force direction and
  /// its tool orientation). Left untouched by the other surfaces, whose `normal` is smooth.
  VectorX smooth_normal;
};

/// A SurfaceQuery sized for a surface of dimension `dim` (configure time).
SurfaceQuery make_surface_query(int dim);

/// A constraint surface. Immutable after construction; query() allocates nothing and never
/// throws. At points where the closest point is not unique (the centre of a circle) the query
/// picks a documented, deterministic answer and stays finite.
class Surface {
 public:
  virtual ~Surface() = default;
  /// Dimension of the ambient task space (2 for the curves here).
  virtual int dim() const noexcept = 0;
  /// \param[in] p point (dim dim()).  \param[out] out filled completely.
  virtual void query(const VectorX& p, SurfaceQuery& out) const noexcept = 0;
  /// Short name of the surface type ("circle", "line", "ellipse").
  virtual const char* type_name() const noexcept = 0;
  /// Whether query() fills SurfaceQuery::smooth_normal (a faceted surface: the mesh).
  virtual bool has_smooth_normal() const noexcept { return false; }
};

/// Circle of centre c and radius R > 0. Solid::kInside: the solid is the disc.
std::unique_ptr<Surface> make_circle(const Eigen::Vector2d& center, double radius, Solid solid);

/// Straight line through `point` whose outward normal (into free space) is `normal` (any nonzero
/// length, normalised here) when solid = kInside; kOutside flips the sides (the solid is the
/// half-plane the normal points into, and the outward normal is -normal).
std::unique_ptr<Surface> make_line(const Eigen::Vector2d& point, const Eigen::Vector2d& normal,
                                   Solid solid);

/// Ellipse of centre c, semi-axes (a, b) > 0 along its own axes, rotated by `angle` rad from the
/// x axis. The closest point is found by a safeguarded Newton iteration to machine precision.
std::unique_ptr<Surface> make_ellipse(const Eigen::Vector2d& center, const Eigen::Vector2d& semi_axes,
                                      double angle, Solid solid);

}  // namespace fuzzyforce
