// A contact model added from outside the library, through the public registration API only
// (contact/registry.hpp, contact/contact_model.hpp, schema/reader.hpp): Hertz's law of two
// elastic bodies, f_n = k delta^(3/2), with its own key, its own parameter type and one row. It
// loads from a scenario, runs, and is refused with the loader's messages, as a built-in kind is.
#include <gtest/gtest.h>

#include <algorithm>
#include <any>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "fuzzyforce/contact/registry.hpp"
#include "fuzzyforce/core/error.hpp"
#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/simulator.hpp"
#include "support/traces.hpp"

namespace {

using namespace fuzzyforce;

struct HertzParams {
  double modulus = 0.0;  // k, N/m^1.5: the contact stiffness of Hertz's sphere-plane law
};

class HertzContact final : public ContactModel {
 public:
  HertzContact(const FrictionSpec& friction, const HertzParams& p)
      : ContactModel(friction), k_(p.modulus) {}
  ContactModelType type() const noexcept override { return ContactModelType::kRegistered; }
  bool is_constraint() const noexcept override { return false; }
  double normal_force(double delta, double) const noexcept override {
    if (!(delta > 0.0)) return 0.0;
    return k_ * std::pow(delta, 1.5);
  }
  double stiffness(double delta, double f_nominal) const noexcept override {
    // df/ddelta = 1.5 k delta^0.5, at the larger of delta and the penetration carrying f_nominal
    const double d0 = std::pow(std::max(f_nominal, 1e-3) / k_, 1.0 / 1.5);
    return 1.5 * k_ * std::pow(std::max(delta, d0), 0.5);
  }

 private:
  double k_;
};

ContactKind hertz_row() {
  ContactKind k;
  k.name = "hertz";
  k.doc = "f_n = k delta^(3/2): Hertz's elastic sphere on a plane, no damping (a test plugin)";
  k.keys = {"modulus"};
  k.read = [](const schema::Reader& r, const schema::Field& f, ContactSpec& spec) {
    spec.params = HertzParams{r.number(r.child(f, "modulus"), schema::positive("N/m^1.5"))};
  };
  k.build = [](const ContactSpec& spec) -> std::unique_ptr<ContactModel> {
    const auto& p = std::any_cast<const HertzParams&>(spec.params);
    if (!(p.modulus > 0.0)) throw std::invalid_argument("contact.modulus: expected a number > 0");
    return std::make_unique<HertzContact>(spec.friction, p);
  };
  return k;
}

const bool kRegistered = [] {
  register_contact_kind(hertz_row());
  return true;
}();

const std::string kPaper = std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-impedance.yaml";

Scenario paper_with(const std::string& contact) {
  return load_scenario(kPaper, {{"contact", contact}, {"simulation.duration", "3.0"}});
}

TEST(RegisteredContact, IsOneRowOfTheRegistry) {
  ASSERT_TRUE(kRegistered);
  const ContactKind* k = find_contact_kind("hertz");
  ASSERT_NE(k, nullptr);
  EXPECT_EQ(&contact_kinds().back(), k);  // after the built-in kinds
  EXPECT_EQ(contact_kind_list(), "kelvin_voigt, hunt_crossley, rigid_bilateral, rigid_unilateral or hertz");
  // registration refuses a taken name, a built-in's type value, a row without a builder
  EXPECT_THROW(register_contact_kind(hertz_row()), std::invalid_argument);
  ContactKind typed = hertz_row();
  typed.name = "hertz2";
  typed.type = ContactModelType::kKelvinVoigt;
  EXPECT_THROW(register_contact_kind(typed), std::invalid_argument);
  ContactKind unbuilt = hertz_row();
  unbuilt.name = "hertz3";
  unbuilt.build = nullptr;
  EXPECT_THROW(register_contact_kind(unbuilt), std::invalid_argument);
}

// Loaded from YAML and run, it is the law it declares: Hertz's law is Hunt-Crossley with
// exponent 3/2 and no damping, so the two runs agree step by step, to the last bit; a different
// modulus parts them.
TEST(RegisteredContact, LoadsFromYamlAndRunsTheLawItDeclares) {
  const Scenario ours = paper_with("{model: hertz, modulus: 3.0e6}");
  EXPECT_EQ(ours.contact.model, ContactModelType::kRegistered);
  EXPECT_EQ(contact_name(ours.contact), "hertz");
  EXPECT_EQ(std::any_cast<const HertzParams&>(ours.contact.params).modulus, 3.0e6);
  const Scenario builtin =
      paper_with("{model: hunt_crossley, stiffness: 3.0e6, exponent: 1.5, damping: 0}");
  Simulator a(ours);
  Simulator b(builtin);
  double peak = 0.0;
  int steps = 0;
  while (a.time() < 3.0 - 1e-12) {
    ASSERT_EQ(a.step(), Status::kOk) << a.failure();
    ASSERT_EQ(b.step(), Status::kOk) << b.failure();
    ASSERT_EQ(a.sample().fn, b.sample().fn) << "t = " << a.time();
    peak = std::max(peak, a.sample().fn);
    ++steps;
  }
  EXPECT_GT(steps, 1000);
  EXPECT_GT(peak, 1.0);  // in contact: the comparison is not of zeros

  Simulator c(paper_with("{model: hertz, modulus: 1.0e6}"));
  Simulator d(builtin);
  EXPECT_TRUE(fuzzyforce::testing::forces_part(c, d, 20000));
}

TEST(RegisteredContact, IsRefusedWithTheLoadersMessages) {
  auto error = [](const std::string& contact) {
    try {
      paper_with(contact);
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("(loaded)");
  };
  const std::string negative = error("{model: hertz, modulus: -1}");
  EXPECT_NE(negative.find("contact.modulus (from --set): expected a number > 0 (N/m^1.5), found -1"),
            std::string::npos)
      << negative;
  const std::string other = error("{model: hertz, modulus: 1e6, stiffness: 1e5}");
  EXPECT_NE(other.find("'stiffness'"), std::string::npos) << other;
  const std::string typo = error("{model: herz, modulus: 1e6}");
  EXPECT_NE(typo.find("did you mean 'hertz'"), std::string::npos) << typo;
  // friction is every kind's, the registered one's too
  const Scenario rough = paper_with("{model: hertz, modulus: 3.0e6, friction: {coefficient: 0.2}}");
  EXPECT_EQ(rough.contact.friction.coefficient, 0.2);
  EXPECT_TRUE(make_contact_model(rough.contact)->has_friction());
}

}  // namespace
