#include "fuzzyforce/sim/build.hpp"

#include <stdexcept>
#include <string>

#include "fuzzyforce/model/planar_2link.hpp"

namespace fuzzyforce {

std::unique_ptr<RobotModel> make_robot(const RobotSpec& spec) {
  if (spec.type != "planar_2link") {
    throw std::invalid_argument("robot.type: expected planar_2link, got " + spec.type);
  }
  auto two = [](const std::vector<double>& v, const char* key) {
    if (v.size() != 2) {
      throw std::invalid_argument(std::string("robot.") + key + ": expected 2 values, got " +
                                  std::to_string(v.size()));
    }
    return std::array<double, 2>{v[0], v[1]};
  };
  Planar2LinkParams p;
  p.l = two(spec.link_lengths, "link_lengths");
  p.m = two(spec.masses, "masses");
  p.lc = two(spec.com, "com");
  p.I = two(spec.inertias, "inertias");
  p.gravity = spec.gravity;
  return std::make_unique<Planar2Link>(p);
}

std::unique_ptr<Surface> make_surface(const SurfaceSpec& spec) {
  const Eigen::Vector2d c(spec.center[0], spec.center[1]);
  if (spec.type == "circle") return make_circle(c, spec.radius, spec.solid);
  if (spec.type == "line") {
    return make_line(Eigen::Vector2d(spec.point[0], spec.point[1]),
                     Eigen::Vector2d(spec.normal[0], spec.normal[1]), spec.solid);
  }
  if (spec.type == "ellipse") {
    return make_ellipse(c, Eigen::Vector2d(spec.semi_axes[0], spec.semi_axes[1]), spec.angle,
                        spec.solid);
  }
  throw std::invalid_argument("surface.type: expected circle, line or ellipse, got " + spec.type);
}

ForceTargets make_force_targets(const ForceSpec& spec) {
  return ForceTargets{spec.desired, spec.max, spec.min};
}

}  // namespace fuzzyforce
