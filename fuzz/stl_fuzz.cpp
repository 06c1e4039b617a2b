// libFuzzer target for the STL reader (binary and ASCII, geometry/mesh.hpp) and the mesh built
// from what it reads (the watertight check, the AABB tree) with one query. Any input must either
// build or raise std::invalid_argument; anything else is a bug.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>

#include "fuzzyforce/geometry/mesh.hpp"
#include "reader_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const fuzzyforce::TriangleSoup soup =
        fuzzyforce::read_stl(fuzzyforce::fuzz::input_file("input.stl", data, size));
    const auto mesh = fuzzyforce::make_mesh(soup, fuzzyforce::Solid::kInside);
    fuzzyforce::SurfaceQuery q = fuzzyforce::make_surface_query(3);
    fuzzyforce::VectorX p = fuzzyforce::VectorX::Constant(3, 0.01);
    mesh->query(p, q);
  } catch (const std::invalid_argument&) {
    // the documented outcome for a bad file
  } catch (...) {
    std::abort();
  }
  return 0;
}
