// libFuzzer target for the scenario loader: any input must either load or raise ScenarioError;
// any other exception, a crash, a leak or undefined behaviour is a bug.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fuzzyforce/scenario/loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)fuzzyforce::load_scenario_from_string(text, "fuzz.yaml");
  } catch (const fuzzyforce::ScenarioError&) {
    // the documented outcome for bad input
  } catch (...) {
    std::abort();
  }
  return 0;
}
