#pragma once
/// \file registry.hpp
/// The storage of a variant registry (control/registry.hpp, geometry/registry.hpp): rows with a
/// `name`, the built-in ones first, looked up by name, listed for messages. Rows live in a
/// deque, so a pointer to one stays valid while rows are added. Adding is not thread-safe (a
/// program registers its kinds before it loads scenarios).

#include <algorithm>
#include <cctype>
#include <deque>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace fuzzyforce {

/// True for a registry name: non-empty, letters, digits and '_' only.
inline bool is_registry_name(std::string_view name) noexcept {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

template <class Row>
class Registry {
 public:
  explicit Registry(std::deque<Row> builtin) : rows_(std::move(builtin)) {}

  const std::deque<Row>& rows() const noexcept { return rows_; }

  /// The row named `name`; nullptr for an unknown name.
  const Row* find(std::string_view name) const noexcept {
    for (const Row& r : rows_) {
      if (r.name == name) return &r;
    }
    return nullptr;
  }

  /// Appends a row (its content checked by the caller, its name unique).
  void add(Row row) { rows_.push_back(std::move(row)); }

  /// Throws std::invalid_argument `FUNCTION: expected WHAT, found 'NAME'` (or `found an empty
  /// name`): a registration's refusal of a row.
  [[noreturn]] static void refuse(std::string_view function, std::string_view what,
                                  const std::string& name) {
    throw std::invalid_argument(std::string(function) + ": expected " + std::string(what) +
                                ", found " +
                                (name.empty() ? std::string("an empty name") : "'" + name + "'"));
  }

  /// The checks every registration makes of a new row's name: a registry name, and not taken
  /// by another `kind_word` kind (refuse() otherwise).
  void check_name(std::string_view function, std::string_view kind_word,
                  const std::string& name) const {
    if (!is_registry_name(name)) refuse(function, "a name of letters, digits and '_'", name);
    if (find(name) != nullptr) {
      refuse(function, "a name no other " + std::string(kind_word) + " kind has", name);
    }
  }

  /// "a, b or c" (`last_separator` between the last two).
  std::string names(std::string_view last_separator) const {
    std::string out;
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      if (i > 0) out += i + 1 == rows_.size() ? std::string(last_separator) : std::string(", ");
      out += rows_[i].name;
    }
    return out;
  }

 private:
  std::deque<Row> rows_;
};

}  // namespace fuzzyforce
