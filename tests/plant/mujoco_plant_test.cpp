// The MuJoCo plant (plant.engine: mujoco, docs/plants.md) against our engine: free motion of the
// paper's arm and of the vendor Panda to integration accuracy, a static press on each compliant
// contact model at the mapped penetration, the shipped plane and sphere tracked within 2 %, the
// MJCF that `fuzzyforce mjcf` writes loaded by MuJoCo itself, and what the plant refuses.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "fuzzyforce/control/controller.hpp"
#include "fuzzyforce/core/error.hpp"
#include "fuzzyforce/model/build.hpp"
#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/mujoco.hpp"
#include "fuzzyforce/sim/simulator.hpp"
#include "support/paper_scenario.hpp"
#include "support/random_urdf.hpp"
#include "support/temp_dir.hpp"

namespace fuzzyforce {
namespace {

std::string scenario_file(const std::string& name) {
  return std::string(FF_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

// a constant joint torque, with a joint-space damping on top when `damping` > 0
class ConstantTorque final : public Controller {
 public:
  explicit ConstantTorque(std::vector<double> tau) : tau_(std::move(tau)) {}
  Status update(const ControlInput& in, ControlOutput& out) noexcept override {
    out.tau = VectorQ::Zero(in.q.size());
    for (Eigen::Index i = 0; i < in.q.size(); ++i) out.tau[i] = tau_[static_cast<std::size_t>(i)];
    out.d_m = out.k_m = out.s = out.f_m = 0.0;
    return Status::kOk;
  }
  const char* type_name() const noexcept override { return "constant_torque"; }
  GainRange gain_range() const noexcept override { return {0.0, 0.0, 1e9, 1e9}; }

 private:
  std::vector<double> tau_;
};

// a pure force press: tau = -f J(q)^T n with the normal the simulator gives, no motion control
class Press final : public Controller {
 public:
  Press(std::shared_ptr<const RobotModel> arm, double f)
      : arm_(std::move(arm)), data_(make_data(*arm_)), f_(f) {}
  Status update(const ControlInput& in, ControlOutput& out) noexcept override {
    arm_->compute(in.q, in.dq, data_);
    out.tau = -f_ * (data_.J.transpose() * in.normal);
    out.d_m = out.k_m = out.s = out.f_m = 0.0;
    return Status::kOk;
  }
  const char* type_name() const noexcept override { return "press"; }
  GainRange gain_range() const noexcept override { return {0.0, 0.0, 1e9, 1e9}; }

 private:
  std::shared_ptr<const RobotModel> arm_;
  RobotData data_;
  double f_;
};

// q(t) of a run at every step boundary
std::vector<VectorQ> trajectory(const Scenario& sc, std::unique_ptr<Controller> law) {
  Simulator sim(sc, std::move(law));
  std::vector<VectorQ> q{sim.sample().q};
  while (sim.step_index() < sim.total_steps()) {
    EXPECT_EQ(sim.step(), Status::kOk) << sim.failure();
    if (!sim.failure().empty()) break;
    q.push_back(sim.sample().q);
  }
  return q;
}

double max_difference(const std::vector<VectorQ>& a, const std::vector<VectorQ>& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    worst = std::max(worst, (a[k] - b[k]).cwiseAbs().maxCoeff());
  }
  return worst;
}

Scenario on_mujoco(Scenario sc) {
  sc.plant_engine = PlantEngine::kMujoco;
  return sc;
}

// q(t) on both engines with the constant torque tau: the arm swings by more than `swing` rad
// and the two agree to 1e-9 rad (below)
void expect_free_motion_agrees(const Scenario& sc, const std::vector<double>& tau, double swing,
                               const char* what) {
  const auto ours = trajectory(sc, std::make_unique<ConstantTorque>(tau));
  const auto theirs = trajectory(on_mujoco(sc), std::make_unique<ConstantTorque>(tau));
  const double diff = max_difference(ours, theirs);
  EXPECT_GT((ours.back() - ours.front()).cwiseAbs().maxCoeff(), swing) << what;
  EXPECT_LT(diff, 1e-9) << what;
  ::testing::Test::RecordProperty("max_q_diff_rad", std::to_string(diff));
  std::printf("free motion, %s: max |q diff| = %.3g rad\n", what, diff);
}

// Free motion: both engines integrate the same rigid-body model with the same classical RK4 at
// the same dt and the same held torque, so q(t) may differ only by the rounding of two
// different evaluations of M, C, G (about 1e-16 relative per step) grown by the dynamics over
// the run: 1e-9 rad bounds that with margin, while one RK4 step's own truncation error at dt =
// 1e-4 s (about (w dt)^5) or a 6-digit model number (1e-6 relative) would be far above it.
TEST(MujocoFreeMotion, PaperArmEqualsOurEngine) {
  Scenario sc = testing::paper_scenario(ContactModelType::kKelvinVoigt, 1.0);
  sc.disturbances.clear();
  sc.surface.center = {5.0, 5.0};  // far away: no contact
  const std::vector<double> tau{0.3, -0.2};
  expect_free_motion_agrees(sc, tau, 0.5, "paper arm, 1 s");
}

TEST(MujocoFreeMotion, VendorPandaEqualsOurEngine) {
  const std::string panda = std::string(FF_SOURCE_DIR) + "/tests/data/vendors/panda/panda.urdf";
  const Scenario sc = load_scenario(scenario_file("panda-plane-circle"),
                                    {{"robot.file", panda},
                                     {"surface.point", "[0.5, 0.0, -5.0]"},  // no contact
                                     {"disturbances", "[]"},
                                     {"simulation.duration", "0.5"},
                                     {"metrics.from", "0"}});
  const std::vector<double> tau{0.5, -1.0, 0.3, 0.8, -0.2, 0.4, 0.1};
  expect_free_motion_agrees(sc, tau, 0.1, "vendor Panda, 0.5 s");
}

// seeded random chains (tests/support/random_urdf.hpp: revolute, continuous and prismatic
// joints, default axes, massive fixed links folded into their parents, a massive tip) through
// MuJoCo's URDF importer: the same free motion as our SerialChain
TEST(MujocoFreeMotion, RandomChainsEqualOurEngine) {
  const testing::TempDir dir;
  for (std::uint64_t seed : {11u, 12u, 13u, 14u, 15u, 16u}) {
    testing::RandomUrdfOptions opt;
    opt.force_prismatic = seed % 2 == 0;
    const testing::RandomUrdf u = testing::random_urdf(seed, opt);
    Scenario sc = testing::paper_scenario(ContactModelType::kKelvinVoigt, 0.3);
    sc.disturbances.clear();
    sc.robot.type = "urdf";
    sc.robot.file = dir.write("chain" + std::to_string(seed) + ".urdf", u.xml);
    sc.robot.base = u.base;
    sc.robot.tip = u.tip;
    sc.robot.task = TaskKind::kPosition;
    sc.robot.gravity = {0.0, 0.0, -9.81};
    sc.plant = sc.robot;
    sc.surface = SurfaceSpec{};
    sc.surface.type = "plane";
    sc.surface.point = {0.0, 0.0, -100.0};  // far below: no contact
    sc.surface.normal = {0.0, 0.0, 1.0};
    // start mid-range, the reference held at the tool's start
    VectorQ q0(u.dof);
    sc.initial.q.clear();
    for (int i = 0; i < u.dof; ++i) {
      const auto [lo, hi] = u.range[static_cast<std::size_t>(i)];
      q0[i] = 0.5 * (lo + hi);
      sc.initial.q.push_back(q0[i]);
    }
    sc.initial.at_reference = false;
    sc.initial.q_rest = sc.initial.q;
    VectorX x0;
    make_robot(sc.robot)->forward_kinematics(q0, x0);
    sc.trajectory = TrajectorySpec{};
    sc.trajectory.type = TrajectoryType::kHold;
    sc.trajectory.point = {x0[0], x0[1], x0[2]};
    sc.metrics.from = 0.0;
    std::vector<double> tau(static_cast<std::size_t>(u.dof), 0.05);
    expect_free_motion_agrees(sc, tau, 1e-3,
                              ("random chain " + std::to_string(seed) + ", 0.3 s").c_str());
  }
}

// A steady press on a line (the paper's arm, no gravity): the tool pushed along -n with f, the
// contact's force must balance it at the penetration the contact law gives for f
struct Pressed {
  double fn = 0.0, delta = 0.0;
};

Scenario press_scenario(ContactModelType model, PlantEngine engine, double f) {
  Scenario sc = testing::paper_scenario(model, 1.0);
  sc.disturbances.clear();
  sc.robot.gravity = {0.0, 0.0};
  sc.surface.type = "line";
  sc.surface.point = {0.8, -0.1};  // through the reference's start, the circle's top
  sc.surface.normal = {0.0, 1.0};
  sc.contact.stiffness = model == ContactModelType::kHuntCrossley ? 3e5 : 1e4;
  sc.contact.damping = model == ContactModelType::kHuntCrossley ? 5.0 : 40.0;
  sc.force.desired = f;
  sc.plant_engine = engine;
  return sc;
}

Pressed press(ContactModelType model, PlantEngine engine, double f) {
  const Scenario sc = press_scenario(model, engine, f);
  Simulator sim(sc, std::make_unique<Press>(make_robot(sc.robot), f));
  while (sim.step_index() < sim.total_steps()) {
    EXPECT_EQ(sim.step(), Status::kOk) << sim.failure();
    if (!sim.failure().empty()) break;
  }
  return {sim.sample().fn, sim.sample().delta};
}

TEST(MujocoStaticPress, KelvinVoigtReachesTheMappedPenetration) {
  const double f = 10.0, k = 1e4;
  for (PlantEngine e : {PlantEngine::kFuzzyforce, PlantEngine::kMujoco}) {
    const Pressed p = press(ContactModelType::kKelvinVoigt, e, f);
    EXPECT_NEAR(p.fn, f, 1e-6 * f) << to_string(e);
    EXPECT_NEAR(p.delta, f / k, 1e-6 * f / k) << to_string(e);
    std::printf("kelvin_voigt press %g N on %s: fn %.9g N, penetration %.9g m (f/k %.9g m)\n", f,
                to_string(e), p.fn, p.delta, f / k);
  }
}

TEST(MujocoStaticPress, HuntCrossleyReachesItsPenetrationAtTheDesiredForce) {
  // exact at force.desired (the secant's point); pressed harder, the linear law departs from it
  const double f = 10.0, k = 3e5, p15 = 1.5;
  const double delta = std::pow(f / k, 1.0 / p15);
  for (PlantEngine e : {PlantEngine::kFuzzyforce, PlantEngine::kMujoco}) {
    const Pressed p = press(ContactModelType::kHuntCrossley, e, f);
    EXPECT_NEAR(p.fn, f, 1e-6 * f) << to_string(e);
    EXPECT_NEAR(p.delta, delta, 1e-6 * delta) << to_string(e);
    std::printf("hunt_crossley press %g N on %s: fn %.9g N, penetration %.9g m ((f/k)^(1/p) %.9g m)\n",
                f, to_string(e), p.fn, p.delta, delta);
  }
}

// MuJoCo's model of a scenario, loaded from mujoco_scene's text (null on failure)
mjModel* load_scene(const Scenario& sc, std::string& error) {
  const std::string text = mujoco_scene(sc);
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  if (mj_makeEmptyFileVFS(&vfs, "scene.xml", static_cast<int>(text.size())) != 0) return nullptr;
  std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, "scene.xml")], text.data(), text.size());
  std::array<char, 1024> err{};
  mjModel* m = mj_loadXML("scene.xml", &vfs, err.data(), static_cast<int>(err.size()));
  mj_deleteVFS(&vfs);
  error = err.data();
  return m;
}

