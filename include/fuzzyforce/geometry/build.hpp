#pragma once
/// \file build.hpp
/// surface spec to Surface: throws std::invalid_argument with an expected/got message (for a
/// file's surface, a SpecError whose subject is surface.file).

#include <memory>

#include "fuzzyforce/geometry/spec.hpp"
#include "fuzzyforce/geometry/surface.hpp"

namespace fuzzyforce {

/// The surface of a spec. Surfaces are immutable, so the result is shared: a surface read from a
/// file (heightfield, mesh), whose building can take a fraction of a second (a mesh of 76800
/// triangles), is kept in a process-wide cache of the last kSurfaceCacheSize built, and a spec
/// equal in every field whose file still has the same size and modification time gets the one
/// already built (the scenario loader's check and the simulator then build it once, and so do
/// the runs of a sweep in one process). Thread-safe.
std::shared_ptr<const Surface> make_surface(const SurfaceSpec& spec);

/// How many file-based surfaces make_surface keeps.
inline constexpr int kSurfaceCacheSize = 4;

}  // namespace fuzzyforce
