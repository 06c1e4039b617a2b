// sweep/table.hpp: the cells' results.csv text and the columns typed as that text reads back
// (int64, else uint64, else numbers with empty cells NaN, else text).

#include "fuzzyforce/sweep/table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace fuzzyforce {
namespace {

using Type = SweepColumn::Type;

SweepColumn column(std::vector<SweepCell> cells) {
  std::vector<std::vector<SweepCell>> rows;
  for (auto& c : cells) rows.push_back({std::move(c)});
  const std::vector<SweepColumn> cols = sweep_columns({"c"}, rows);
  EXPECT_EQ(cols.size(), 1u);
  EXPECT_EQ(cols[0].name, "c");
  return cols[0];
}

TEST(SweepTable, CellTextIsResultsCsvText) {
  EXPECT_EQ(cell_text(SweepCell{}), "");
  EXPECT_EQ(cell_text(SweepCell{std::uint64_t{18446744073709551615u}}), "18446744073709551615");
  EXPECT_EQ(cell_text(SweepCell{0.1}), "0.1");
  EXPECT_EQ(cell_text(SweepCell{3.0}), "3");
  EXPECT_EQ(cell_text(SweepCell{1e5}), "100000");
  EXPECT_EQ(cell_text(SweepCell{std::string("tangent")}), "tangent");
}

TEST(SweepTable, ColumnsTakeTheFirstTypeEveryCellReadsAs) {
  // counts and integral numbers: int64
  SweepColumn c = column({std::uint64_t{3}, 4.0, std::string("-7")});
  EXPECT_EQ(c.type, Type::kInteger);
  EXPECT_EQ(c.integers, (std::vector<std::int64_t>{3, 4, -7}));
  // a seed beyond int64: uint64
  c = column({std::uint64_t{1}, std::uint64_t{18446744073709551615u}});
  EXPECT_EQ(c.type, Type::kUnsigned);
  EXPECT_EQ(c.unsigneds, (std::vector<std::uint64_t>{1, 18446744073709551615u}));
  // a fraction, a value written with an exponent, an empty cell: numbers (NaN)
  c = column({0.5, std::string("1e5"), SweepCell{}, std::uint64_t{2}});
  EXPECT_EQ(c.type, Type::kNumber);
  ASSERT_EQ(c.numbers.size(), 4u);
  EXPECT_EQ(c.numbers[0], 0.5);
  EXPECT_EQ(c.numbers[1], 1e5);
  EXPECT_TRUE(std::isnan(c.numbers[2]));
  EXPECT_EQ(c.numbers[3], 2.0);
  // a number too large for an integer's text and infinity stay numbers as they are
  c = column({1e300, std::numeric_limits<double>::infinity()});
  EXPECT_EQ(c.type, Type::kNumber);
  EXPECT_EQ(c.numbers[0], 1e300);
  EXPECT_TRUE(std::isinf(c.numbers[1]));
  // a word: every cell as its text
  c = column({std::string("ok"), 0.25, SweepCell{}, std::uint64_t{9}});
  EXPECT_EQ(c.type, Type::kText);
  EXPECT_EQ(c.texts, (std::vector<std::string>{"ok", "0.25", "", "9"}));
  // no rows: an empty int64 column, as an empty results.csv reads
  c = column({});
  EXPECT_EQ(c.type, Type::kInteger);
  EXPECT_TRUE(c.integers.empty());
}

TEST(SweepTable, ShortRowsReadAsEmptyCells) {
  const std::vector<SweepColumn> cols =
      sweep_columns({"a", "b"}, {{std::uint64_t{1}, 2.5}, {std::uint64_t{2}}});
  ASSERT_EQ(cols.size(), 2u);
  EXPECT_EQ(cols[0].type, Type::kInteger);
  EXPECT_EQ(cols[1].type, Type::kNumber);
  EXPECT_EQ(cols[1].numbers[0], 2.5);
  EXPECT_TRUE(std::isnan(cols[1].numbers[1]));
}

}  // namespace
}  // namespace fuzzyforce