// rigid_unilateral is MuJoCo's stiffest stable contact at dt (solref 2 dt, critically damped,
// impedance 0.9999): the press is held, stably, at delta = (1 - d) A (2 dt)^2 f
TEST(MujocoStaticPress, RigidUnilateralIsMujocosStiffestContact) {
  const double f = 10.0;
  const Scenario sc = press_scenario(ContactModelType::kRigidUnilateral, PlantEngine::kMujoco, f);
  std::string error;
  mjModel* m = load_scene(sc, error);
  ASSERT_NE(m, nullptr) << error;
  const double A = m->body_invweight0[2 * m->geom_bodyid[mj_name2id(m, mjOBJ_GEOM, "ff_tool")]];
  mj_deleteModel(m);
  const double tc = 2.0 * sc.simulation.dt, d = kMujocoRigidImpedance;
  const double expected = (1.0 - d) * A * tc * tc * f;
  const Pressed p = press(ContactModelType::kRigidUnilateral, PlantEngine::kMujoco, f);
  EXPECT_NEAR(p.fn, f, 1e-6 * f);
  EXPECT_NEAR(p.delta, expected, 1e-3 * expected);
  std::printf("rigid_unilateral press %g N on mujoco: fn %.9g N, penetration %.4g m "
              "((1 - d) A tc^2 f = %.4g m, k = %.4g N/m)\n",
              f, p.fn, p.delta, expected, f / expected);
}

