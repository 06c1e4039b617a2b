// a sweep's rows as typed columns, read as a reader of results.csv reads the file
#include "fuzzyforce/sweep/table.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cstdlib>
#include <limits>

#include "fuzzyforce/sweep/spec.hpp"

namespace fuzzyforce {

namespace {

template <class Integer>
bool parses(const std::string& text, Integer& v) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  return !text.empty() && ec == std::errc() && end == text.data() + text.size();
}

// a number or empty (NaN); a count and a number as they are, text by strtod
bool number(const SweepCell& cell, const std::string& text, double& v) {
  if (const auto* u = std::get_if<std::uint64_t>(&cell)) {
    v = static_cast<double>(*u);
    return true;
  }
  if (const auto* d = std::get_if<double>(&cell)) {
    v = *d;
    return true;
  }
  if (text.empty()) {
    v = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  char* end = nullptr;
  v = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

// every cell read by `read` into `out`; false (and `out` empty) when one does not read
template <class T, class Read>
bool read_all(std::size_t n, std::vector<T>& out, Read read) {
  T v{};
  for (std::size_t i = 0; i < n; ++i) {
    if (!read(i, v)) {
      out.clear();
      return false;
    }
    out.push_back(v);
  }
  return true;
}

// the first type every cell reads as, in the order a reader of results.csv tries them
SweepColumn typed(std::string name, const std::vector<SweepCell>& cells) {
  const std::size_t n = cells.size();
  std::vector<std::string> texts;
  texts.reserve(n);
  for (const SweepCell& c : cells) texts.push_back(cell_text(c));
  SweepColumn col;
  col.name = std::move(name);
  using T = SweepColumn::Type;
  if (read_all(n, col.integers,
               [&](std::size_t i, std::int64_t& v) { return parses(texts[i], v); })) {
    col.type = T::kInteger;
  } else if (read_all(n, col.unsigneds,
                      [&](std::size_t i, std::uint64_t& v) { return parses(texts[i], v); })) {
    col.type = T::kUnsigned;
  } else if (read_all(n, col.numbers,
                      [&](std::size_t i, double& v) { return number(cells[i], texts[i], v); })) {
    col.type = T::kNumber;
  } else {
    col.type = T::kText;
    col.texts = std::move(texts);
  }
  return col;
}

}  // namespace

std::string cell_text(const SweepCell& cell) {
  if (const auto* u = std::get_if<std::uint64_t>(&cell)) return fmt::format("{}", *u);
  if (const auto* d = std::get_if<double>(&cell)) return format_number(*d);
  if (const auto* s = std::get_if<std::string>(&cell)) return *s;
  return {};
}

std::vector<SweepColumn> sweep_columns(const std::vector<std::string>& names,
                                       const std::vector<std::vector<SweepCell>>& rows) {
  std::vector<SweepColumn> out;
  for (std::size_t j = 0; j < names.size(); ++j) {
    std::vector<SweepCell> cells;
    cells.reserve(rows.size());
    for (const auto& row : rows) cells.push_back(j < row.size() ? row[j] : SweepCell{});
    out.push_back(typed(names[j], cells));
  }
  return out;
}

}  // namespace fuzzyforce
