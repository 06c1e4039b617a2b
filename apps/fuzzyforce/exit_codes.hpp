#pragma once
// Exit codes of every fuzzyforce command, and the one place that turns an exception into an
// "error: ..." line and a code: 2 for bad input (scenario, sweep file, arguments), 1 for a failed
// run or an I/O problem; a run the task supervisor ended has its own (docs/outputs.md): 3 for
// safety_stop, 4 for no_contact.

#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <stdexcept>

#include "fuzzyforce/scenario/loader.hpp"

inline constexpr int kExitFailed = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitSafetyStop = 3;
inline constexpr int kExitNoContact = 4;

/// Call inside a catch block: prints the current exception as one error line, returns the code.
inline int report_current_exception() {
  try {
    throw;
  } catch (const fuzzyforce::ScenarioError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitFailed;
  }
}
