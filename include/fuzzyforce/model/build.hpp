#pragma once
/// \file build.hpp
/// robot spec to RobotModel: validates what the loader cannot know and throws
/// std::invalid_argument with an expected/got message.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fuzzyforce/model/robot_model.hpp"
#include "fuzzyforce/model/spec.hpp"
#include "fuzzyforce/model/urdf.hpp"

namespace fuzzyforce {

/// The arm of a robot (or plant) spec, shared: the controllers and the simulator hold it.
/// planar_2link: the closed form (Planar2Link); urdf: a SerialChain read from spec.file (the path
/// as stored, already resolved by the loader).
std::shared_ptr<const RobotModel> make_robot(const RobotSpec& spec);

/// make_robot for a front end that names the robot's settings its own way: a urdf robot's
/// messages name them by `keys` (read_urdf_chain, SerialChain), and every message starts with
/// spec.file, so that the front end prints it as it is (`fuzzyforce dynamics`:
/// `FILE: --base: expected one of the URDF's links (...), found 'bse'`).
std::shared_ptr<const RobotModel> make_robot(const RobotSpec& spec, const RobotKeys& keys);

/// The arm of a URDF file given on its own rather than through a scenario, as
/// `fuzzyforce dynamics FILE` and the Python module's fuzzyforce.robot(FILE) read it: a urdf spec
/// of `path` with a pose task and urdf_default_gravity() (no tool offset, no payload) whose base
/// and tip the caller names (a URDF has no default chain). std::nullopt when the file holds no
/// URDF, i.e. its first character after an optional UTF-8 byte order mark and blanks is not
/// '<' (looking at most 4096 characters in): the caller reads it as a scenario.
/// Throws std::invalid_argument `PATH: expected a URDF or scenario file, found no readable file`.
std::optional<RobotSpec> urdf_file_spec(const std::string& path);

/// What a urdf spec adds to its URDF (task, tool, payload, gravity) as read_urdf_chain's options.
/// Throws std::invalid_argument naming the key (robot.tool.xyz, robot.payload.inertia, ...) for
/// a list of the wrong length or a payload that is no rigid body.
UrdfChainOptions urdf_chain_options(const RobotSpec& spec);

/// Why a payload inertia [ixx, iyy, izz, ixy, ixz, iyz] (kg m^2, about the centre of mass) is not
/// a rigid body's: empty when it is positive definite with principal moments that satisfy the
/// triangle inequality (or all zero: a point mass, when `allow_zero`), else a `found ...` text
/// such as "principal moments (0.1, 0.2, -0.05)".
std::string payload_inertia_problem(const std::vector<double>& six, bool allow_zero);

/// The names of the tasks, in TaskKind order: planar, position, pose.
const std::vector<std::string>& task_names();

}  // namespace fuzzyforce
