// The task supervisor in whole runs (sim/supervisor.hpp, docs/controllers.md "The landing"):
// the Panda on a 1e5 N/m plane from a 2 cm standoff, landings, a loss and re-approach after an
// outward pulse, the safety stop, no_contact, a supervisor that never acts changing no bit, and
// every controller kind on every contact model landing under force.max at the default speed.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "fuzzyforce/control/registry.hpp"
#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/run.hpp"
#include "fuzzyforce/sim/simulator.hpp"
#include "support/sanitizers.hpp"

namespace fuzzyforce {
namespace {

const std::string kPanda = std::string(FF_SOURCE_DIR) + "/scenarios/panda-plane-circle.yaml";

// the "Done when" set-up: 1e5 N/m, 2 cm off the plane, phases with their defaults
std::vector<Override> standoff(double duration, const std::string& controller = {}) {
  std::vector<Override> o{{"contact.stiffness", "1.0e5"},
                          {"initial.at", "standoff"},
                          {"initial.standoff", "0.02"},
                          {"phases", "{}"},
                          {"disturbances", "[]"},
                          {"simulation.duration", std::to_string(duration)},
                          {"metrics.from", "0"}};
  if (!controller.empty()) o.push_back({"controller", controller});
  return o;
}

Metrics run(const std::vector<Override>& o, TimeseriesTable* table = nullptr) {
  RunOptions opt;
  opt.table = table;
  return run_scenario(load_scenario(kPanda, o), opt);
}

std::size_t column(const TimeseriesTable& t, const std::string& name) {
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    if (t.columns[i] == name) return i;
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST(SupervisedRun, StandoffStartIsAtRestTwoCentimetresOffThePlane) {
  Simulator sim(load_scenario(kPanda, standoff(0.1)));
  const SimSample& s = sim.sample();
  EXPECT_NEAR(-s.delta, 0.02, 1e-6);  // the IK's tolerance
  EXPECT_EQ(s.dq.norm(), 0.0);
  EXPECT_EQ(s.fn, 0.0);
  EXPECT_EQ(s.phase, static_cast<int>(Phase::kApproach));
  // over the reference's start point: the offset is along the normal only
  const VectorX d = s.x - s.ref.x;
  EXPECT_NEAR((d - d.dot(s.normal.head(3)) * s.normal.head(3)).norm(), 0.0, 1e-6);
}

TEST(SupervisedRun, PandaLandsUnderForceMaxWithTheFuzzyLawAndOurs) {
  for (const char* c : {"", "{type: unidirectional}"}) {
    TimeseriesTable t;
    const Metrics m = run(standoff(3.5, c), &t);
    ASSERT_EQ(m.status, "ok") << c << m.failure;
    ASSERT_TRUE(m.phases);
    // 2 cm at 10 mm/s: contact after about 2 s
    EXPECT_NEAR(m.first_contact_s, 2.0, 0.01) << c;
    EXPECT_LT(m.first_contact_peak_N, 12.0) << c;
    EXPECT_GT(m.first_contact_peak_N, 9.0) << c;  // it reached f_d
    EXPECT_GT(m.phase_s[static_cast<int>(Phase::kTrack)], 1.0) << c;
    // the phase column: approach, then ramp, then track at the end
    const std::size_t ph = column(t, "phase");
    EXPECT_EQ(t.values[ph], static_cast<double>(Phase::kApproach));
    EXPECT_EQ(t.values[(t.rows() - 1) * t.columns.size() + ph], static_cast<double>(Phase::kTrack));
    // tracking: the force settles at f_d
    const std::size_t fn = column(t, "fn");
    EXPECT_NEAR(t.values[(t.rows() - 1) * t.columns.size() + fn], 10.0, 0.5) << c;
  }
}

TEST(SupervisedRun, AfterAPulseThatOpensTheContactItReapproachesAndLandsUnderOneAndAHalfFd) {
  for (const char* c : {"", "{type: unidirectional}"}) {
    std::vector<Override> o = standoff(6.0, c);
    o.push_back({"disturbances",
                 "[{start: 4.0, duration: 0.05, magnitude: 25.0, direction: outward_normal}]"});
    TimeseriesTable t;
    const Metrics m = run(o, &t);
    ASSERT_EQ(m.status, "ok") << c << m.failure;
    EXPECT_GE(m.reapproaches, 1) << c;
    const std::size_t fn = column(t, "fn"), tc = column(t, "t"), ph = column(t, "phase");
    double peak = 0.0;
    bool approached = false;
    for (std::size_t r = 0; r < t.rows(); ++r) {
      const double* row = t.values.data() + r * t.columns.size();
      if (row[tc] < 4.0) continue;
      approached = approached || row[ph] == static_cast<double>(Phase::kApproach);
      if (approached) peak = std::max(peak, row[fn]);
    }
    EXPECT_TRUE(approached) << c;
    EXPECT_LT(peak, 15.0) << c;  // 1.5 f_d
    EXPECT_GT(peak, 9.0) << c;   // and it pressed again
  }
}

TEST(SupervisedRun, ASafetyLimitBelowTheCommandedForceStopsTheRunNamingIt) {
  std::vector<Override> o = standoff(3.5);
  o.push_back({"safety", "{max_force: 8.0}"});
  TimeseriesTable t;
  const Metrics m = run(o, &t);
  EXPECT_EQ(m.status, "safety_stop");
  EXPECT_FALSE(m.ok);
  EXPECT_EQ(m.safety_stop_reason.rfind("max_force: 8.", 0), 0u) << m.safety_stop_reason;
  EXPECT_NE(m.safety_stop_reason.find("> 8 N at t = 2."), std::string::npos)
      << m.safety_stop_reason;
  EXPECT_GT(m.phase_s[static_cast<int>(Phase::kStop)], 0.5);
  // braked to rest and held: the tool's speed at the end
  const std::size_t ph = column(t, "phase");
  EXPECT_EQ(t.values[(t.rows() - 1) * t.columns.size() + ph], static_cast<double>(Phase::kStop));
  // and the limit just above what the run reaches does not trip
  o.back() = {"safety", "{max_force: 12.0, max_tool_speed: 0.25, max_force_rate: 2000.0}"};
  const Metrics ok = run(o);
  EXPECT_EQ(ok.status, "ok") << ok.safety_stop_reason;
}

TEST(SupervisedRun, AnApproachThatCannotReachTheSurfaceInTimeEndsNoContact) {
  std::vector<Override> o = standoff(2.0);
  o.push_back({"phases", "{approach: {timeout: 1.0}}"});
  const Metrics m = run(o);
  EXPECT_EQ(m.status, "no_contact");
  EXPECT_FALSE(m.ok);
  EXPECT_TRUE(std::isnan(m.first_contact_s));
  EXPECT_NEAR(m.phase_s[static_cast<int>(Phase::kApproach)], 1.0, 2e-3);
  EXPECT_NEAR(m.phase_s[static_cast<int>(Phase::kHold)], 1.0, 2e-3);
  bool warned = false;
  for (const auto& w : m.warnings) warned = warned || w.rfind("no contact", 0) == 0;
  EXPECT_TRUE(warned);
}

TEST(SupervisedRun, WithoutPhasesARunThatNeverTouchesWarns) {
  // 5 cm off the plane, 0.1 s: the law's push along -n cannot close the gap in time
  std::vector<Override> o{{"initial.at", "standoff"}, {"initial.standoff", "0.05"},
                          {"simulation.duration", "0.1"}, {"metrics.from", "0"},
                          {"disturbances", "[]"}};
  const Metrics m = run(o);
  EXPECT_EQ(m.status, "ok");
  EXPECT_FALSE(m.phases);
  ASSERT_FALSE(m.warnings.empty());
  EXPECT_EQ(m.warnings.back().rfind("no contact", 0), 0u);
  EXPECT_NE(m.to_json().find("\"warnings\": [\"no contact"), std::string::npos);
}

TEST(SupervisedRun, ASupervisorThatNeverActsChangesNoBit) {
  // safety limits far above anything the run reaches: the supervisor observes every instant,
  // stays in track and the run is the unsupervised one, bit for bit (the 2-link arm and the Panda)
  const std::string two_link = std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-fuzzy.yaml";
  for (const std::string& file : {two_link, kPanda}) {
    std::vector<Override> o{{"simulation.duration", "1.0"}};
    TimeseriesTable a, b;
    RunOptions opt;
    opt.table = &a;
    const Metrics ma = run_scenario(load_scenario(file, o), opt);
    o.push_back({"safety", "{max_force: 1.0e6, max_tool_speed: 1.0e3, max_force_rate: 1.0e12}"});
    opt.table = &b;
    const Metrics mb = run_scenario(load_scenario(file, o), opt);
    ASSERT_EQ(ma.status, "ok");
    ASSERT_EQ(mb.status, "ok");
    ASSERT_EQ(a.columns, b.columns);  // no phase column without phases
    ASSERT_EQ(a.values.size(), b.values.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.values.size(); ++i) differ += a.values[i] != b.values[i];
    EXPECT_EQ(differ, 0u) << file;
  }
}

// Every controller kind (its default gains, the arena's start) from the standoff on every
// contact model at the default approach speed: the landing stays under force.max = 12 N.
// rigid_bilateral holds the tool on the surface and cannot start off it: the scenario is refused.
struct Landing {
  std::string kind, contact;
  double peak;
};

TEST(SupervisedRun, EveryControllerKindOnEveryContactModelLandsUnderForceMax) {
  const std::vector<std::pair<std::string, std::string>> contacts = {
      {"kelvin_voigt", "{model: kelvin_voigt, stiffness: 1.0e5}"},
      {"hunt_crossley", "{model: hunt_crossley, stiffness: 1.0e5, exponent: 1.5, damping: 0.2}"},
      {"rigid_unilateral", "{model: rigid_unilateral}"}};
  // the rule base declared as data: the shipped 2-link file's, on the Panda's null space and
  // orientation gains
  const ControllerSpec declared =
      load_scenario(std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-rule-base.yaml").controller;
  std::vector<Landing> out;
  std::size_t i = 0;
  for (const ControllerKind& kind : controller_kinds()) {
    const std::size_t kind_index = i++;
    for (std::size_t j = 0; j < contacts.size(); ++j) {
      // under the sanitizers, kind i on contact model i mod 3 only: every kind and every model
      // (tests/support/sanitizers.hpp)
      if (test::kUnderSanitizers && j != kind_index % contacts.size()) continue;
      const auto& [name, contact] = contacts[j];
      const bool rule_base = kind.type == ControllerType::kFuzzyRuleBase;
      // the kind's default gains (its row's tuning start)
      const std::string block = kind.tune_start.empty() || rule_base
                                    ? "{type: " + kind.name + (kind.inertia ? ", inertia: 1.2}" : "}")
                                    : kind.tune_start;
      std::vector<Override> o = standoff(3.0, rule_base ? std::string() : block);
      o.push_back({"contact", contact});
      Scenario sc = load_scenario(kPanda, o);
      if (rule_base) {
        const ControllerSpec panda = sc.controller;
        sc.controller = declared;
        sc.controller.null_space = panda.null_space;
        sc.controller.orientation = panda.orientation;
      }
      const Metrics m = run_scenario(sc);
      EXPECT_EQ(m.status, "ok") << kind.name << " / " << name << ": " << m.failure
                                << m.safety_stop_reason;
      EXPECT_LT(m.first_contact_peak_N, 12.0) << kind.name << " / " << name;
      out.push_back({kind.name, name, m.first_contact_peak_N});
    }
  }
  for (const Landing& l : out) {
    std::printf("landing %-26s %-18s first_contact_peak_N %.3f\n", l.kind.c_str(),
                l.contact.c_str(), l.peak);
  }
  std::vector<Override> o = standoff(0.1);
  o.push_back({"contact", "{model: rigid_bilateral}"});
  EXPECT_THROW(Simulator(load_scenario(kPanda, o)), ScenarioError);
}

}  // namespace
}  // namespace fuzzyforce
