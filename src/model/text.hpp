#pragma once
// The model layer's one number-to-text (private to src/model/: fmt is not a dependency of the
// layer): the shortest text that reads back as the same double.

#include <charconv>
#include <string>

namespace fuzzyforce::model_text {

inline std::string show(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

}  // namespace fuzzyforce::model_text
