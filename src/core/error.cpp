#include "fuzzyforce/core/error.hpp"

#include <utility>

namespace fuzzyforce {

namespace {

ErrorParts detail_only(std::string detail, std::string path = {}) {
  ErrorParts parts;
  parts.path = std::move(path);
  parts.detail = std::move(detail);
  return parts;
}

// `[SOURCE: ][SUBJECT: ]MESSAGE`, the parts as given
std::string spec_what(const ErrorParts& parts) {
  std::string out;
  for (const std::string& part : {parts.source, parts.path, parts.message()}) {
    if (part.empty()) continue;
    if (!out.empty()) out += ": ";
    out += part;
  }
  return out;
}

}  // namespace

std::string ErrorParts::message() const {
  return expected.empty() ? detail : "expected " + expected + ", found " + found;
}

std::string one_line(std::string_view text) {
  constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 0xf];
    } else {
      out += c;
    }
  }
  return out;
}

std::string format_error(const ErrorParts& parts, std::string_view overrides) {
  std::string out = one_line(parts.source);
  if (parts.from_set) {
    out += ": " + one_line(parts.path) + " (from " + std::string(overrides) + ")";
  } else {
    if (parts.line > 0) {
      out += ':';
      out += std::to_string(parts.line);
    }
    if (!parts.path.empty()) out += ": " + one_line(parts.path);
  }
  out += ": ";
  out += one_line(parts.message());
  return out;
}

ScenarioError::ScenarioError(ErrorParts parts)
    : std::runtime_error(format_error(parts)),
      parts_(std::make_shared<const ErrorParts>(std::move(parts))) {}

ScenarioError::ScenarioError(const std::string& message)
    : std::runtime_error(message),
      parts_(std::make_shared<const ErrorParts>(detail_only(message))),
      structured_(false) {}

SpecError::SpecError(std::string subject, std::string message)
    : SpecError(detail_only(std::move(message), std::move(subject))) {}

SpecError::SpecError(ErrorParts parts)
    : std::invalid_argument(spec_what(parts)),
      parts_(std::make_shared<const ErrorParts>(std::move(parts))) {}

}  // namespace fuzzyforce
