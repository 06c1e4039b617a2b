// fuzzyforce dynamics: one state of an arm as JSON
#include "cmd_dynamics.hpp"

#include <fmt/format.h>

#include <Eigen/Core>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "fuzzyforce/model/build.hpp"
#include "fuzzyforce/schema/reader.hpp"  // did_you_mean
#include "fuzzyforce/scenario/loader.hpp"

using namespace fuzzyforce;

namespace {

[[noreturn]] void bad(const std::string& message) { throw std::invalid_argument(message); }

// "-0.1, 0.2,3" -> numbers; every item a finite number (a leading '+' allowed), exactly `count`
std::vector<double> parse_list(const std::string& text, std::string_view option, std::size_t count,
                               std::string_view what) {
  const std::string expected = fmt::format("{}: expected {} comma-separated number{} ({})", option,
                                           count, count == 1 ? "" : "s", what);
  std::vector<double> out;
  if (text.find_first_not_of(" \t") == std::string::npos) bad(expected + ", found nothing");
  std::size_t begin = 0;
  for (std::size_t item = 1;; ++item) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    std::string_view s(text.data() + begin, end - begin);
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    std::string_view digits = s;
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    if (digits.empty() || ec != std::errc() || ptr != digits.data() + digits.size() ||
        !std::isfinite(v)) {
      bad(fmt::format("{}, found '{}' (item {}), not a finite number", expected, s, item));
    }
    out.push_back(v);
    if (end == text.size()) break;
    begin = end + 1;
  }
  if (out.size() != count) {
    bad(fmt::format("{}, found {} number{}", expected, out.size(), out.size() == 1 ? "" : "s"));
  }
  return out;
}

TaskKind parse_task(const std::string& text) {
  const std::vector<std::string_view> names{"planar", "position", "pose"};
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (text == names[i]) return static_cast<TaskKind>(i);
  }
  bad(fmt::format("--task: expected one of planar, position, pose, found '{}'{}", text,
                  schema::did_you_mean(text, names)));
}

// the URDF reader names the scenario's keys (robot.base, robot.tip); here they are options, and
// the file, which every message starts with, needs no key
std::shared_ptr<const RobotModel> build(const RobotSpec& spec) {
  return make_robot(spec, RobotKeys{.robot = "", .file = "", .base = "--base", .tip = "--tip"});
}

std::string number(double v) { return std::isfinite(v) ? fmt::format("{}", v) : "null"; }

template <typename Vector>
std::string list(const Vector& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out += (i ? ", " : "") + number(v[i]);
  return out + "]";
}

template <typename Matrix>
std::string rows(const Matrix& m) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    out += (i ? ", " : "") + list(Eigen::VectorXd(m.row(i).transpose()));
  }
  return out + "]";
}

}  // namespace

void add_dynamics_command(CLI::App& app, DynamicsCommand& o) {
  o.app = app.add_subcommand(
      "dynamics",
      "print M, C dq, G, J, dJ/dt dq, the tool frame and the energies at one state as JSON");
  o.app->add_option("file", o.file, "a URDF file or a scenario (its robot)")->required();
  o.app->add_option("--q", o.q, "joint positions v1,v2,... (rad or m; --q=-0.1,... for a leading minus)")
      ->required();
  o.app->add_option("--dq", o.dq, "joint velocities v1,v2,... (default zeros)");
  o.app->add_option("--base", o.base, "the link the chain starts from (required with a URDF)");
  o.app->add_option("--tip", o.tip, "the link the tool is attached to (required with a URDF)");
  o.app->add_option("--task", o.task, "planar, position or pose (default: pose for a URDF)");
  o.app->add_option("--gravity", o.gravity,
                    "gx,gy,gz in m/s^2 (default 0,0,-9.81 for a URDF, the scenario's otherwise)");
}

int run_dynamics(const DynamicsCommand& o) {
  RobotSpec spec;
  if (const std::optional<RobotSpec> urdf = urdf_file_spec(o.file)) {
    spec = *urdf;
    if (o.base.empty()) {
      bad(o.file + ": --base: expected the link the chain starts from (required with a URDF "
                   "file), found nothing");
    }
    if (o.tip.empty()) {
      bad(o.file + ": --tip: expected the link the tool is attached to (required with a URDF "
                   "file), found nothing");
    }
  } else {
    spec = load_scenario(o.file).robot;
    if (spec.type != "urdf") {
      for (const auto& [option, value] :
           {std::pair{"--base", &o.base}, {"--tip", &o.tip}, {"--task", &o.task}}) {
        if (!value->empty()) {
          bad(fmt::format("{}: {}: expected a scenario whose robot is of type urdf, found "
                          "robot.type {}",
                          o.file, option, spec.type));
        }
      }
    }
  }
  if (!o.base.empty()) spec.base = o.base;
  if (!o.tip.empty()) spec.tip = o.tip;
  if (!o.task.empty()) spec.task = parse_task(o.task);
  if (!o.gravity.empty()) {
    spec.gravity = parse_list(o.gravity, "--gravity", spec.gravity.size(),
                              spec.gravity.size() == 2 ? "m/s^2: gx, gy in the plane"
                                                       : "m/s^2: gx, gy, gz in the base frame");
  }
  const std::shared_ptr<const RobotModel> arm = build(spec);
  const auto n = static_cast<std::size_t>(arm->dof());
  const std::vector<double> q = parse_list(o.q, "--q", n, "rad or m, one per joint");
  const std::vector<double> dq = o.dq.empty()
                                     ? std::vector<double>(n, 0.0)
                                     : parse_list(o.dq, "--dq", n, "rad/s or m/s, one per joint");
  VectorQ qv(static_cast<Eigen::Index>(n)), dqv(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    qv[static_cast<Eigen::Index>(i)] = q[i];
    dqv[static_cast<Eigen::Index>(i)] = dq[i];
  }
  RobotData d = make_data(*arm);
  arm->compute(qv, dqv, d);
  Eigen::Vector3d p;
  Eigen::Matrix3d R;
  arm->tool_frame(qv, p, R);
  std::string out = "{\n";
  out += fmt::format("  \"dof\": {},\n", n);
  out += fmt::format("  \"M\": {},\n", rows(d.M));
  out += fmt::format("  \"c\": {},\n", list(d.c));
  out += fmt::format("  \"g\": {},\n", list(d.g));
  out += fmt::format("  \"J\": {},\n", rows(d.J));
  out += fmt::format("  \"Jdot_dq\": {},\n", list(d.Jdot_dq));
  out += fmt::format("  \"x\": {},\n", list(p));
  out += fmt::format("  \"R\": {},\n", rows(R));
  out += fmt::format("  \"kinetic_energy\": {},\n", number(arm->kinetic_energy(qv, dqv)));
  out += fmt::format("  \"potential_energy\": {}\n", number(arm->potential_energy(qv)));
  out += "}\n";
  std::fputs(out.c_str(), stdout);
  return 0;
}
