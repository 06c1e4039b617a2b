#include "fuzzyforce/sim/timeseries.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzyforce/sim/simulator.hpp"

namespace fs = std::filesystem;

namespace fuzzyforce {
namespace {

using Columns = std::vector<std::string>;

// the planar 2-link contract of docs/outputs.md, column for column
TEST(Timeseries, PlanarTwoLinkColumnsAreTheContract) {
  const Columns expected{"t",   "q1",      "q2", "dq1",    "dq2",      "x",     "y",       "xd",
                         "yd",  "fn",      "fx", "fy",     "tau1",     "tau2",  "dm",      "km",
                         "s",   "contact", "w1", "w2",     "w3",       "delta", "fm_meas", "fdx",
                         "fdy", "ex",      "ey", "damped", "saturated"};
  EXPECT_EQ(timeseries_columns(2, 2, {"w1", "w2", "w3"}), expected);
  // without rule strengths the diagnostics follow `contact` directly
  const Columns bare = timeseries_columns(2, 2, {});
  ASSERT_EQ(bare.size(), expected.size() - 3);
  EXPECT_EQ(bare[17], "contact");
  EXPECT_EQ(bare[18], "delta");
}

// 3 joints and a 3-D task: one column per joint (q1..q3, dq1..dq3, tau1..tau3) and per position
// axis (x,y,z, xd,yd,zd, fx,fy,fz, fdx,fdy,fdz, ex,ey,ez), the sensor moment tx,ty,tz, the normal
// nx,ny,nz and rot_err, in the contract's order, no name twice; a pose task has the same columns
TEST(Timeseries, ColumnsAreNamedFromJointsAndTaskAxes) {
  const Columns c = timeseries_columns(3, 3, {"w1", "w2"});
  const Columns expected{"t",  "q1",   "q2",     "q3",       "dq1", "dq2", "dq3", "x",
                         "y",  "z",    "xd",     "yd",       "zd",  "fn",  "fx",  "fy",
                         "fz", "tx",   "ty",     "tz",       "tau1", "tau2",   "tau3",
                         "dm",  "km",  "s",   "contact",
                         "w1", "w2",   "delta",  "fm_meas",  "fdx", "fdy", "fdz", "ex",
                         "ey", "ez",   "damped", "saturated", "nx", "ny", "nz", "rot_err"};
  EXPECT_EQ(c, expected);
  EXPECT_EQ(timeseries_columns(3, 6, {"w1", "w2"}), expected);
  EXPECT_EQ(std::set<std::string>(c.begin(), c.end()).size(), c.size());
  // the count: t, 3 per joint, 5 per position axis, fn, dm, km, s, contact, delta, fm_meas, the
  // two flags; a spatial task adds the moment, the normal and rot_err
  for (int dof = 1; dof <= kMaxDof; ++dof) {
    for (int m : {2, 3, 6}) {
      const Columns cc = timeseries_columns(dof, m, {"a"});
      const std::size_t p = m == 2 ? 2 : 3;
      const std::size_t extra = m == 2 ? 0 : 7;
      EXPECT_EQ(cc.size(), 1 + 3 * dof + 5 * p + 10 + extra) << dof << " " << m;
      EXPECT_EQ(std::set<std::string>(cc.begin(), cc.end()).size(), cc.size()) << dof << " " << m;
    }
  }
  EXPECT_THROW(timeseries_columns(2, 4, {}), std::invalid_argument);
  EXPECT_EQ(task_axis_name(0), "x");
  EXPECT_EQ(task_axis_name(2), "z");
  EXPECT_EQ(task_axis_name(5), "rz");
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(cell);
  return cells;
}

// the value a column must hold for sample s, from its meaning (docs/outputs.md), looked up by
// name: a cell written under the wrong name shows as a mismatch
std::map<std::string, double> expected_cells(const SimSample& s, const Columns& strengths) {
  std::map<std::string, double> e;
  e["t"] = s.t;
  const char* axes[] = {"x", "y", "z"};
  for (int j = 0; j < s.q.size(); ++j) {
    e[fmt::format("q{}", j + 1)] = s.q[j];
    e[fmt::format("dq{}", j + 1)] = s.dq[j];
    e[fmt::format("tau{}", j + 1)] = s.tau[j];
  }
  for (int i = 0; i < s.x.size(); ++i) {
    const std::string a = axes[i];
    e[a] = s.x[i];
    e[a + "d"] = s.ref.x[i];
    e["f" + a] = s.force[i];
    e["fd" + a] = s.fdist[i];
    e["e" + a] = s.ref.x[i] - s.x[i];
    if (s.x.size() == 3) {
      e["n" + a] = s.normal[i];
      e["t" + a] = s.force.size() == 6 ? s.force[3 + i] : 0.0;
    }
  }
  if (s.x.size() == 3) e["rot_err"] = s.ctrl.rot_err;
  e["fn"] = s.fn;
  e["dm"] = s.ctrl.d_m;
  e["km"] = s.ctrl.k_m;
  e["s"] = s.ctrl.s;
  e["contact"] = s.fn > 0.0 ? 1.0 : 0.0;
  for (std::size_t i = 0; i < strengths.size(); ++i) e[strengths[i]] = s.ctrl.strengths[i];
  e["delta"] = s.delta;
  e["fm_meas"] = s.ctrl.f_m;
  e["damped"] = s.ctrl.damped_inverse ? 1.0 : 0.0;
  e["saturated"] = s.saturated ? 1.0 : 0.0;
  return e;
}

// a recorder for 3 joints and a 3-D task writes each pushed SimSample as one row whose cells,
// read back by column name, are the sample's values (exactly: shortest round-trip numbers)
TEST(Timeseries, RecorderWritesTheSampleUnderEachColumnName) {
  const fs::path dir = fs::temp_directory_path() / ("ff_timeseries_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "timeseries.csv").string();
  const Columns strengths{"w_lo", "w_hi"};
  std::vector<std::map<std::string, double>> pushed;
  Columns header;
  {
    TimeseriesRecorder rec(path, 3, 3, strengths, 4);
    header = rec.columns();
    EXPECT_EQ(header, timeseries_columns(3, 3, strengths));
    SimSample s = make_sim_sample(3, 3);
    ASSERT_EQ(s.q.size(), 3);
    ASSERT_EQ(s.x.size(), 3);
    ASSERT_EQ(s.ref.x.size(), 3);
    ASSERT_EQ(s.fdist.size(), 3);
    for (int r = 0; r < 10; ++r) {
      // distinct values everywhere, so no two columns can be confused
      double v = 1.0 + 100.0 * r;
      auto next = [&v] { return (v += 1.0) / 7.0; };
      s.t = next();
      for (VectorQ* q : {&s.q, &s.dq, &s.tau}) {
        for (int j = 0; j < 3; ++j) (*q)[j] = next();
      }
      for (VectorX* x : {&s.x, &s.ref.x, &s.force, &s.fdist, &s.normal}) {
        for (int i = 0; i < 3; ++i) (*x)[i] = -next();
      }
      s.ctrl.rot_err = next();
      s.fn = r % 2 == 0 ? next() : -next();  // contact flag on, then off
      s.ctrl.d_m = next();
      s.ctrl.k_m = next();
      s.ctrl.s = next();
      s.ctrl.strengths[0] = next();
      s.ctrl.strengths[1] = next();
      s.ctrl.strengths[2] = 999.0;  // not a column
      s.delta = next();
      s.ctrl.f_m = next();
      s.ctrl.damped_inverse = r % 3 == 0;
      s.saturated = r % 4 == 1;
      pushed.push_back(expected_cells(s, strengths));
      if (!rec.push(s)) {
        rec.flush();
        ASSERT_TRUE(rec.push(s));
      }
    }
    rec.close();
  }
  std::ifstream in(path);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(split(line), header);
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    ASSERT_LT(rows, pushed.size());
    const std::vector<std::string> cells = split(line);
    ASSERT_EQ(cells.size(), header.size()) << line;
    const auto& want = pushed[rows];
    ASSERT_EQ(want.size(), header.size());  // every column has a meaning above
    for (std::size_t c = 0; c < header.size(); ++c) {
      ASSERT_TRUE(want.count(header[c])) << header[c];
      EXPECT_EQ(std::strtod(cells[c].c_str(), nullptr), want.at(header[c]))
          << "row " << rows << ", column " << header[c] << ": " << cells[c];
    }
    ++rows;
  }
  EXPECT_EQ(rows, pushed.size());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fuzzyforce
