// libFuzzer target for the heightfield CSV reader (geometry/heightfield.hpp) and the surface
// built from its grid, with one query. Any input must either build or raise
// std::invalid_argument; anything else is a bug.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>

#include "fuzzyforce/geometry/heightfield.hpp"
#include "reader_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const fuzzyforce::HeightGrid grid =
        fuzzyforce::read_height_csv(fuzzyforce::fuzz::input_file("input.csv", data, size));
    const auto surface = fuzzyforce::make_heightfield(grid, Eigen::Vector3d::Zero(),
                                                      Eigen::Vector2d(0.01, 0.01),
                                                      fuzzyforce::Solid::kInside);
    fuzzyforce::SurfaceQuery q = fuzzyforce::make_surface_query(3);
    fuzzyforce::VectorX p = fuzzyforce::VectorX::Constant(3, 0.005);
    surface->query(p, q);
  } catch (const std::invalid_argument&) {
    // the documented outcome for a bad file
  } catch (...) {
    std::abort();
  }
  return 0;
}
