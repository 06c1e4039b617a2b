#pragma once
/// \file registry.hpp
/// The contact registry: one row per environment model (contact.model), the only list of them.
/// A row holds the kind's scenario name, its documentation line, its own keys of the `contact`
/// map and their reader, and its builder (which checks the parameters it builds from). The
/// scenario loader and make_contact_model iterate the rows; `friction`, the tangential law, is
/// every kind's and read by the loader.
///
/// A kind from outside the library is one row too: register_contact_kind before loading a
/// scenario that names it; its parameters live in ContactSpec::params (std::any), its model is a
/// ContactModel of its own (contact_model.hpp: a compliant law overrides normal_force and
/// stiffness; a constraint overrides is_constraint, solve, opens, can_open and impact).

#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzyforce/contact/contact_model.hpp"
#include "fuzzyforce/contact/spec.hpp"
#include "fuzzyforce/schema/reader.hpp"

namespace fuzzyforce {

/// Reads a kind's own keys of the `contact` map into spec (after `model` and `friction`); fails
/// through `r` (ScenarioError naming FILE:LINE and the key).
using ContactKeysReader =
    std::function<void(const schema::Reader& r, const schema::Field& map, ContactSpec& spec)>;
/// Builds the model of a spec; throws std::invalid_argument naming the key for a parameter out
/// of its range (`contact.KEY: expected ..., found ...`).
using ContactBuilder = std::function<std::unique_ptr<ContactModel>(const ContactSpec& spec)>;

/// One contact kind.
struct ContactKind {
  std::string name;  ///< contact.model
  std::string doc;   ///< one line: the law
  /// The built-in kinds' enum value; kRegistered for one registered from outside.
  ContactModelType type = ContactModelType::kRegistered;
  /// Its own keys of the contact map besides `model` and `friction`, in the order messages list
  /// them.
  std::vector<std::string> keys;
  ContactKeysReader read;  ///< required
  ContactBuilder build;    ///< required
};

/// Every kind: the built-in ones (kelvin_voigt, hunt_crossley, rigid_bilateral,
/// rigid_unilateral), then the registered ones in registration order. References stay valid.
const std::deque<ContactKind>& contact_kinds();

/// The kind named `name`; nullptr for an unknown name.
const ContactKind* find_contact_kind(std::string_view name);

/// The row of a spec (by its enum value, or by `registered` for kRegistered); nullptr if none.
const ContactKind* contact_kind_of(const ContactSpec& spec);

/// Adds a kind. Throws std::invalid_argument for a malformed or taken name or a row without a
/// reader or a builder. Not thread-safe: call it before scenarios are loaded.
void register_contact_kind(ContactKind kind);

/// "kelvin_voigt, hunt_crossley, ... or rigid_unilateral": the kinds' names for a message.
std::string contact_kind_list(std::string_view last_separator = " or ");

/// contact.model of a spec, registered kinds included ("unknown" for a kind no row has).
std::string contact_name(const ContactSpec& spec);

}  // namespace fuzzyforce
