// make_contact_model validates what it builds: a Scenario built in code (not read from YAML)
// with a contact parameter out of its range is refused, naming the key and the value in the
// loader's words (the loader's own messages for the same mistakes: tests/scenario/loader_mutations*_test.cpp)
#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "fuzzyforce/contact/contact_model.hpp"
#include "fuzzyforce/core/error.hpp"
#include "fuzzyforce/sim/simulator.hpp"
#include "support/paper_scenario.hpp"

namespace fuzzyforce {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct BadContact {
  const char* name;
  ContactModelType model;
  std::function<void(ContactSpec&)> spoil;
  const char* message;  // make_contact_model's; the simulator's adds "test.yaml: "
};

void PrintTo(const BadContact& c, std::ostream* os) { *os << c.name; }

const BadContact kBad[] = {
    {"stiffness_negative", ContactModelType::kKelvinVoigt, [](ContactSpec& c) { c.stiffness = -5; },
     "contact.stiffness: expected a number > 0 (N/m), found -5"},
    {"stiffness_zero", ContactModelType::kKelvinVoigt, [](ContactSpec& c) { c.stiffness = 0; },
     "contact.stiffness: expected a number > 0 (N/m), found 0"},
    {"stiffness_nan", ContactModelType::kKelvinVoigt, [](ContactSpec& c) { c.stiffness = kNaN; },
     "contact.stiffness: expected a finite number > 0 (N/m), found nan"},
    {"stiffness_inf", ContactModelType::kKelvinVoigt, [](ContactSpec& c) { c.stiffness = kInf; },
     "contact.stiffness: expected a finite number > 0 (N/m), found inf"},
    {"damping_negative", ContactModelType::kKelvinVoigt, [](ContactSpec& c) { c.damping = -1; },
     "contact.damping: expected a number >= 0 (N s/m), found -1"},
    {"damping_inf", ContactModelType::kKelvinVoigt, [](ContactSpec& c) { c.damping = kInf; },
     "contact.damping: expected a finite number >= 0 (N s/m), found inf"},
    {"hunt_crossley_stiffness", ContactModelType::kHuntCrossley,
     [](ContactSpec& c) { c.stiffness = -1e5; },
     "contact.stiffness: expected a number > 0 (N/m^p), found -100000"},
    {"hunt_crossley_exponent", ContactModelType::kHuntCrossley,
     [](ContactSpec& c) { c.exponent = 0.5; }, "contact.exponent: expected a number >= 1, found 0.5"},
    {"hunt_crossley_exponent_nan", ContactModelType::kHuntCrossley,
     [](ContactSpec& c) { c.exponent = kNaN; },
     "contact.exponent: expected a finite number >= 1, found nan"},
    {"hunt_crossley_damping", ContactModelType::kHuntCrossley,
     [](ContactSpec& c) { c.damping = -0.2; },
     "contact.damping: expected a number >= 0 (s/m), found -0.2"},
    {"restitution_above_one", ContactModelType::kRigidUnilateral,
     [](ContactSpec& c) { c.restitution = 1.5; },
     "contact.restitution: expected a number in [0, 1], found 1.5"},
    {"restitution_negative", ContactModelType::kRigidUnilateral,
     [](ContactSpec& c) { c.restitution = -0.1; },
     "contact.restitution: expected a number in [0, 1], found -0.1"},
    {"restitution_nan", ContactModelType::kRigidUnilateral,
     [](ContactSpec& c) { c.restitution = kNaN; },
     "contact.restitution: expected a finite number in [0, 1], found nan"},
    {"baumgarte_zero", ContactModelType::kRigidBilateral,
     [](ContactSpec& c) { c.baumgarte_frequency = 0; },
     "contact.baumgarte_frequency: expected a number > 0 (rad/s), found 0"},
    {"baumgarte_unilateral", ContactModelType::kRigidUnilateral,
     [](ContactSpec& c) { c.baumgarte_frequency = -50; },
     "contact.baumgarte_frequency: expected a number > 0 (rad/s), found -50"},
    {"friction_coefficient", ContactModelType::kKelvinVoigt,
     [](ContactSpec& c) { c.friction.coefficient = -0.3; },
     "contact.friction.coefficient: expected a number >= 0, found -0.3"},
    {"friction_coefficient_nan", ContactModelType::kRigidBilateral,
     [](ContactSpec& c) { c.friction.coefficient = kNaN; },
     "contact.friction.coefficient: expected a finite number >= 0, found nan"},
    {"friction_velocity_threshold", ContactModelType::kKelvinVoigt,
     [](ContactSpec& c) {
       c.friction.coefficient = 0.3;
       c.friction.velocity_threshold = 0;
     },
     "contact.friction.velocity_threshold: expected a number > 0 (m/s), found 0"},
    {"friction_model", ContactModelType::kKelvinVoigt,
     [](ContactSpec& c) { c.friction.model = static_cast<FrictionModel>(7); },
     "contact.friction.model: expected one of regularized, stick_slip, found 7"},
    {"model", ContactModelType::kKelvinVoigt,
     [](ContactSpec& c) { c.model = static_cast<ContactModelType>(9); },
     "contact.model: expected one of kelvin_voigt, hunt_crossley, rigid_bilateral, "
     "rigid_unilateral, found 9"},
};

class BadContactParameter : public ::testing::TestWithParam<BadContact> {};

TEST_P(BadContactParameter, TheBuilderRefusesIt) {
  const BadContact& c = GetParam();
  ContactSpec spec = testing::paper_scenario(c.model).contact;
  c.spoil(spec);
  try {
    make_contact_model(spec);
    FAIL() << "make_contact_model accepted it";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), c.message);
  }
}

TEST_P(BadContactParameter, TheSimulatorRefusesAScenarioBuiltInCode) {
  const BadContact& c = GetParam();
  Scenario sc = testing::paper_scenario(c.model, 0.1);
  c.spoil(sc.contact);
  try {
    Simulator sim(sc);
    FAIL() << "the simulator accepted it";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), std::string("test.yaml: ") + c.message);
  }
}

INSTANTIATE_TEST_SUITE_P(EveryKey, BadContactParameter, ::testing::ValuesIn(kBad),
                         [](const ::testing::TestParamInfo<BadContact>& i) {
                           return std::string(i.param.name);
                         });

// only the keys of the model are checked (a rigid model's stiffness is unused, 0 by default);
// the edges of each range are accepted
TEST(ContactValidation, AcceptsTheEdgesAndIgnoresTheKeysOfOtherModels) {
  for (ContactModelType m : {ContactModelType::kRigidBilateral, ContactModelType::kRigidUnilateral}) {
    ContactSpec rigid;
    rigid.model = m;
    rigid.stiffness = -1.0;
    rigid.exponent = 0.0;
    EXPECT_NO_THROW(make_contact_model(rigid)) << to_string(m);
  }
  ContactSpec edges;
  edges.model = ContactModelType::kRigidUnilateral;
  edges.restitution = 1.0;
  EXPECT_NO_THROW(make_contact_model(edges));
  edges.restitution = 0.0;
  EXPECT_NO_THROW(make_contact_model(edges));
  ContactSpec hc;
  hc.model = ContactModelType::kHuntCrossley;
  hc.stiffness = 1e5;
  hc.exponent = 1.0;
  hc.damping = 0.0;
  hc.restitution = 7.0;  // not hunt_crossley's
  EXPECT_NO_THROW(make_contact_model(hc));
}

}  // namespace
}  // namespace fuzzyforce
