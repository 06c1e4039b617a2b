#pragma once
/// \file spec.hpp
/// trajectory: the planned end-effector path of a scenario (paper eq. 21-22 for the circle), and
/// the tool orientation a pose task holds along it.

#include <vector>

namespace fuzzyforce {

enum class TrajectoryType { kCircle, kLine, kHold, kRaster, kWaypoints };

/// waypoints: how each segment between two waypoints is timed.
enum class TimeLaw {
  kQuintic,      ///< rest to rest, s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 over a given duration
  kTrapezoidal,  ///< rest to rest in least time within max_velocity and max_acceleration
};

/// Which orientation a pose task's tool holds along the path (read by the orientation
/// controller; the trajectory itself plans positions only).
enum class OrientationMode {
  kNormal,  ///< the tool axis along the surface's inward normal at the contact point (default)
  kFixed,   ///< the fixed orientation `rpy`
};

/// trajectory.orientation: `{mode: normal}` (the default) or `{mode: fixed, rpy: [r, p, y]}`.
struct OrientationSpec {
  OrientationMode mode = OrientationMode::kNormal;
  /// fixed: the tool frame's orientation in the robot's base frame, rad, in the URDF convention
  /// of robot.tool: R = Rz(yaw) Ry(pitch) Rx(roll)
  std::vector<double> rpy{0.0, 0.0, 0.0};
};

/// trajectory: the planned end-effector path r_d(t). Points and directions have one value per
/// axis of the task's space (2 planar, 3 spatial); a legacy circle without `normal` lies in the
/// first two axes.
struct TrajectorySpec {
  TrajectoryType type = TrajectoryType::kCircle;
  /// circle: x_d = c_x - R sin(w t + phase), y_d = c_y + R cos(w t + phase) (eq. 21-22), or with
  /// `normal` x_d = c + R (-sin(w t + phase) e1 + cos(w t + phase) e2) in the plane through c
  /// normal to n (Trajectory documents e1, e2)
  std::vector<double> center{0.0, 0.0};
  double radius = 0.0;                     ///< circle, m
  double angular_velocity = 0.0;           ///< circle, rad/s (positive: counter-clockwise about n)
  double phase = 0.0;                      ///< circle, rad
  std::vector<double> normal;              ///< circle, 3-D only; empty: the legacy planar form
  std::vector<double> start{0.0, 0.0};     ///< line: x_d = start + velocity t, m
  std::vector<double> velocity{0.0, 0.0};  ///< line, m/s
  std::vector<double> point{0.0, 0.0};     ///< hold, m

  /// raster: boustrophedon lanes of `length` along u from `origin`, `lane_spacing` apart along v
  /// up to `width`, at `speed`, joined by rounded turns (Trajectory documents the shape)
  std::vector<double> origin;  ///< raster: the rectangle's corner where lane 0 starts, m
  std::vector<double> u;       ///< raster: lane direction (normalised)
  std::vector<double> v;       ///< raster: step direction (made perpendicular to u, normalised)
  double width = 0.0;          ///< raster: extent along v the lanes cover, m (>= 0)
  double length = 0.0;         ///< raster: lane length along u, m (> 0)
  double lane_spacing = 0.0;   ///< raster: distance between lanes, m (> 0)
  double speed = 0.0;          ///< raster: speed along the lanes, m/s (> 0)
  double ramp_time = 0.0;      ///< raster: start-up and stopping time, s (0: start at speed)

  /// waypoints: straight segments between `points`, each timed by `time_law`
  std::vector<std::vector<double>> points;  ///< waypoints, m (at least 2)
  TimeLaw time_law = TimeLaw::kQuintic;
  std::vector<double> durations;  ///< quintic: one per segment, s (> 0); or `times`
  std::vector<double> times;      ///< quintic: arrival time at each point, s (increasing, >= 0)
  double max_velocity = 0.0;      ///< trapezoidal, m/s (> 0)
  double max_acceleration = 0.0;  ///< trapezoidal, m/s^2 (> 0)

  /// every type: map the planned point onto the surface's closest point (and its derivatives)
  bool project = false;
  OrientationSpec orientation;
};

}  // namespace fuzzyforce
