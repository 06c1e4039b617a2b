#pragma once
/// \file trajectory.hpp
/// Internal to the scenario loader: the trajectory section (circle, line, hold, raster,
/// waypoints) and a pose task's orientation.

#include <cstddef>

#include "fuzzyforce/schema/reader.hpp"
#include "fuzzyforce/scenario/scenario.hpp"

namespace fuzzyforce::detail {

using namespace fuzzyforce::schema;  // the schema reads of scenario/reader.hpp

/// The trajectory section; its points and directions live in the surface's space (`space` axes),
/// its orientation is read for robot's pose task only. Throws ScenarioError naming FILE:LINE
/// and the key.
TrajectorySpec read_trajectory(const Reader& r, const Field& f, std::size_t space,
                               const RobotSpec& robot);

}  // namespace fuzzyforce::detail
