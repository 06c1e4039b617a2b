// the trajectory section of a scenario: each type's keys, the raster's lanes, the waypoints'
// time law, the orientation of a pose task
#include "fuzzyforce/scenario/detail/trajectory.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "fuzzyforce/trajectory/trajectory.hpp"

namespace fuzzyforce::detail {

namespace {

bool read_flag(const Reader& r, const Field& f, bool fallback) {
  return f.node ? r.choice(f, {"true", "false"}) == 0 : fallback;
}

// trajectory.orientation: read by a pose task's orientation controller only
OrientationSpec read_orientation(const Reader& r, const Field& f, const RobotSpec& robot) {
  r.require_map(f, "a map with mode (normal or fixed) and, for fixed, rpy (rad)");
  r.check_keys(f, {"mode", "rpy"});
  if (robot.type != "urdf" || robot.task != TaskKind::kPose) {
    r.expected(f,
               "orientation only with robot.task: pose (no other task holds the tool's "
               "orientation)",
               fmt::format("it with {}", robot.type != "urdf"
                                             ? fmt::format("robot.type: {}", robot.type)
                                             : fmt::format("robot.task: {}",
                                                           robot.task == TaskKind::kPlanar
                                                               ? "planar"
                                                               : "position")));
  }
  OrientationSpec spec;
  const Field mode = r.child(f, "mode");
  spec.mode =
      r.choice(mode, {"normal", "fixed"}) == 0 ? OrientationMode::kNormal : OrientationMode::kFixed;
  const Field rpy = r.child(f, "rpy");
  if (spec.mode == OrientationMode::kFixed) {
    spec.rpy = r.numbers(rpy, 3, any_number("rad"));
  } else if (rpy.node) {
    r.expected(rpy, fmt::format("rpy only with mode fixed (set {}: fixed)", mode.path),
               "it with mode normal");
  }
  return spec;
}

// raster: the rectangle, the lanes and the speed
void read_raster(const Reader& r, const Field& f, std::size_t space, TrajectorySpec& spec) {
  spec.origin = r.numbers(r.child(f, "origin"), space, any_number("m"));
  const Field u = r.child(f, "u"), v = r.child(f, "v");
  spec.u = r.nonzero_vector(u, space, "");
  spec.v = r.nonzero_vector(v, space, "");
  // the sine of the angle between u and v: |v - (v.u) u| / |v| for a unit u
  double uu = 0.0, uv = 0.0, vv = 0.0;
  for (std::size_t i = 0; i < space; ++i) {
    uu += spec.u[i] * spec.u[i];
    uv += spec.u[i] * spec.v[i];
    vv += spec.v[i] * spec.v[i];
  }
  const double sine2 = 1.0 - uv * uv / (uu * vv);
  if (!(sine2 >= Trajectory::kParallelSine * Trajectory::kParallelSine)) {
    r.expected(
        v, fmt::format("a direction not parallel to {} (the lanes step across it)", u.path),
        fmt::format("[{}], parallel to [{}]", fmt::join(spec.v, ", "), fmt::join(spec.u, ", ")));
  }
  spec.length = r.number(r.child(f, "length"), positive("m"));
  spec.width = r.number(r.child(f, "width"), non_negative("m"));
  const Field spacing = r.child(f, "lane_spacing");
  spec.lane_spacing = r.number(spacing, positive("m"));
  const double lanes = Trajectory::raster_lanes(spec.width, spec.lane_spacing);
  if (!(lanes <= Trajectory::kMaxLanes)) {
    r.expected(spacing,
               fmt::format("a spacing that gives at most {} lanes over width {} (m)",
                           Trajectory::kMaxLanes, show(spec.width)),
               fmt::format("{} ({} lanes)", show(spec.lane_spacing), show(lanes)));
  }
  spec.speed = r.number(r.child(f, "speed"), positive("m/s"));
  const double lane_time = spec.length / spec.speed;
  spec.ramp_time =
      r.number_or(r.child(f, "ramp_time"),
                  between(0.0, false, lane_time, false, "s",
                          fmt::format("in [0, length / speed] = [0, {}]", show(lane_time))),
                  spec.ramp_time);
}

// waypoints: the points and their time law
void read_waypoints(const Reader& r, const Field& f, std::size_t space, TrajectorySpec& spec) {
  const Field points = r.child(f, "points");
  const std::string what =
      fmt::format("a list of at least 2 points (each a list of {} numbers, m)", space);
  const std::vector<Field> items = r.items(points, what);
  if (items.size() < 2) r.expected(points, what);
  for (const Field& item : items) {
    spec.points.push_back(r.numbers(item, space, any_number("m")));
  }
  const std::size_t n = items.size();
  const Field law = r.child(f, "time_law");
  if (law.node) {
    spec.time_law =
        r.choice(law, {"quintic", "trapezoidal"}) == 0 ? TimeLaw::kQuintic : TimeLaw::kTrapezoidal;
  }
  const Field durations = r.child(f, "durations"), times = r.child(f, "times");
  const Field vmax = r.child(f, "max_velocity"), amax = r.child(f, "max_acceleration");
  if (spec.time_law == TimeLaw::kTrapezoidal) {
    for (const Field* other : {&durations, &times}) {
      if (other->node) {
        r.expected(*other, fmt::format("no {} with time_law trapezoidal (its segments take the "
                                       "least time within max_velocity and max_acceleration)",
                                       other == &durations ? "durations" : "times"));
      }
    }
    spec.max_velocity = r.number(vmax, positive("m/s"));
    spec.max_acceleration = r.number(amax, positive("m/s^2"));
    return;
  }
  for (const Field* other : {&vmax, &amax}) {
    if (other->node) {
      r.expected(*other,
                 fmt::format("{} only with time_law trapezoidal (set {}: trapezoidal)",
                             other == &vmax ? "max_velocity" : "max_acceleration", law.path),
                 "it with time_law quintic");
    }
  }
  if (durations.node && times.node) {
    r.expected(times, "either durations or times", "both");
  }
  if (durations.node) {
    spec.durations = r.numbers(durations, n - 1, positive("s"));
    return;
  }
  if (!times.node) {
    r.expected(durations,
               fmt::format("durations (a list of {} numbers > 0, s, one per segment) or times "
                           "(a list of {} increasing numbers >= 0, s, one per point) with time_law "
                           "quintic",
                           n - 1, n));
  }
  spec.times = r.numbers(times, n, non_negative("s"));
  const std::vector<Field> time_items = r.items(times, "a list");
  for (std::size_t i = 1; i < n; ++i) {
    if (!(spec.times[i] > spec.times[i - 1])) {
      r.expected(time_items[i], fmt::format("a number > {} = {} (s, the points in order)",
                                            time_items[i - 1].path, show(spec.times[i - 1])));
    }
  }
}

}  // namespace

// trajectory: its points and directions live in the surface's space (`space` axes)
TrajectorySpec read_trajectory(const Reader& r, const Field& f, std::size_t space,
                               const RobotSpec& robot) {
  static const std::vector<KeySet> kSets{
      {"circle",
       {"type", "center", "radius", "angular_velocity", "phase", "normal", "project",
        "orientation"}},
      {"line", {"type", "start", "velocity", "project", "orientation"}},
      {"hold", {"type", "point", "project", "orientation"}},
      {"raster",
       {"type", "origin", "u", "v", "length", "width", "lane_spacing", "speed", "ramp_time",
        "project", "orientation"}},
      {"waypoints",
       {"type", "points", "time_law", "durations", "times", "max_velocity", "max_acceleration",
        "project", "orientation"}}};
  r.require_map(f, "a map with type (circle, line, hold, raster or waypoints) and its keys");
  TrajectorySpec spec;
  switch (read_variant(r, f, "type", kSets)) {
    case 0: {
      spec.type = TrajectoryType::kCircle;
      spec.center = r.numbers(r.child(f, "center"), space, any_number("m"));
      spec.radius = r.number(r.child(f, "radius"), positive("m"));
      spec.angular_velocity = r.number(r.child(f, "angular_velocity"), any_number("rad/s"));
      spec.phase = r.number_or(r.child(f, "phase"), any_number("rad"), spec.phase);
      const Field normal = r.child(f, "normal");
      if (normal.node && space != 3) {
        r.expected(normal, fmt::format("no normal with a {}-D surface (a planar circle lies in "
                                       "the task's plane)",
                                       space));
      }
      if (normal.node) spec.normal = r.nonzero_vector(normal, space, "");
      break;
    }
    case 1:
      spec.type = TrajectoryType::kLine;
      spec.start = r.numbers(r.child(f, "start"), space, any_number("m"));
      spec.velocity = r.numbers(r.child(f, "velocity"), space, any_number("m/s"));
      break;
    case 2:
      spec.type = TrajectoryType::kHold;
      spec.point = r.numbers(r.child(f, "point"), space, any_number("m"));
      break;
    case 3:
      spec.type = TrajectoryType::kRaster;
      read_raster(r, f, space, spec);
      break;
    default:
      spec.type = TrajectoryType::kWaypoints;
      read_waypoints(r, f, space, spec);
      break;
  }
  spec.project = read_flag(r, r.child(f, "project"), spec.project);
  const Field orientation = r.child(f, "orientation");
  if (orientation.node) spec.orientation = read_orientation(r, orientation, robot);
  return spec;
}

}  // namespace fuzzyforce::detail
