#pragma once
/// \file frame3d.hpp
/// Internal to the geometry layer: what every surface of a 3-D task fills the same way (the
/// tangent basis from the normal, the Hessian from the principal curvatures, the NaN answer to a
/// wrong-sized point) and the argument checks of the 3-D factories.

#include <Eigen/Core>
#include <string_view>

#include "fuzzyforce/core/error.hpp"
#include "fuzzyforce/geometry/surface.hpp"

namespace fuzzyforce::geometry_detail {

/// Floor on each focal factor 1 - k_i d in the Hessian (as for the curves): the Hessian of a
/// point at 1e-6 of the radius of curvature from the centre of curvature.
inline constexpr double kMinFocalFactor3 = 1e-6;

/// Tangents (t1, t2) at the outward unit normal n, with (t1, t2, n) right-handed: the images of
/// the pole frame's first two axes under the smallest rotation that takes the pole to n. The pole
/// is +z (`pole` > 0, pole frame (x, y, z)) or -z (pole frame (x, -y, -z)). The basis is a smooth
/// function of n everywhere but at n = -pole, where it picks the pole frame's x axis (that point
/// is a true singularity: no tangent field on a sphere is continuous everywhere).
void tangent_frame(const Eigen::Vector3d& n, double pole, Eigen::Vector3d& t1,
                   Eigen::Vector3d& t2) noexcept;

/// Writes normal, tangents (3 x 2) and an all-zero hessian and curvature into `out`.
void fill_frame(const Eigen::Vector3d& n, const Eigen::Vector3d& t1, const Eigen::Vector3d& t2,
                SurfaceQuery& out) noexcept;

/// The curvature and Hessian of a surface point given its shape operator in the tangent basis of
/// `out` (L = [l11 l12; l12 l22], positive where the solid is convex) and the signed distance d:
/// curvature = (k1 + k2) / 2, H = -sum_i k_i / (1 - k_i d) u_i u_i^T over the principal pairs
/// (k_i, u_i) of L, each focal factor clamped to kMinFocalFactor3. Needs out.tangents filled.
void fill_curvature(double l11, double l12, double l22, double d, SurfaceQuery& out) noexcept;

/// NaN in every field, sized for a 3-D surface (a wrong-sized point: a precondition violation).
void fill_invalid3(SurfaceQuery& out) noexcept;

/// A 3-vector of a factory's arguments: finite, else std::invalid_argument naming `where`, `what`.
void require_finite3(std::string_view where, std::string_view what, const Eigen::Vector3d& v);
/// A positive finite number, else std::invalid_argument.
void require_positive3(std::string_view where, std::string_view what, double value);
/// A nonzero finite direction whose length does not overflow; returns it normalised.
Eigen::Vector3d require_direction3(std::string_view where, std::string_view what,
                                   const Eigen::Vector3d& v);
/// Solid::kInside or Solid::kOutside (an enum cast from anything else is refused).
void require_solid3(std::string_view where, Solid solid);

}  // namespace fuzzyforce::geometry_detail
