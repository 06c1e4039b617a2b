#include "fuzzyforce/io/process.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "fuzzyforce/io/recorder.hpp"

namespace fuzzyforce {

std::string shell_quote(std::string_view text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

bool gnuplot_installed() { return std::system("command -v gnuplot > /dev/null 2>&1") == 0; }

void require_gnuplot(std::string_view skip_option) {
  if (gnuplot_installed()) return;
  std::string message =
      "gnuplot: not found on PATH; install the Debian package gnuplot-nox "
      "(apt-get install gnuplot-nox)";
  if (!skip_option.empty()) message += fmt::format(" or pass {}", skip_option);
  throw std::runtime_error(message);
}

std::string gnuplot_terminal(std::string_view terminal, std::string_view options) {
  return fmt::format("set terminal {} noenhanced{}{}\n", terminal, options.empty() ? "" : " ",
                     options);
}

GnuplotRun run_gnuplot(const std::string& dir, const std::string& script_name,
                       const std::string& script, const std::string& log_name) {
  write_file_atomic((std::filesystem::path(dir) / script_name).string(), script);
  const std::string cmd = fmt::format("cd {} && gnuplot {} > {} 2>&1", shell_quote(dir),
                                      shell_quote(script_name), shell_quote(log_name));
  if (std::system(cmd.c_str()) == 0) return {};
  return {false, fmt::format("{}/{}: gnuplot failed; see {}/{}", dir, script_name, dir, log_name)};
}

}  // namespace fuzzyforce
