#pragma once
/// \file process.hpp
/// Programs run as processes through the shell: quoting a word for bash, and gnuplot (the one
/// place that checks it is installed, runs a script and says where its log is).

#include <string>
#include <string_view>

namespace fuzzyforce {

/// `text` as one bash word: single quotes, each ' written as '\'' (any byte, a newline too, is
/// literal inside single quotes; the empty string is '').
std::string shell_quote(std::string_view text);

/// True when a `gnuplot` is on PATH.
bool gnuplot_installed();

/// Throws std::runtime_error "gnuplot: not found on PATH; install the Debian package gnuplot-nox
/// (apt-get install gnuplot-nox)[ or pass SKIP_OPTION]" unless gnuplot_installed().
void require_gnuplot(std::string_view skip_option = {});

/// `set terminal TERMINAL noenhanced OPTIONS` and a newline: every script's terminal, so that
/// gnuplot prints titles, labels and keys literally ('fuzzy_unidirectional' is no subscript).
/// (A later `set terminal` resets the enhanced mode, so each terminal line needs it.)
std::string gnuplot_terminal(std::string_view terminal, std::string_view options = {});

/// What run_gnuplot did: ok, or the one-line message naming the script and its log.
struct GnuplotRun {
  bool ok = true;
  std::string message;  ///< "DIR/SCRIPT: gnuplot failed; see DIR/LOG" when !ok
};

/// Writes `script` to DIR/SCRIPT_NAME (atomically) and runs `cd DIR && gnuplot SCRIPT_NAME >
/// LOG_NAME 2>&1` (the script's relative paths are the folder's). Its terminals come from
/// gnuplot_terminal. Throws std::runtime_error when the script cannot be written.
GnuplotRun run_gnuplot(const std::string& dir, const std::string& script_name,
                       const std::string& script, const std::string& log_name);

}  // namespace fuzzyforce
