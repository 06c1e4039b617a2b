#include "shipped.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace fuzzyforce::cli {

namespace fs = std::filesystem;

namespace {

// BIN/../share/fuzzyforce/<sub> for the running binary (/proc/self/exe); empty when unknown
fs::path installed(const char* sub) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return exe.parent_path().parent_path() / "share" / "fuzzyforce" / sub;
}

bool has(const fs::path& dir, const char* file) {
  std::error_code ec;
  return !dir.empty() && fs::exists(dir / file, ec);
}

}  // namespace

std::string find_scenario_dir(const std::string& given) {
  if (!given.empty()) return given;
  if (const char* env = std::getenv("FUZZYFORCE_SCENARIOS")) return env;
  constexpr const char* probe = "huang2003-fuzzy.yaml";
  if (has("scenarios", probe)) return "scenarios";
  if (const fs::path dir = installed("scenarios"); has(dir, probe)) return dir.string();
  return FUZZYFORCE_SCENARIO_DIR;
}

std::string find_tuned_dir(const std::string& given, const std::string& scenario_dir) {
  if (!given.empty()) return given;
  // any released fragment marks the folder (the arena reads each type's own file)
  constexpr const char* probe = "unidirectional.yaml";
  const fs::path beside = fs::path(scenario_dir).parent_path() / "docs" / "arena" / "tuned";
  if (has(beside, probe)) return beside.string();
  if (const fs::path dir = installed("arena/tuned"); has(dir, probe)) return dir.string();
  const fs::path source = fs::path(FUZZYFORCE_SCENARIO_DIR).parent_path() / "docs" / "arena" / "tuned";
  if (has(source, probe)) return source.string();
  return {};
}

}  // namespace fuzzyforce::cli
