// `fuzzyforce study unidirectional` (arena/unidirectional_study.hpp): the grid is the one
// docs/controllers.md describes, on the arena's contact models; a cell's no-pulse run measures
// what the tables print (the paper's fuzzy controller chatters off a rigid unilateral surface
// under a 1 ms force delay, ours keeps contact); the CSV and the Markdown are formatted from the
// results alone.
#include "fuzzyforce/arena/unidirectional_study.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

using namespace fuzzyforce;
using namespace fuzzyforce::arena;

namespace {

const std::string kScenario = std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-fuzzy.yaml";

UnidirectionalStudyOptions options() {
  UnidirectionalStudyOptions o;
  o.scenario = kScenario;
  return o;
}

const StudyCell& cell_of(const UnidirectionalStudy& st, const std::string& table,
                         const std::string& ctrl, const std::string& contact,
                         const std::string& cond) {
  for (const auto& c : st.cells) {
    if (c.table == table && c.controller == ctrl && c.contact == contact && c.condition == cond) {
      return c;
    }
  }
  throw std::runtime_error("no such cell: " + table + " " + ctrl + " " + contact + " " + cond);
}

std::string value_of(const StudyCell& c, const std::string& path) {
  std::string v = "(none)";
  for (const auto& o : c.sets) {
    if (o.path == path) v = o.value;  // the last one wins, as in the loader
  }
  return v;
}

TEST(UnidirectionalStudyGrid, TablesHaveTheDocumentedCells) {
  const UnidirectionalStudy st = unidirectional_study_grid(options());
  std::map<std::string, int> per_table;
  for (const auto& c : st.cells) ++per_table[c.table];
  // 6 contact models x 2 controllers; x 6 single conditions; 13 stiffnesses x 2 conditions;
  // 10 parameter changes of ours alone + 6 changes for both
  EXPECT_EQ(per_table["contract"], 12);
  EXPECT_EQ(per_table["ideal"], 12);
  EXPECT_EQ(per_table["spontaneous"], 72);
  EXPECT_EQ(per_table["stiffness"], 52);
  EXPECT_EQ(per_table["sensitivity"], 10 * 6 + 6 * 6 * 2);
  EXPECT_EQ(st.cells.size(), 280u);
  for (const auto& c : st.cells) {
    EXPECT_EQ(c.margin, c.table == "contract" || c.table == "ideal" || c.table == "sensitivity");
  }
}

TEST(UnidirectionalStudyGrid, SharesTheArenasContactModelsAndAppliesTheOptions) {
  UnidirectionalStudyOptions o = options();
  o.torque_limit = 20.0;
  o.sets = {"simulation.duration=4"};
  o.only = {"contract", "spontaneous"};
  const UnidirectionalStudy st = unidirectional_study_grid(o);
  ASSERT_EQ(st.contacts.size(), contact_models().size());
  for (std::size_t i = 0; i < st.contacts.size(); ++i) {
    EXPECT_EQ(st.contacts[i].key, contact_models()[i].key);
    const StudyCell& c = cell_of(st, "contract", "fuzzy", st.contacts[i].key, "realistic");
    EXPECT_EQ(value_of(c, "contact"), contact_models()[i].sets.at(0).value);
  }
  const StudyCell& ours = cell_of(st, "contract", "unidirectional", "kv1e4", "realistic");
  EXPECT_EQ(value_of(ours, "actuators.torque_limits"), "[20, 20]");
  EXPECT_EQ(value_of(ours, "controller"), "{type: unidirectional}");
  EXPECT_EQ(value_of(ours, "simulation.duration"), "4");
  EXPECT_EQ(value_of(cell_of(st, "contract", "fuzzy", "kv1e4", "realistic"), "controller"),
            "(none)");
  EXPECT_NE(st.realistic.label.find("torque limits 20 N m"), std::string::npos);
  for (const auto& c : st.cells) EXPECT_TRUE(c.table == "contract" || c.table == "spontaneous");
}

TEST(UnidirectionalStudyCell, FuzzyChattersOffARigidSurfaceUnderDelayAndOursKeepsContact) {
  UnidirectionalStudyOptions o = options();
  o.sets = {"simulation.duration=4"};
  o.only = {"spontaneous"};
  const UnidirectionalStudy st = unidirectional_study_grid(o);
  const StudyResult fz =
      run_study_cell(kScenario, cell_of(st, "spontaneous", "fuzzy", "rigid_unilateral", "delay"));
  const StudyResult ours = run_study_cell(
      kScenario, cell_of(st, "spontaneous", "unidirectional", "rigid_unilateral", "delay"));
  ASSERT_TRUE(fz.ok) << fz.failure;
  ASSERT_TRUE(ours.ok) << ours.failure;
  EXPECT_GT(fz.separations, 0);
  EXPECT_GT(fz.lost_s, 0.0);
  EXPECT_FALSE(fz.stable());
  EXPECT_EQ(ours.separations, 0);
  EXPECT_EQ(ours.lost_s, 0.0);
  EXPECT_TRUE(ours.stable());
  // ours holds f_dm = 10 N: the force stays near it over the whole run
  EXPECT_GT(ours.min_fn, 5.0);
  EXPECT_LT(ours.max_fn, 15.0);
  // the paper's arm (0.1 kg links, 0.3 kg m^2) along the circle's normal: a finite positive
  // apparent mass; no torque limits, so no headroom bound; no pulse run, no margin
  EXPECT_GT(ours.max_mapp, 0.1);
  EXPECT_LT(ours.max_mapp, 1e3);
  EXPECT_TRUE(std::isinf(ours.push_headroom));
  EXPECT_EQ(ours.margin_runs, 0);
}

TEST(UnidirectionalStudyCell, TorqueLimitsBoundTheHeadroomAtThePulse) {
  UnidirectionalStudyOptions o = options();
  o.sets = {"simulation.duration=2.5"};
  o.only = {"spontaneous"};
  o.torque_limit = 20.0;
  const UnidirectionalStudy st = unidirectional_study_grid(o);
  const StudyResult r = run_study_cell(
      kScenario, cell_of(st, "spontaneous", "unidirectional", "kv1e4", "torque"));
  ASSERT_TRUE(r.ok) << r.failure;
  EXPECT_TRUE(std::isfinite(r.push_headroom));
  EXPECT_GT(r.push_headroom, 0.0);
}

TEST(UnidirectionalStudyOutputs, CsvAndMarkdownComeFromTheResults) {
  UnidirectionalStudyOptions o = options();
  o.only = {"spontaneous"};
  UnidirectionalStudy st = unidirectional_study_grid(o);
  st.results.resize(st.cells.size());
  long fuzzy = 0, ours = 0;
  for (std::size_t i = 0; i < st.cells.size(); ++i) {
    st.results[i].separations = static_cast<long>(i % 3);
    (st.cells[i].controller == "fuzzy" ? fuzzy : ours) += st.results[i].separations;
  }
  const std::string csv = unidirectional_study_csv(st);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 72);
  EXPECT_EQ(csv.rfind("table,controller,contact,condition,variant,status,separations,", 0), 0u);
  EXPECT_NE(csv.find("\nspontaneous,fuzzy,rigid_unilateral,noise,default,ok,0,"),
            std::string::npos);
  const std::string md = unidirectional_study_markdown(st);
  EXPECT_NE(md.find("**No pulse, one imperfection at a time"), std::string::npos);
  const std::string sum = "Separations over these 36 runs of 10 s: fuzzy " + std::to_string(fuzzy) +
                          ", unidirectional " + std::to_string(ours) + ".";
  EXPECT_NE(md.find(sum), std::string::npos) << md;
  // only the tables asked for
  EXPECT_EQ(md.find("Stiffness range"), std::string::npos);
  EXPECT_EQ(md.find("What bounds the margin"), std::string::npos);
}

}  // namespace
