#pragma once
// The link-workpiece geometry behind MetricsAccumulator::set_links (private to ff_sim): a link
// is a capsule, the surface's signed distance is 1-Lipschitz, and these answer whether and how
// deep a capsule reaches into the solid. Allocation-free, noexcept (bounded_solid aside, which
// runs at configure time).

#include <Eigen/Core>

#include "fuzzyforce/geometry/surface.hpp"

namespace fuzzyforce::link_geometry {

/// The surface's signed distance at p (its first dim() coordinates), q the query's scratch.
double signed_distance(const Surface& surface, const Eigen::Vector3d& p, SurfaceQuery& q) noexcept;

/// The largest d(p) + r over the segment a..b: <= 0 when the capsule stays out; refined only
/// where it could exceed `need`, else a lower bound of it.
double capsule_depth(const Surface& surface, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                     double r, double need, SurfaceQuery& q) noexcept;

/// Whether the capsule a..b of radius r reaches into the solid (bisection along its axis);
/// `seen` gets the largest d + r evaluated (a lower bound of the depth).
bool capsule_inside(const Surface& surface, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                    double r, SurfaceQuery& q, double& seen) noexcept;

/// Whether the solid is bounded (a disc, a ball, a closed mesh), so that a link inside it is
/// inside a real part.
bool bounded_solid(const Surface& surface, SurfaceQuery& q);

}  // namespace fuzzyforce::link_geometry
