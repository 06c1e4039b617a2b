#pragma once
/// \file registry.hpp
/// The surface registry: one row per workpiece kind (surface.type), the only list of them. A row
/// holds the kind's scenario name, its documentation line, the space it lives in, its keys of the
/// `surface` map and their reader, its builder and its description for reports. The scenario
/// loader and make_surface iterate the rows. The run viewer draws the built-in kinds from their
/// specs and any other kind by sampling its own closest-point query (src/view/surface_view.cpp).
///
/// A kind from outside the library is one row too: register_surface_kind before loading a
/// scenario that names it. Its parameters are fields of SurfaceSpec, which every kind shares.

#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzyforce/geometry/spec.hpp"
#include "fuzzyforce/geometry/surface.hpp"
#include "fuzzyforce/schema/reader.hpp"

namespace fuzzyforce {

/// Reads a kind's keys of the `surface` map (all but type and solid) into spec; fails through
/// `r` (ScenarioError naming FILE:LINE and the key).
using SurfaceKeysReader =
    std::function<void(const schema::Reader& r, const schema::Field& map, SurfaceSpec& spec)>;
/// Builds the surface of a spec; throws std::invalid_argument (expected/got) or SpecError.
using SurfaceBuilder = std::function<std::shared_ptr<const Surface>(const SurfaceSpec& spec)>;

/// One surface kind.
struct SurfaceKind {
  std::string name;  ///< surface.type
  std::string doc;   ///< one line: what the workpiece is
  /// 2: a planar curve (points and directions with 2 values, a planar task), 3: a surface
  int space = 3;
  /// Its keys of the surface map after `type`, `solid` included, in the order messages list them.
  std::vector<std::string> keys;
  SurfaceKeysReader read;  ///< required
  SurfaceBuilder build;    ///< required
  /// The workpiece in words for a report (e.g. "circle, centre (0.8, -0.4), radius 0.3 m"),
  /// without the solid side.
  std::function<std::string(const SurfaceSpec& spec)> describe;
};

/// Every kind: the built-in ones (circle, line, ellipse, plane, sphere, cylinder, heightfield,
/// mesh), then the registered ones in registration order. References stay valid.
const std::deque<SurfaceKind>& surface_kinds();

/// The kind named `name`; nullptr for an unknown name.
const SurfaceKind* find_surface_kind(std::string_view name);

/// Adds a kind. Throws std::invalid_argument for a malformed or taken name, a space other than
/// 2 or 3, or a row without a reader or a builder. Not thread-safe: call it before scenarios are
/// loaded.
void register_surface_kind(SurfaceKind kind);

/// "circle, line, ... or mesh": the kinds' names for a message.
std::string surface_kind_list(std::string_view last_separator = " or ");

}  // namespace fuzzyforce
