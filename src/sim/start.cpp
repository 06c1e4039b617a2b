// the start posture and the reach messages (sim/start.hpp)
#include "fuzzyforce/sim/start.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>

#include "fuzzyforce/core/error.hpp"
#include "fuzzyforce/model/serial_chain.hpp"

namespace fuzzyforce {

namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

// "(a, b, ...)" with each component as {:.6g}
std::string tuple(const VectorX& v) {
  std::string out = "(";
  for (Eigen::Index i = 0; i < v.size(); ++i) out += fmt::format("{}{:.6g}", i ? ", " : "", v[i]);
  return out + ")";
}

}  // namespace

std::string joint_label(const RobotModel& model, int i) {
  if (const auto* chain = dynamic_cast<const SerialChain*>(&model)) {
    const auto& joints = chain->description().joints;
    if (i >= 0 && i < static_cast<int>(joints.size())) return joints[static_cast<std::size_t>(i)].name;
  }
  return fmt::format("joint {}", i + 1);
}

std::string posture_residual(const RobotModel& model, const Posture& p, bool pose) {
  // a closed form (planar_2link) leaves q as it was where it has no solution: no residual to give
  if (dynamic_cast<const SerialChain*>(&model) == nullptr) {
    return "no posture of the arm reaches it (its closed-form inverse kinematics)";
  }
  std::string out = fmt::format("the best of {} starts (initial.q_rest, then postures spread over "
                                "the joint ranges) comes within {:.3g} mm",
                                kPostureSeeds + 1, 1e3 * p.position_error);
  if (pose) out += fmt::format(" and {:.3g} deg", kDegrees * p.angle_error);
  if (p.at_limit.empty()) return out + ", no joint at a limit";
  out += "; at a limit there:";
  for (std::size_t k = 0; k < p.at_limit.size(); ++k) {
    const int i = p.at_limit[k];
    const JointLimits l = model.joint_limits(i);
    const bool upper = std::abs(p.q[i] - l.upper) <= std::abs(p.q[i] - l.lower);
    out += fmt::format("{} {} ({} {:.6g})", k ? "," : "", joint_label(model, i),
                       upper ? "upper" : "lower", upper ? l.upper : l.lower);
  }
  return out;
}

VectorQ reach_start(const RobotModel& model, const VectorX& x, const Eigen::Matrix3d* R,
                    bool elbow_positive, const VectorQ& rest, const std::string& source,
                    const std::string& other_axis) {
  const Posture p = R != nullptr ? find_posture_pose(model, x.head<3>(), *R, rest)
                                 : find_posture(model, x, elbow_positive, rest);
  if (p.reached) return p.q;
  std::string change = "move the reference into reach (trajectory, surface)";
  if (R != nullptr) {
    change = other_axis.empty()
                 ? change + ", or turn the tool frame (robot.tool.rpy, robot.tool.approach_axis)"
                 : fmt::format("the tool's {} axis reaches it along the normal: set "
                               "robot.tool.approach_axis: {}",
                               other_axis, other_axis);
  }
  throw ScenarioError(fmt::format(
      "{}: initial.at: the reference at t = 0, {} m, is out of reach of the arm{}: {}; {}", source,
      tuple(x), R != nullptr ? " with the tool along the surface normal" : "",
      posture_residual(model, p, R != nullptr), change));
}

const std::vector<std::string>& approach_axes() {
  static const std::vector<std::string> kAxes{"x", "y", "z", "-x", "-y", "-z"};
  return kAxes;
}

Eigen::Matrix3d approach_rotation(const std::string& axis) {
  // the quarter (or half) turn that takes the axis onto z, rounded to its exact 0 / +-1 entries
  constexpr double kQuarter = 1.57079632679489661923;
  Eigen::Matrix3d Q = Eigen::Matrix3d::Identity();
  if (axis == "x") Q = Eigen::AngleAxisd(-kQuarter, Eigen::Vector3d::UnitY()).toRotationMatrix();
  if (axis == "-x") Q = Eigen::AngleAxisd(kQuarter, Eigen::Vector3d::UnitY()).toRotationMatrix();
  if (axis == "y") Q = Eigen::AngleAxisd(kQuarter, Eigen::Vector3d::UnitX()).toRotationMatrix();
  if (axis == "-y") Q = Eigen::AngleAxisd(-kQuarter, Eigen::Vector3d::UnitX()).toRotationMatrix();
  if (axis == "-z") Q = Eigen::AngleAxisd(2.0 * kQuarter, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return Q.array().round().matrix();
}

Eigen::Matrix3d normal_frame(const Eigen::Vector3d& z, const Eigen::Vector3d& x_ref) noexcept {
  Eigen::Vector3d x = x_ref - x_ref.dot(z) * z;
  if (x.norm() < 1e-6) {
    // the reference axis along the normal: any orthogonal axis, chosen deterministically
    const Eigen::Vector3d a = std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    x = a - a.dot(z) * z;
  }
  x.normalize();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

}  // namespace fuzzyforce