// the worst |fn - f_dm| over the steady windows [1, 1.9] s and [3, T] s, and the separations
struct Tracking {
  double force_dev = 0.0, mean_err = 0.0, rms_err = 0.0;
  long separations = 0;
};

Tracking track(const Scenario& sc) {
  Simulator sim(sc);
  const double f_dm = sc.force.desired;
  Tracking t;
  bool in_contact = true;
  long n = 0;
  while (sim.step_index() < sim.total_steps()) {
    EXPECT_EQ(sim.step(), Status::kOk) << sim.failure();
    if (!sim.failure().empty()) break;
    const SimSample& x = sim.sample();
    const bool c = x.fn > 0.0;
    if (in_contact && !c) ++t.separations;
    in_contact = c;
    if ((x.t >= 1.0 && x.t <= 1.9) || x.t >= 3.0) {
      t.force_dev = std::max(t.force_dev, std::abs(x.fn - f_dm));
      t.mean_err += x.fn - f_dm;
      t.rms_err += (x.fn - f_dm) * (x.fn - f_dm);
      ++n;
    }
  }
  t.mean_err /= static_cast<double>(std::max(n, 1L));
  t.rms_err = std::sqrt(t.rms_err / static_cast<double>(std::max(n, 1L)));
  return t;
}

class MujocoShipped : public ::testing::TestWithParam<const char*> {};

