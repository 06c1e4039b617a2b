// libFuzzer target for the URDF reader: urdfdom's parse and our chain building (model/urdf.hpp,
// SerialChain) and one evaluation of the dynamics. The input is "BASE TIP" on its first line,
// then the URDF text (scripts/fuzz.sh seeds it from robots/ and tests/data/vendors/). Any input
// must either build or raise the reader's std::invalid_argument (SpecError); any other
// exception, a crash, a leak or undefined behaviour is a bug.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

#include "fuzzyforce/model/serial_chain.hpp"
#include "fuzzyforce/model/urdf.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::size_t eol = text.find('\n');
  if (eol == std::string::npos) return 0;
  std::istringstream first(text.substr(0, eol));
  fuzzyforce::UrdfChainOptions options;
  first >> options.base >> options.tip;
  options.task = fuzzyforce::TaskKind::kPose;
  try {
    const fuzzyforce::SerialChain arm(
        fuzzyforce::parse_urdf_chain(text.substr(eol + 1), "fuzz.urdf", options));
    const fuzzyforce::VectorQ q = fuzzyforce::VectorQ::Constant(arm.dof(), 0.3);
    fuzzyforce::RobotData d = fuzzyforce::make_data(arm);
    arm.compute(q, q, d);
  } catch (const std::invalid_argument&) {
    // the documented outcome for a bad description
  } catch (...) {
    std::abort();
  }
  return 0;
}
