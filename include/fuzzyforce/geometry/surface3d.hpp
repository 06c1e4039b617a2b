#pragma once
/// \file surface3d.hpp
/// Surfaces of a 3-D task with a closed form: plane, sphere and (infinite) cylinder. The
/// heightfield and the triangle mesh are in heightfield.hpp and mesh.hpp.
///
/// The conventions of surface.hpp carry over with two tangents:
///  - d > 0 inside the solid, n the outward unit normal, grad d = -n;
///  - tangents: a 3 x 2 orthonormal basis (t1, t2) of the tangent plane with (t1, t2, n)
///    right-handed (t1 x t2 = n);
///  - curvature: the mean curvature (k1 + k2) / 2 of the surface at the closest point, each
///    principal curvature k_i > 0 where the solid is convex along its direction (a ball seen from
///    outside), < 0 where concave (the inside of a bore);
///  - hessian: the 3 x 3 Hessian of d at p, H = -sum_i k_i / (1 - k_i d) t_i t_i^T over the
///    principal curvatures k_i and directions t_i at the closest point (the surface's own normal
///    direction is a null direction of H). Each focal factor 1 - k_i d is clamped to 1e-6 at a
///    centre of curvature (the sphere's centre, the cylinder's axis), where H would be infinite.

#include <Eigen/Core>
#include <memory>

#include "fuzzyforce/geometry/spec.hpp"
#include "fuzzyforce/geometry/surface.hpp"

namespace fuzzyforce {

/// Plane through `point` whose outward normal (into free space) is `normal` (any nonzero finite
/// length, normalised here) for solid = kInside, the solid being the half-space behind it;
/// kOutside flips the sides (as make_line does), so the outward normal is -normal.
/// d = -n^T (p - point); curvature and Hessian are 0. The tangent basis is one constant frame:
/// the smallest rotation taking +z (or -z when n_z < 0) to n applied to (x, y) (or (x, -y)).
std::unique_ptr<Surface> make_plane(const Eigen::Vector3d& point, const Eigen::Vector3d& normal,
                                    Solid solid);

/// Sphere of centre c and radius R > 0; kInside: the solid is the ball, d = R - |p - c|;
/// kOutside: a spherical cavity, d = |p - c| - R. k1 = k2 = +-1/R.
/// Tangents: the smallest rotation taking +z to n applied to (x, y): continuous everywhere but
/// where the outward normal points straight down (n = -z: the bottom of a ball, the top of a
/// cavity), where t1 = +x. At the centre every point of the sphere is closest: the query returns
/// closest = c + R (1, 0, 0), deterministically.
std::unique_ptr<Surface> make_sphere(const Eigen::Vector3d& center, double radius, Solid solid);

/// Infinite circular cylinder of radius R > 0 around the line through `point` along `axis` (any
/// nonzero finite length, normalised here); kInside: the solid is the rod, d = R - r with r the
/// distance from the axis; kOutside: a bore, d = r - R. Principal curvatures +-1/R around the
/// axis and 0 along it, so curvature = +-1/(2R). Tangents t1 = a x n (around the axis), t2 = a
/// (along it): continuous everywhere off the axis. On the axis (within 8 ulps of |p - point|
/// of it, where the radial direction is rounding noise) the closest point is taken in the direction
/// u0, the unit component of +x orthogonal to a (of +y when |a_x| > 0.9), deterministically.
std::unique_ptr<Surface> make_cylinder(const Eigen::Vector3d& point, const Eigen::Vector3d& axis,
                                       double radius, Solid solid);

}  // namespace fuzzyforce
