#pragma once
/// \file registry.hpp
/// The controller registry: one row per controller kind, the only list of them. A row holds the
/// kind's scenario name, its documentation line, its own keys of the `controller` map and their
/// reader, its builder, and its tuning box. The scenario loader, the controller factory, the
/// arena's tuner and the allocation test iterate the rows; nothing else names the kinds.
///
/// A kind from outside the library is one row too: register it (before loading a scenario that
/// names it) and `controller: {type: NAME, ...}` loads, runs, tunes and enters the arena like a
/// built-in one. Its parameters are its own type, stored by its reader in ControllerSpec::params
/// (std::any) and read back by its builder (tests/plugin/ registers one from outside).
///
///   register_controller_kind({.name = "force_p", .doc = "a P law on the normal force",
///                             .keys = {"gain"}, .inertia = false,
///                             .read = read_force_p, .build = build_force_p});

#include <any>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzyforce/control/controller.hpp"
#include "fuzzyforce/control/spec.hpp"
#include "fuzzyforce/schema/reader.hpp"

namespace fuzzyforce {

/// One searched gain of a kind's tuning box (`fuzzyforce tune`, arena/tune.hpp). Its value v
/// sets every key of `keys` to v times the matching `factors` entry (a scale of several keys,
/// e.g. the three d_m levels of the fuzzy rule set).
struct TunableGain {
  std::string name;               ///< as printed and in the tuned fragment's comment
  std::vector<std::string> keys;  ///< scenario key paths under controller (without the prefix)
  std::vector<double> factors;    ///< one per key
  double lo = 0.0, hi = 0.0;      ///< the box, lo < hi (lo > 0 when `log`)
  double start = 0.0;             ///< the kind's default, inside [lo, hi]
  bool log = true;                ///< searched in log(v) (else in v)
};

/// Reads a kind's own keys of the `controller` map `map` into `spec` (after the common keys
/// have been checked and, when the row says so, inertia read); fails through `r` (ScenarioError
/// naming FILE:LINE and the key).
using ControllerKeysReader =
    std::function<void(const schema::Reader& r, const schema::Field& map, ControllerSpec& spec)>;
/// Builds a kind's control law from its spec; throws std::invalid_argument (expected/found) for
/// parameters its reader could not check. `nominal` is the model the controller believes in.
using ControllerBuilder = std::function<std::unique_ptr<TaskSpaceController>(
    const ControllerSpec& spec, std::shared_ptr<const RobotModel> nominal,
    const ForceTargets& targets)>;

/// One controller kind.
struct ControllerKind {
  std::string name;  ///< controller.type in a scenario (letters, digits, '_')
  std::string doc;   ///< one line: what the law is (docs/controllers.md has the whole story)
  /// The built-in enum value, or ControllerType::kRegistered for a kind registered from outside
  /// (its spec then carries `registered` = name).
  ControllerType type = ControllerType::kRegistered;
  /// Its own keys of the controller map, besides `type` and the common ones (normal,
  /// normal_min_force, singular_threshold, singular_damping, null_space, orientation,
  /// payload_compensation), in the order messages list them.
  std::vector<std::string> keys;
  /// True: the common key inertia (m_m, kg, > 0) is required and read before `read`.
  bool inertia = true;
  ControllerKeysReader read;  ///< may be empty for a kind without own keys
  ControllerBuilder build;    ///< required
  /// The arena's tuning box; empty: the kind is not tuned nor compared by the arena.
  std::vector<TunableGain> tunables;
  /// The controller block (YAML flow) with the kind's default gains the tuner starts from;
  /// empty: `{type: NAME}`.
  std::string tune_start;
  /// Why an untuned kind has no box (printed by `fuzzyforce tune --controller NAME`).
  std::string not_tuned_because;
};

/// Every kind: the built-in ones in their documented order (the order of ControllerType), then
/// the registered ones in registration order. The references stay valid for the process.
const std::deque<ControllerKind>& controller_kinds();

/// The kind named `name`; nullptr for an unknown name.
const ControllerKind* find_controller_kind(std::string_view name);

/// The kind of a spec (its built-in type's row, or the registered row it names); nullptr when
/// a registered name is not (or no longer) known.
const ControllerKind* controller_kind_of(const ControllerSpec& spec);

/// Adds a kind. Throws std::invalid_argument for an empty or malformed name, a name already
/// taken, a row without a builder, or a row whose type is not kRegistered. Not thread-safe: call
/// it before scenarios are loaded (e.g. at the start of main).
void register_controller_kind(ControllerKind kind);

/// "impedance, fuzzy_unidirectional, ... or unidirectional": the kinds' names for a message.
std::string controller_kind_list(std::string_view last_separator = " or ");

}  // namespace fuzzyforce
