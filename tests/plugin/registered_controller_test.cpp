// A controller kind added from outside the library, through the public registration API only
// (control/registry.hpp, schema/reader.hpp): its own parameter type, its own keys, one row.
// It then loads from a scenario file, runs, is refused with the loader's messages, and has a
// tuning box the arena's tuner sees, as a built-in kind does. (Its own test executable: the
// registration is process-wide and would change the kind lists other areas' tests check.)
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <any>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzyforce/arena/tune.hpp"
#include "fuzzyforce/control/controller.hpp"
#include "fuzzyforce/control/registry.hpp"
#include "fuzzyforce/core/error.hpp"
#include "fuzzyforce/geometry/registry.hpp"
#include "fuzzyforce/geometry/surface3d.hpp"
#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/run.hpp"
#include "fuzzyforce/sim/simulator.hpp"
#include "support/traces.hpp"
#include "fuzzyforce/view/json.hpp"
#include "fuzzyforce/view/run_view.hpp"
#include "support/temp_dir.hpp"

namespace {

using namespace fuzzyforce;

// The plugin's own parameters: eq. 7 with fixed d_m and k_m = ratio d_m (the paper's eq. 19
// coupling with a fixed d_m instead of a fuzzy one).
struct RatioParams {
  double inertia = 0.0;  // m_m, kg
  double damping = 0.0;  // d_m, N s/m
  double ratio = 0.0;    // k_m / d_m, 1/s
};

class RatioImpedance final : public TaskSpaceController {
 public:
  RatioImpedance(std::shared_ptr<const RobotModel> nominal, const ForceTargets& targets,
                 const RatioParams& p)
      : TaskSpaceController(std::move(nominal), targets, p.inertia),
        d_m_(p.damping),
        k_m_(p.ratio * p.damping) {}
  Status update(const ControlInput& in, ControlOutput& out) noexcept override {
    const Status s = prepare(in);
    if (s != Status::kOk) return s;
    return torque(in, d_m_, k_m_, out);
  }
  const char* type_name() const noexcept override { return "ratio_impedance"; }
  GainRange gain_range() const noexcept override { return {d_m_, k_m_, m_m_, m_m_}; }

