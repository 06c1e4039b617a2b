// The contact registry's rows (contact/registry.hpp): the four built-in kinds, their keys and
// readers (the scenario's `contact` map), their builders (src/contact/contact_model.cpp).
#include "fuzzyforce/contact/registry.hpp"

#include <fmt/format.h>

#include <limits>
#include <stdexcept>
#include <utility>

#include "builtin.hpp"
#include "fuzzyforce/core/registry.hpp"

namespace fuzzyforce {

namespace {

using schema::between;
using schema::Field;
using schema::non_negative;
using schema::positive;
using schema::Reader;

constexpr double kInf = std::numeric_limits<double>::infinity();

std::deque<ContactKind> builtin_kinds() {
  std::deque<ContactKind> k;
  k.push_back({"kelvin_voigt", "f_n = max(0, k_e delta + c_e d(delta)/dt): a linear spring and damper",
               ContactModelType::kKelvinVoigt, {"stiffness", "damping"},
               [](const Reader& r, const Field& f, ContactSpec& s) {
                 s.stiffness = r.number(r.child(f, "stiffness"), positive("N/m"));
                 s.damping =
                     r.number_or(r.child(f, "damping"), non_negative("N s/m"), s.damping);
               },
               contact_detail::make_kelvin_voigt});
  k.push_back({"hunt_crossley",
               "f_n = max(0, k_e delta^p (1 + c_hc d(delta)/dt)): damping that grows with the "
               "penetration (continuous at first contact)",
               ContactModelType::kHuntCrossley, {"stiffness", "exponent", "damping"},
               [](const Reader& r, const Field& f, ContactSpec& s) {
                 s.stiffness = r.number(r.child(f, "stiffness"), positive("N/m^p"));
                 s.exponent = r.number_or(r.child(f, "exponent"),
                                          between(1.0, false, kInf, false, "", ""), s.exponent);
                 s.damping = r.number_or(r.child(f, "damping"), non_negative("s/m"), s.damping);
               },
               contact_detail::make_hunt_crossley});
  k.push_back({"rigid_bilateral",
               "a rigid constraint d = 0 kept whatever the sign of its force (Baumgarte "
               "stabilised)",
               ContactModelType::kRigidBilateral, {"baumgarte_frequency"},
               [](const Reader& r, const Field& f, ContactSpec& s) {
                 s.baumgarte_frequency = r.number_or(r.child(f, "baumgarte_frequency"),
                                                     positive("rad/s"), s.baumgarte_frequency);
               },
               contact_detail::make_rigid_bilateral});
  k.push_back({"rigid_unilateral",
               "a rigid constraint that opens when its force would pull, with a Newton impact "
               "law of restitution e at a re-contact",
               ContactModelType::kRigidUnilateral, {"restitution", "baumgarte_frequency"},
               [](const Reader& r, const Field& f, ContactSpec& s) {
                 s.restitution = r.number_or(r.child(f, "restitution"),
                                             between(0.0, false, 1.0, false, "", ""),
                                             s.restitution);
                 s.baumgarte_frequency = r.number_or(r.child(f, "baumgarte_frequency"),
                                                     positive("rad/s"), s.baumgarte_frequency);
               },
               contact_detail::make_rigid_unilateral});
  return k;
}

Registry<ContactKind>& kinds() {
  static Registry<ContactKind> r(builtin_kinds());
  return r;
}

}  // namespace

const std::deque<ContactKind>& contact_kinds() { return kinds().rows(); }

const ContactKind* find_contact_kind(std::string_view name) { return kinds().find(name); }

const ContactKind* contact_kind_of(const ContactSpec& spec) {
  if (spec.model == ContactModelType::kRegistered) return find_contact_kind(spec.registered);
  for (const ContactKind& k : contact_kinds()) {
    if (k.type == spec.model) return &k;
  }
  return nullptr;
}

void register_contact_kind(ContactKind kind) {
  constexpr std::string_view kWho = "register_contact_kind";
  kinds().check_name(kWho, "contact", kind.name);
  if (kind.type != ContactModelType::kRegistered) {
    kinds().refuse(kWho, "type kRegistered (the built-in kinds' values are theirs)", kind.name);
  }
  if (!kind.read || !kind.build) kinds().refuse(kWho, "a row with a reader and a builder", kind.name);
  for (const auto& key : kind.keys) {
    if (key == "model" || key == "friction") {
      kinds().refuse(kWho, "its own keys besides model and friction", kind.name);
    }
  }
  kinds().add(std::move(kind));
}

std::string contact_kind_list(std::string_view last_separator) {
  return kinds().names(last_separator);
}

std::string contact_name(const ContactSpec& spec) {
  const ContactKind* k = contact_kind_of(spec);
  return k == nullptr ? std::string("unknown") : k->name;
}

std::unique_ptr<ContactModel> make_contact_model(const ContactSpec& spec) {
  const ContactKind* kind = contact_kind_of(spec);
  if (kind == nullptr) {
    throw std::invalid_argument(fmt::format(
        "contact.model: expected one of {}, found {}", contact_kind_list(", "),
        spec.model == ContactModelType::kRegistered ? "'" + spec.registered + "'"
                                                    : std::to_string(static_cast<int>(spec.model))));
  }
  std::unique_ptr<ContactModel> model = kind->build(spec);
  contact_detail::validate_friction(spec.friction);
  if (model == nullptr) {
    throw std::invalid_argument("contact.model: the builder of '" + kind->name +
                                "' returned no model");
  }
  return model;
}

}  // namespace fuzzyforce
