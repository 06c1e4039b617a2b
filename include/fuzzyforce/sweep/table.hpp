#pragma once
/// \file table.hpp
/// A sweep's rows as values: the cells the runner has before it writes a row of results.csv,
/// and the typed columns a reader of results.csv gets from them (the Python module's sweep()),
/// without the file.

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace fuzzyforce {

/// One cell of a results row before it is written: nothing (a value the row lacks: the metrics
/// of an invalid run, a bisect value not found), a count (the run index, the seed, a bisection's
/// runs), a number (a metric, a bisect value) or text (a grid value or a draw as results.csv
/// gives it, the status).
using SweepCell = std::variant<std::monostate, std::uint64_t, double, std::string>;

/// The results.csv text of a cell (before CSV quoting): nothing as "", counts in decimal,
/// numbers by format_number (shortest round trip), text as it is.
std::string cell_text(const SweepCell& cell);

/// One column of a sweep's rows, typed as results.csv's text of it reads back.
struct SweepColumn {
  enum class Type {
    kInteger,   ///< every cell's text is an int64
    kUnsigned,  ///< else every cell's text is a uint64
    kNumber,    ///< else every cell is a number or empty (NaN)
    kText,      ///< else: the cells' text
  };
  std::string name;
  Type type = Type::kText;
  std::vector<std::int64_t> integers;    ///< kInteger
  std::vector<std::uint64_t> unsigneds;  ///< kUnsigned
  std::vector<double> numbers;           ///< kNumber: a count or a number as it is, text by strtod
  std::vector<std::string> texts;        ///< kText
};

/// The columns `names` of `rows` (each a row's cells in the order of `names`, as results.csv's
/// lines; a short row is read as if padded with empty cells).
std::vector<SweepColumn> sweep_columns(const std::vector<std::string>& names,
                                       const std::vector<std::vector<SweepCell>>& rows);

}  // namespace fuzzyforce