 private:
  double d_m_, k_m_;
};

ControllerKind ratio_row() {
  ControllerKind k;
  k.name = "ratio_impedance";
  k.doc = "eq. 7 with fixed d_m and k_m = ratio d_m (a test plugin)";
  k.keys = {"damping", "ratio"};
  k.inertia = true;  // the loader reads m_m into spec.inertia before read()
  k.read = [](const schema::Reader& r, const schema::Field& f, ControllerSpec& spec) {
    RatioParams p;
    p.inertia = spec.inertia;
    p.damping = r.number(r.child(f, "damping"), schema::non_negative("N s/m"));
    p.ratio = r.number(r.child(f, "ratio"), schema::positive("1/s"));
    spec.params = p;
  };
  k.build = [](const ControllerSpec& spec, std::shared_ptr<const RobotModel> nominal,
               const ForceTargets& targets) -> std::unique_ptr<TaskSpaceController> {
    return std::make_unique<RatioImpedance>(std::move(nominal), targets,
                                            std::any_cast<const RatioParams&>(spec.params));
  };
  k.tunables = {{"damping", {"damping"}, {1.0}, 15.0 / 4.0, 60.0, 15.0, true},
                {"ratio", {"ratio"}, {1.0}, 1.0, 16.0, 4.0, true}};
  k.tune_start = "{type: ratio_impedance, inertia: 1.2, damping: 15, ratio: 4}";
  return k;
}

// A workpiece kind of its own: a plane through (0.5, 0, height) tilted by `tilt` degrees about
// the base y axis, its two keys stored in the spec's shared point and normal.
SurfaceKind tilted_plane_row() {
  SurfaceKind k;
  k.name = "tilted_plane";
  k.doc = "a plane through (0.5, 0, height), tilted about y (a test plugin)";
  k.space = 3;
  k.keys = {"height", "tilt", "solid"};
  k.read = [](const schema::Reader& r, const schema::Field& f, SurfaceSpec& s) {
    const double h = r.number(r.child(f, "height"), schema::any_number("m"));
    const double tilt = r.number(r.child(f, "tilt"), schema::between(-90.0, true, 90.0, true,
                                                                     "deg", ""));
    const double a = tilt * M_PI / 180.0;
    s.point = {0.5, 0.0, h};
    s.normal = {std::sin(a), 0.0, std::cos(a)};
  };
  k.build = [](const SurfaceSpec& s) -> std::shared_ptr<const Surface> {
    return make_plane({s.point[0], s.point[1], s.point[2]}, {s.normal[0], s.normal[1], s.normal[2]},
                      s.solid);
  };
  k.describe = [](const SurfaceSpec& s) { return fmt::format("tilted plane at {} m", s.point[2]); };
  return k;
}

// registered once per process, before any scenario is loaded (as a user's main would)
const bool kRegistered = [] {
  register_controller_kind(ratio_row());
  register_surface_kind(tilted_plane_row());
  return true;
}();

const std::string kPaper = std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-impedance.yaml";

Scenario paper_with(const std::string& controller, double duration = 3.0) {
  return load_scenario(kPaper, {{"controller", controller},
                                {"simulation.duration", std::to_string(duration)}});
}

// The paper's file with its controller section replaced by `block` (lines of YAML), as a user's
// scenario file would name the kind.
std::string paper_text_with(const std::string& block) {
  std::ifstream in(kPaper);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::size_t at = s.find("\ncontroller:\n");
  const std::size_t end = s.find("\n\n", at + 1);
  if (at == std::string::npos || end == std::string::npos) return "(no controller section)";
  return s.substr(0, at + 1) + "controller:\n" + block + s.substr(end);
}

std::string load_error(const std::string& block) {
  try {
    load_scenario_from_string(paper_text_with(block), "plugin.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(loaded)";
}

// the 1-based line of `needle` in the text
int line_of(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  return at == std::string::npos ? -1
                                 : 1 + static_cast<int>(std::count(text.begin(), text.begin() +
                                                                   static_cast<long>(at), '\n'));
}

TEST(RegisteredController, IsOneRowOfTheRegistry) {
  ASSERT_TRUE(kRegistered);
  const ControllerKind* k = find_controller_kind("ratio_impedance");
  ASSERT_NE(k, nullptr);
  EXPECT_EQ(k->type, ControllerType::kRegistered);
  EXPECT_EQ(&controller_kinds().back(), k);  // after the built-in kinds
  EXPECT_NE(controller_kind_list().find(", unidirectional or ratio_impedance"),
            std::string::npos)
      << controller_kind_list();
}

// Loaded from YAML and run, it is the law it claims: with k_m = ratio d_m it is exactly the
// built-in impedance with that stiffness (the same eq. 7 on the same arm), step by step. A wrong
// parameter path (ratio not applied, inertia not passed on) would make the traces differ.
TEST(RegisteredController, LoadsFromYamlAndRunsTheLawItDeclares) {
  const Scenario ours = paper_with("{type: ratio_impedance, inertia: 1.2, damping: 15, ratio: 4}");
  EXPECT_EQ(ours.controller.type, ControllerType::kRegistered);
  EXPECT_EQ(controller_name(ours.controller), "ratio_impedance");
  const auto& p = std::any_cast<const RatioParams&>(ours.controller.params);
  EXPECT_EQ(p.inertia, 1.2);
  EXPECT_EQ(p.damping, 15.0);
  EXPECT_EQ(p.ratio, 4.0);

  const Scenario builtin =
      paper_with("{type: impedance, inertia: 1.2, damping: 15, stiffness: 60}");
  Simulator a(ours);
  Simulator b(builtin);
  EXPECT_STREQ(a.controller().type_name(), "ratio_impedance");
  double peak = 0.0;
  int steps = 0;
  while (a.time() < 3.0 - 1e-12) {
    ASSERT_EQ(a.step(), Status::kOk) << "t = " << a.time();
    ASSERT_EQ(b.step(), Status::kOk) << "t = " << b.time();
    ASSERT_EQ(a.sample().fn, b.sample().fn) << "t = " << a.time();
    peak = std::max(peak, a.sample().fn);
    ++steps;
  }
  EXPECT_GT(steps, 1000);
  EXPECT_GT(peak, 1.0);  // the arm is in contact and pushes: the comparison is not of zeros

  // a different ratio is a different law: the traces part
  Simulator c(paper_with("{type: ratio_impedance, inertia: 1.2, damping: 15, ratio: 8}"));
  Simulator d(builtin);
  EXPECT_TRUE(fuzzyforce::testing::forces_part(c, d, 20000));
}

TEST(RegisteredController, LoadsFromAScenarioFile) {
  const std::string block = "  type: ratio_impedance\n  inertia: 1.2\n  damping: 15\n  ratio: 4\n";
  const Scenario sc = load_scenario_from_string(paper_text_with(block), "plugin.yaml");
  const auto& p = std::any_cast<const RatioParams&>(sc.controller.params);
  EXPECT_EQ(p.ratio, 4.0);
  EXPECT_EQ(p.damping, 15.0);
  EXPECT_EQ(sc.force.desired, 10.0);  // the rest of the file as it is
}

TEST(RegisteredController, IsRefusedWithTheLoadersMessages) {
  // its own key, wrong: FILE:LINE: PATH: expected, found
  const std::string negative = "  type: ratio_impedance\n  inertia: 1.2\n  damping: 15\n  ratio: -4\n";
  const int line = line_of(paper_text_with(negative), "ratio: -4");
  ASSERT_GT(line, 0);
  EXPECT_EQ(load_error(negative),
            "plugin.yaml:" + std::to_string(line) +
                ": controller.ratio: expected a number > 0 (1/s), found -4");
  // its own key, missing
  const std::string missing = load_error("  type: ratio_impedance\n  inertia: 1.2\n  damping: 15\n");
  EXPECT_NE(missing.find("controller.ratio: expected a number > 0 (1/s), found nothing"),
            std::string::npos)
      << missing;
  // the common inertia the row asks for, missing
  const std::string no_inertia = load_error("  type: ratio_impedance\n  damping: 15\n  ratio: 4\n");
  EXPECT_NE(no_inertia.find("controller.inertia: expected a number > 0 (kg)"), std::string::npos)
      << no_inertia;
  // a key of another kind: the loader says whose it is
  const std::string other = load_error(
      "  type: ratio_impedance\n  inertia: 1.2\n  damping: 15\n  ratio: 4\n  stiffness: 60\n");
  EXPECT_NE(other.find("'stiffness'"), std::string::npos) << other;
  EXPECT_NE(other.find("impedance"), std::string::npos) << other;
  // a misspelt type is matched against every kind, the registered one included
  const std::string typo = load_error("  type: ratio_impedanse\n  inertia: 1.2\n");
  EXPECT_NE(typo.find("did you mean 'ratio_impedance'"), std::string::npos) << typo;
  EXPECT_NE(typo.find("unidirectional, ratio_impedance, found"), std::string::npos) << typo;
}

TEST(RegisteredController, TheTunerSeesItsBox) {
  const std::vector<std::string> types = arena::arena_controller_types();
  EXPECT_EQ(types.back(), "ratio_impedance");
  const auto box = arena::tune_parameters("ratio_impedance");
  ASSERT_EQ(box.size(), 2U);
  EXPECT_EQ(box[1].name, "ratio");
  EXPECT_EQ(arena::default_controller("ratio_impedance"),
            "{type: ratio_impedance, inertia: 1.2, damping: 15, ratio: 4}");
  // the tuner's controller block at a point of the box loads and carries the point
  const std::string block = arena::controller_at("ratio_impedance", {20.0, 2.0});
  const Scenario sc = paper_with(block);
  const auto& p = std::any_cast<const RatioParams&>(sc.controller.params);
  EXPECT_EQ(p.damping, 20.0);
  EXPECT_EQ(p.ratio, 2.0);
  EXPECT_EQ(p.inertia, 1.2);
}

// The surface row works the same way: loaded from the Panda's scenario with the plugin's two keys,
// it is exactly the shipped tilted plane, step by step.
TEST(RegisteredSurface, LoadsAndIsTheSurfaceItDeclares) {
  const std::string panda = std::string(FF_SOURCE_DIR) + "/scenarios/panda-plane-circle.yaml";
  const std::vector<Override> shorter{{"simulation.duration", "0.6"}, {"metrics.from", "0.1"}};
  std::vector<Override> ours = shorter;
  ours.push_back({"surface", "{type: tilted_plane, height: 0.3, tilt: 10, solid: inside}"});
  const Scenario a_sc = load_scenario(panda, ours);
  const Scenario b_sc = load_scenario(panda, shorter);
  EXPECT_EQ(a_sc.surface.type, "tilted_plane");
  ASSERT_EQ(a_sc.surface.normal.size(), 3U);
  // 10 degrees: the shipped file's normal to the last digit
  EXPECT_NEAR(a_sc.surface.normal[0], b_sc.surface.normal[0], 1e-16);
  EXPECT_NEAR(a_sc.surface.normal[2], b_sc.surface.normal[2], 1e-16);
  Simulator a(a_sc);
  Simulator b(b_sc);
  double peak = 0.0;
  while (a.step_index() < a.total_steps()) {
    ASSERT_EQ(a.step(), Status::kOk) << a.failure();
    ASSERT_EQ(b.step(), Status::kOk) << b.failure();
    ASSERT_NEAR(a.sample().fn, b.sample().fn, 1e-9) << "t = " << a.time();
    peak = std::max(peak, a.sample().fn);
  }
  EXPECT_GT(peak, 1.0);  // in contact
  // its keys are checked by the loader, with its own ranges
  std::vector<Override> bad = shorter;
  bad.push_back({"surface", "{type: tilted_plane, height: 0.3, tilt: 95}"});
  try {
    load_scenario(panda, bad);
    FAIL() << "a tilt of 95 degrees loaded";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("surface.tilt"), std::string::npos) << e.what();
  }
}

// The run viewer has no drawing of its own for the registered kind: it samples the kind's own
// closest-point query, so the page shows the tilted plane, every vertex on it, around the path.
TEST(RegisteredSurface, TheViewerDrawsItFromItsOwnQuery) {
  const std::string panda = std::string(FF_SOURCE_DIR) + "/scenarios/panda-plane-circle.yaml";
  const Scenario sc = load_scenario(
      panda, {{"simulation.duration", "0.3"},
              {"metrics.from", "0.1"},
              {"surface", "{type: tilted_plane, height: 0.3, tilt: 10, solid: inside}"}});
  fuzzyforce::testing::TempDir dir;
  RunOptions opt;
  opt.out_dir = dir.path().string();
  ASSERT_TRUE(run_scenario(sc, opt).ok);
  const view::RunTable ts = view::read_timeseries((dir.path() / "timeseries.csv").string());
  const view::JsonValue page =
      view::parse_json(view::run_view_json(sc, ts, "", "", "plugin"), "page");
  const view::JsonValue* surface = page.find("surface");
  ASSERT_NE(surface, nullptr);
  ASSERT_EQ(surface->find("kind")->string, "mesh");
  EXPECT_EQ(surface->find("type")->string, "tilted_plane");
  const auto& xyz = surface->find("positions")->array;
  ASSERT_GE(xyz.size(), 3U * 49 * 49);
  const double a = 10.0 * M_PI / 180.0;
  const Eigen::Vector3d n(std::sin(a), 0.0, std::cos(a)), p0(0.5, 0.0, 0.3);
  double lo_x = 1e9, hi_x = -1e9;
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) {
    const Eigen::Vector3d p(xyz[i].number, xyz[i + 1].number, xyz[i + 2].number);
    // the page writes 7 significant digits: coordinates of about 0.5 m to within 5e-8 m each
    ASSERT_NEAR(n.dot(p - p0), 0.0, 2e-7) << "vertex " << i / 3 << " is off the plane";
    lo_x = std::min(lo_x, p.x());
    hi_x = std::max(hi_x, p.x());
  }
  // it covers the tool's path (x of the tool at the start, from the timeseries)
  const double x0 = ts.column("x")->front();
  EXPECT_LT(lo_x, x0);
  EXPECT_GT(hi_x, x0);
}

TEST(RegisteredController, RegistrationRefusesBadRows) {
  ControllerKind twice = ratio_row();
  EXPECT_THROW(register_controller_kind(twice), std::invalid_argument);  // name taken
  ControllerKind builtin_name = ratio_row();
  builtin_name.name = "impedance";
  EXPECT_THROW(register_controller_kind(builtin_name), std::invalid_argument);
  ControllerKind bad_name = ratio_row();
  bad_name.name = "ratio impedance";
  EXPECT_THROW(register_controller_kind(bad_name), std::invalid_argument);
  ControllerKind no_builder = ratio_row();
  no_builder.name = "no_builder";
  no_builder.build = nullptr;
  EXPECT_THROW(register_controller_kind(no_builder), std::invalid_argument);
  ControllerKind bad_box = ratio_row();
  bad_box.name = "bad_box";
  bad_box.tunables[0].lo = 0.0;  // a log box starting at 0
  EXPECT_THROW(register_controller_kind(bad_box), std::invalid_argument);
  EXPECT_EQ(find_controller_kind("no_builder"), nullptr);
  EXPECT_EQ(find_controller_kind("bad_box"), nullptr);
}

}  // namespace
