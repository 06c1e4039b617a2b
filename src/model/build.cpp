#include "fuzzyforce/model/build.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

#include "fuzzyforce/model/planar_2link.hpp"
#include "fuzzyforce/model/serial_chain.hpp"

#include "text.hpp"

namespace fuzzyforce {

namespace {

using model_text::show;

const std::vector<double>& sized(const std::vector<double>& v, std::size_t n, const char* key) {
  if (v.size() != n) {
    throw std::invalid_argument(std::string("robot.") + key + ": expected " + std::to_string(n) +
                                " values, got " + std::to_string(v.size()));
  }
  return v;
}

Eigen::Matrix3d tensor(const std::vector<double>& s) {
  Eigen::Matrix3d I;
  I << s[0], s[3], s[4], s[3], s[1], s[5], s[4], s[5], s[2];
  return I;
}

}  // namespace

const std::vector<std::string>& task_names() {
  static const std::vector<std::string> kNames{"planar", "position", "pose"};
  return kNames;
}

std::string payload_inertia_problem(const std::vector<double>& six, bool allow_zero) {
  if (six.size() != 6) return "a list of " + std::to_string(six.size()) + " values";
  bool zero = true;
  for (double v : six) {
    if (!std::isfinite(v)) return "a non-finite entry";
    zero = zero && v == 0.0;
  }
  if (zero && allow_zero) return {};
  const Eigen::Matrix3d I = tensor(six);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d l = es.eigenvalues();  // ascending
  const bool definite = I.llt().info() == Eigen::Success && l[0] > 0.0;
  // the largest moment may not exceed the sum of the other two (up to rounding)
  const bool triangle = l[0] + l[1] >= l[2] * (1.0 - 1e-12);
  if (definite && triangle) return {};
  return "principal moments (" + show(l[0]) + ", " + show(l[1]) + ", " + show(l[2]) + ")";
}

UrdfChainOptions urdf_chain_options(const RobotSpec& spec) {
  UrdfChainOptions opt;
  opt.base = spec.base;
  opt.tip = spec.tip;
  opt.task = spec.task;
  const std::vector<double>& xyz = sized(spec.tool_xyz, 3, "tool.xyz");
  const std::vector<double>& rpy = sized(spec.tool_rpy, 3, "tool.rpy");
  opt.tool.t = {xyz[0], xyz[1], xyz[2]};
  opt.tool.R = rpy_rotation(rpy[0], rpy[1], rpy[2]);
  const std::vector<double>& g = sized(spec.gravity, 3, "gravity");
  opt.gravity = {g[0], g[1], g[2]};
  opt.joint_dynamics = spec.joint_dynamics;
  if (spec.payload) {
    const PayloadSpec& p = *spec.payload;
    if (!(std::isfinite(p.mass) && p.mass > 0.0)) {
      throw std::invalid_argument("robot.payload.mass: expected a number > 0 (kg), got " +
                                  show(p.mass));
    }
    const std::vector<double>& com = sized(p.com, 3, "payload.com");
    sized(p.inertia, 6, "payload.inertia");
    const std::string problem = payload_inertia_problem(p.inertia, true);
    if (!problem.empty()) {
      throw std::invalid_argument(
          "robot.payload.inertia: expected a rigid body's tensor (positive definite, triangle "
          "inequality), got " + problem);
    }
    opt.payload = BodyInertia{p.mass, {com[0], com[1], com[2]}, tensor(p.inertia)};
  }
  return opt;
}

std::shared_ptr<const RobotModel> make_robot(const RobotSpec& spec) {
  if (spec.type == "planar_2link") {
    const Planar2LinkParams p = planar_2link_params(spec);
    return std::make_shared<const Planar2Link>(p);
  }
  if (spec.type == "urdf") {
    return std::make_shared<const SerialChain>(read_urdf_chain(spec.file, urdf_chain_options(spec)));
  }
  throw std::invalid_argument("robot.type: expected planar_2link or urdf, got " + spec.type);
}

std::shared_ptr<const RobotModel> make_robot(const RobotSpec& spec, const RobotKeys& keys) {
  // read_urdf_chain's messages start with the file; the others get it here
  const auto in_file = [&](auto&& build) {
    try {
      return build();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(spec.file + ": " + e.what());
    }
  };
  if (spec.type != "urdf") return in_file([&] { return make_robot(spec); });
  UrdfChainOptions options = in_file([&] { return urdf_chain_options(spec); });
  options.keys = keys;
  ChainDescription chain = read_urdf_chain(spec.file, options);
  return in_file([&]() -> std::shared_ptr<const RobotModel> {
    return std::make_shared<const SerialChain>(std::move(chain), keys);
  });
}

std::optional<RobotSpec> urdf_file_spec(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::invalid_argument(path + ": expected a URDF or scenario file, found no readable file");
  }
  char c = 0;
  int n = 0;
  bool urdf = false;
  while (in.get(c) && n++ < 4096) {
    const auto u = static_cast<unsigned char>(c);
    if (u == 0xEF || u == 0xBB || u == 0xBF || c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      continue;
    }
    urdf = c == '<';
    break;
  }
  if (!urdf) return std::nullopt;
  RobotSpec spec;
  spec.type = "urdf";
  spec.file = path;
  spec.task = TaskKind::kPose;
  spec.gravity = urdf_default_gravity();
  return spec;
}

}  // namespace fuzzyforce
