#pragma once
/// \file json.hpp
/// The JSON the HTML pages carry (view/html.hpp): a small writer that appends to a string, and a
/// small reader (for metrics.json, run.json and the tests that parse a page's data back).
/// Strings are escaped so that the text can sit inside an HTML <script> element: '<', '>' and
/// '&' are written as \u003c, \u003e, \u0026, so no "</script>" can end the element early.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzyforce/io/json.hpp"

namespace fuzzyforce::view {

/// `s` as a JSON string literal (quotes included), safe inside an HTML <script> element.
inline std::string json_string(std::string_view s) {
  return json_literal(s, JsonTarget::kHtmlScript);
}

/// A number for display: 7 significant digits (null for NaN and infinities, which JSON lacks).
std::string json_number(double v);

/// A list of numbers, [a,b,...], each as json_number.
std::string json_numbers(const std::vector<double>& values);

struct JsonMember;

/// A parsed JSON value.
struct JsonValue {
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };
  Kind kind = Kind::kNull;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<JsonValue> array;
  std::vector<JsonMember> object;  ///< in file order

  /// The member `key` of an object, or nullptr.
  const JsonValue* find(std::string_view key) const;
};

/// One member of a JSON object. A named struct rather than std::pair<std::string, JsonValue>:
/// a pair cannot be instantiated while JsonValue is still incomplete (libstdc++ with clang).
struct JsonMember {
  std::string key;
  JsonValue value;
};

/// Parses one JSON value (RFC 8259; \u escapes of the Basic Multilingual Plane and surrogate
/// pairs). Throws std::invalid_argument "SOURCE: offset N: expected ..., found ..." on bad text.
JsonValue parse_json(std::string_view text, std::string_view source);

}  // namespace fuzzyforce::view
