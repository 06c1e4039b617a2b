#pragma once
// Runs the built fuzzyforce binary as a user would, stdout and stderr kept apart.

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace fuzzyforce::testing {

struct CliResult {
  int code = -1;    ///< the exit code (-1: killed by a signal)
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

/// `fuzzyforce ARGS` (ARGS as the shell reads them).
inline CliResult run_cli(const std::string& args) {
  static int counter = 0;
  const std::filesystem::path err =
      std::filesystem::temp_directory_path() /
      ("ff_cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".err");
  const std::string cmd =
      std::string(FF_BINARY_DIR) + "/fuzzyforce " + args + " 2>'" + err.string() + "'";
  std::FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = pclose(p);
  std::ifstream in(err, std::ios::binary);
  CliResult r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, out,
              {std::istreambuf_iterator<char>(in), {}}};
  in.close();
  std::filesystem::remove(err);
  return r;
}

}  // namespace fuzzyforce::testing