// the Panda's plane and the UR5e's sphere (frictionless: friction is not yet on the mujoco
// engine) with their own controller: within 2 % of f_dm in steady state and no separation on
// both engines
TEST_P(MujocoShipped, TracksTheDesiredForceWithinTwoPercent) {
  const std::string name = GetParam();
  for (const char* engine : {"fuzzyforce", "mujoco"}) {
    const Scenario sc = load_scenario(scenario_file(name), {{"simulation.duration", "4.0"},
                                                            {"contact.friction.coefficient", "0"},
                                                            {"plant.engine", engine}});
    const Tracking t = track(sc);
    const double f_dm = sc.force.desired;
    EXPECT_EQ(t.separations, 0) << name << " " << engine;
    EXPECT_LT(t.force_dev, 0.02 * f_dm) << name << " " << engine;
    std::printf("%s on %s: worst |fn - f_d| %.4g N, mean %.4g N, RMS %.4g N (f_d %g N)\n",
                name.c_str(), engine, t.force_dev, t.mean_err, t.rms_err, f_dm);
  }
}

INSTANTIATE_TEST_SUITE_P(PlaneAndSphere, MujocoShipped,
                         ::testing::Values("panda-plane-circle", "ur5e-sphere-polish"),
                         [](const ::testing::TestParamInfo<const char*>& i) {
                           std::string n = i.param;
                           for (char& ch : n) {
                             if (ch == '-') ch = '_';
                           }
                           return n;
                         });

