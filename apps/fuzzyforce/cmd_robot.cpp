// fuzzyforce robot: a URDF chain's card as JSON
#include "cmd_robot.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "fuzzyforce/io/json.hpp"
#include "fuzzyforce/model/build.hpp"
#include "fuzzyforce/model/card.hpp"

using namespace fuzzyforce;

namespace {

std::string number(double v) { return std::isfinite(v) ? fmt::format("{}", v) : "null"; }

std::string strings(const std::vector<std::string>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + json_literal(v[i]);
  return out + "]";
}

std::string vec3(const Eigen::Vector3d& v) {
  return fmt::format("[{}, {}, {}]", number(v.x()), number(v.y()), number(v.z()));
}

std::string card_json(const RobotCard& c) {
  std::string out = "{\n";
  out += fmt::format("  \"dof\": {},\n  \"joints\": [\n", c.dof);
  for (std::size_t i = 0; i < c.joints.size(); ++i) {
    const RobotCardJoint& j = c.joints[i];
    out += fmt::format(
        "    {{\"name\": {}, \"type\": \"{}\", \"lower\": {}, \"upper\": {}, \"velocity\": {}, "
        "\"effort\": {}, \"damping\": {}, \"friction\": {}}}{}\n",
        json_literal(j.name), j.type, number(j.limits.lower), number(j.limits.upper),
        number(j.limits.velocity), number(j.limits.effort), number(j.damping), number(j.friction),
        i + 1 < c.joints.size() ? "," : "");
  }
  out += "  ],\n";
  out += fmt::format("  \"mimic\": {},\n", strings(c.mimic));
  out += fmt::format("  \"mass_kg\": {},\n", number(c.mass_kg));
  out += fmt::format("  \"reach_m\": {},\n", number(c.reach_m));
  out += fmt::format("  \"reach_bound_m\": {},\n", number(c.reach_bound_m));
  out += fmt::format("  \"tip_position_at_zero\": {},\n", vec3(c.tip_position));
  out += fmt::format("  \"tip_axes_at_zero\": {{\"x\": {}, \"y\": {}, \"z\": {}}},\n",
                     vec3(c.tip_axes.col(0)), vec3(c.tip_axes.col(1)), vec3(c.tip_axes.col(2)));
  out += fmt::format("  \"warnings\": {},\n", strings(c.warnings));
  out += fmt::format("  \"refusals\": {}\n}}\n", strings(c.refusals));
  return out;
}

}  // namespace

void add_robot_command(CLI::App& app, RobotCommand& o) {
  o.app = app.add_subcommand(
      "robot",
      "print a URDF chain's card as JSON: joints and limits, mimic joints, moving mass, reach, the "
      "tip frame at q = 0, warnings");
  o.app->add_option("file", o.file, "a URDF file")->required();
  o.app->add_option("--base", o.base, "the link the chain starts from")->required();
  o.app->add_option("--tip", o.tip, "the link the tool is attached to")->required();
  o.app->add_flag("--check", o.check,
                  "exit 1 when a scenario on this chain would be refused (the refusals listed)");
}

int run_robot(const RobotCommand& o) {
  const std::optional<RobotSpec> spec = urdf_file_spec(o.file);
  if (!spec) {
    throw std::invalid_argument(o.file + ": expected a URDF file (its first non-blank character "
                                "'<'), found another kind of file");
  }
  UrdfChainOptions options;
  options.base = o.base;
  options.tip = o.tip;
  options.keys = RobotKeys{.robot = "", .file = "", .base = "--base", .tip = "--tip"};
  const RobotCard card = robot_card(o.file, options);
  std::fputs(card_json(card).c_str(), stdout);
  if (!o.check || card.refusals.empty()) return 0;
  for (const std::string& r : card.refusals) fmt::print(stderr, "refused: {}: {}\n", o.file, r);
  return 1;
}
