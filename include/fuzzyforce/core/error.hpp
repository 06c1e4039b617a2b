#pragma once
/// \file error.hpp
/// The error every layer raises for input it cannot use: a scenario (or a spec built from one)
/// that cannot be loaded, built or simulated. what() is the whole one-line message, without the
/// leading "error: " (the front ends add it); a structured error also keeps its parts, so that a
/// caller (the sweep reader, the surface check) rewords or re-points it without reading the text.

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace fuzzyforce {

/// What kind of fault an error reports (the sweep reader blames a key path for a key fault).
enum class ErrorKind {
  kValue,            ///< the value at `path` is not what is expected
  kUnknownKey,       ///< `path` names no key of its section
  kOtherVariantKey,  ///< `path` is a key of another variant of its section (e.g. another type)
};

/// One error in the input, in parts. format_error() is the one place they become a line.
struct ErrorParts {
  std::string source;     ///< the file, or the name the text was loaded under
  int line = 0;           ///< 1-based line in `source`; 0: none
  bool from_set = false;  ///< the value comes from a --set override (no line then)
  std::string path;       ///< the key path (`surface.radius`, `disturbances[0]`); empty: the file
  std::string expected;   ///< what `path` needs ("a number > 0 (m)"), with `found`
  std::string found;      ///< what it holds ("'abc'", "nothing (missing key)")
  std::string detail;     ///< the message when it is no expected/found pair (both empty then)
  ErrorKind kind = ErrorKind::kValue;

  /// "expected EXPECTED, found FOUND" when expected is set, else detail.
  std::string message() const;
};

/// A printable single-line copy of arbitrary bytes: newline, carriage return and tab as \n, \r,
/// \t, every other control character and DEL as \xNN.
std::string one_line(std::string_view text);

/// `SOURCE[:LINE][: PATH]: MESSAGE`, or `SOURCE: PATH (from --set): MESSAGE` for an override;
/// each part made one line. `overrides` names where the overrides came from in the front end
/// that reports it: `--set` on the command line, `set=` in Python.
std::string format_error(const ErrorParts& parts, std::string_view overrides = "--set");

/// Bad input, with a one-line message `FILE[:LINE]: key.path: expected ..., found ...`.
class ScenarioError : public std::runtime_error {
 public:
  /// A structured error: what() is format_error(parts).
  explicit ScenarioError(ErrorParts parts);
  /// An error known only as its whole message: parts() has only `detail` (the message).
  explicit ScenarioError(const std::string& message);
  explicit ScenarioError(const char* message) : ScenarioError(std::string(message)) {}

  /// The parts (shared, so that copying the exception cannot throw).
  const ErrorParts& parts() const noexcept { return *parts_; }
  /// False for an error made from a whole message.
  bool structured() const noexcept { return structured_; }

 private:
  std::shared_ptr<const ErrorParts> parts_;
  bool structured_ = true;
};

/// A builder's refusal of a spec: the std::invalid_argument every builder throws, with its parts
/// kept. what() is `[SOURCE: ][SUBJECT: ]MESSAGE` (the parts as given, not made one line): the
/// source a file read (a URDF), the subject (parts.path) the key path refused (`surface.file`,
/// `robot.tip`) or the factory refusing (`make_mesh`).
class SpecError : public std::invalid_argument {
 public:
  /// `SUBJECT: MESSAGE` (MESSAGE as the parts' detail).
  SpecError(std::string subject, std::string message);
  explicit SpecError(ErrorParts parts);

  const ErrorParts& parts() const noexcept { return *parts_; }
  const std::string& subject() const noexcept { return parts_->path; }
  std::string message() const { return parts_->message(); }

 private:
  std::shared_ptr<const ErrorParts> parts_;
};

}  // namespace fuzzyforce