// `fuzzyforce mjcf`'s text is a model MuJoCo loads on its own: the arm's joints, the tool's
// sphere, the workpiece and the mapped solref
TEST(MujocoScene, LoadsInMujocoWithTheMappedContact) {
  for (const char* name : {"huang2003-fuzzy", "huang2003-urdf", "panda-plane-circle",
                           "ur5e-sphere-polish"}) {
    const Scenario sc =
        load_scenario(scenario_file(name), {{"contact.friction.coefficient", "0"}});
    std::string error;
    mjModel* m = load_scene(sc, error);
    ASSERT_NE(m, nullptr) << name << ": " << error;
    const Simulator sim(sc);
    EXPECT_EQ(m->nv, sim.plant().dof()) << name;
    EXPECT_EQ(m->opt.integrator, mjINT_RK4) << name;
    EXPECT_DOUBLE_EQ(m->opt.timestep, sc.simulation.dt) << name;
    const int tool = mj_name2id(m, mjOBJ_GEOM, "ff_tool");
    const int work = mj_name2id(m, mjOBJ_GEOM, "ff_workpiece");
    ASSERT_GE(tool, 0) << name;
    ASSERT_GE(work, 0) << name;
    // solref = -(1 - d) A (k, c) with A the tool body's inverse weight
    const double A = m->body_invweight0[2 * m->geom_bodyid[tool]];
    EXPECT_NEAR(m->geom_solref[2 * work], -(1.0 - kMujocoImpedance) * A * sc.contact.stiffness,
                1e-12 * A * sc.contact.stiffness)
        << name;
    mj_deleteModel(m);
  }
}

// what the plant cannot take is refused at load, in one line naming the key
TEST(MujocoRefusals, NameTheKeyAndTheWayOut) {
  const auto message = [](const std::string& name, std::vector<Override> o) {
    o.push_back({"plant.engine", "mujoco"});
    try {
      const Simulator sim(load_scenario(scenario_file(name), o));
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string rigid = message("huang2003-fuzzy", {{"contact", "{model: rigid_bilateral}"}});
  EXPECT_NE(rigid.find("contact.model: rigid_bilateral is not on the mujoco engine: MuJoCo's "
                       "contact cannot pull"),
            std::string::npos)
      << rigid;
  const std::string bounce =
      message("huang2003-fuzzy", {{"contact", "{model: rigid_unilateral, restitution: 0.5}"}});
  EXPECT_NE(bounce.find("contact.restitution: 0.5"), std::string::npos) << bounce;
  const std::string friction = message("ur5e-sphere-polish", {});
  EXPECT_NE(friction.find("contact.friction"), std::string::npos) << friction;
  const std::string hfield = message("panda-heightfield-raster", {});
  EXPECT_NE(hfield.find("surface.type: heightfield is not yet on the mujoco engine"),
            std::string::npos)
      << hfield;
  const std::string mesh = message("ur5e-mesh-contour", {});
  EXPECT_NE(mesh.find("surface.type: mesh"), std::string::npos) << mesh;
  for (const std::string& m : {rigid, bounce, friction, hfield, mesh}) {
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  // a bad engine name is the loader's one line
  try {
    load_scenario(scenario_file("huang2003-fuzzy"), {{"plant.engine", "bullet"}});
    ADD_FAILURE() << "plant.engine: bullet accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("plant.engine"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mujoco"), std::string::npos) << e.what();
  }
}

// plant.engine alone keeps the plant robot's arm (the evaluation shared with the controller)
TEST(MujocoEngineKey, AloneLeavesThePlantUngiven) {
  const Scenario sc = load_scenario(scenario_file("huang2003-fuzzy"), {{"plant.engine", "mujoco"}});
  EXPECT_EQ(sc.plant_engine, PlantEngine::kMujoco);
  EXPECT_FALSE(sc.plant_given);
  const Scenario both = load_scenario(scenario_file("huang2003-fuzzy"),
                                      {{"plant.engine", "mujoco"}, {"plant.masses", "[0.12, 0.12]"}});
  EXPECT_TRUE(both.plant_given);
  EXPECT_EQ(both.plant.masses, (std::vector<double>{0.12, 0.12}));
  EXPECT_EQ(load_scenario(scenario_file("huang2003-fuzzy")).plant_engine, PlantEngine::kFuzzyforce);
}

}  // namespace
}  // namespace fuzzyforce
