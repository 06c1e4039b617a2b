// The documentation against the outputs and the inputs: every metrics.json key, every
// timeseries.csv column (2-D, 3-D and pose tasks) has its row in docs/outputs.md, and every key a
// shipped scenario uses and every key a registered controller or surface kind reads has its row in
// docs/scenario.md, under its section. A key added to the code without its documentation fails here.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "fuzzyforce/control/registry.hpp"
#include "fuzzyforce/geometry/registry.hpp"
#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/metrics.hpp"
#include "fuzzyforce/sim/timeseries.hpp"

namespace fuzzyforce {
namespace {

const std::string kSrc = FF_SOURCE_DIR;

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Where a heading line starts that is `heading` itself or `heading` and words after a space
/// ("### phases" finds "### phases and safety (the task supervisor)"), from `from`; npos if none.
std::size_t heading_at(const std::string& doc, const std::string& heading, std::size_t from) {
  for (std::size_t at = doc.find("\n" + heading, from); at != std::string::npos;
       at = doc.find("\n" + heading, at + 1)) {
    const std::size_t after = at + 1 + heading.size();
    if (after >= doc.size() || doc[after] == '\n' || doc[after] == ' ') return at;
  }
  return std::string::npos;
}

/// The text of `doc` from the heading `heading` up to the next heading that is one of `stops`
/// (headings as heading_at matches them), or to the end.
std::string section(const std::string& doc, const std::string& heading,
                    const std::vector<std::string>& stops) {
  const auto at = heading_at(doc, heading, 0);
  if (at == std::string::npos) return {};
  std::size_t end = std::string::npos;
  for (const auto& s : stops) {
    if (s == heading) continue;
    const auto e = heading_at(doc, s, at + 1);
    if (e != std::string::npos && e < end) end = e;
  }
  return doc.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

/// Every name a text writes in backticks, a backticked list such as `fdx,fdy` or `a.b.c` split
/// into its parts (a dotted path gives each component too).
std::set<std::string> backticked(const std::string& text) {
  std::set<std::string> names;
  const std::regex tick("`([^`\n]+)`");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), tick); it != std::sregex_iterator();
       ++it) {
    std::string span = (*it)[1].str();
    for (char& c : span) {
      if (c == ',' || c == ':' || c == '{' || c == '}' || c == '[' || c == ']') c = ' ';
    }
    std::istringstream words(span);
    for (std::string w; words >> w;) {
      names.insert(w);
      std::size_t from = 0;
      for (std::size_t dot = w.find('.'); dot != std::string::npos; dot = w.find('.', from)) {
        names.insert(w.substr(from, dot - from));
        from = dot + 1;
      }
      names.insert(w.substr(from));
    }
  }
  return names;
}

/// A column of a family numbered from 1 (q7, tau3, r12) is documented by its first member or by
/// the family's written range (`q1`..`qN`); any other column by its own name.
bool documented_column(const std::string& col, const std::set<std::string>& names) {
  if (names.count(col) > 0) return true;
  const auto digits = col.find_last_not_of("0123456789");
  if (digits == std::string::npos || digits + 1 == col.size()) return false;
  const std::string prefix = col.substr(0, digits + 1);
  return names.count(prefix + "1") > 0 &&
         (names.count(prefix + "N") > 0 || names.count(prefix + "9") > 0 ||
          col == prefix + "1");
}

// docs/outputs.md's sections, and the names one documents: its own and those of the task
// supervisor's section (which holds the supervisor's keys and its column); empty when the doc has
// no such section
const std::vector<std::string> kOutputSections{"## `timeseries.csv`", "## `metrics.json`",
                                               "## The task supervisor's statuses and metrics"};

std::set<std::string> outputs_names(const std::string& doc, const std::string& heading) {
  const std::string own = section(doc, heading, kOutputSections);
  if (own.empty()) return {};
  auto names = backticked(own);
  for (const auto& n : backticked(section(doc, kOutputSections[2], kOutputSections))) {
    names.insert(n);
  }
  return names;
}

TEST(DocsKeys, EveryMetricsKeyHasItsRowInOutputs) {
  const auto names = outputs_names(read(kSrc + "/docs/outputs.md"), kOutputSections[1]);
  ASSERT_FALSE(names.empty()) << "docs/outputs.md: no `metrics.json` section";
  int checked = 0;
  // every key metrics.json can hold: a supervised run's, with a warning and a safety stop
  Metrics all;
  all.phases = true;
  all.warnings = {"a warning"};
  all.safety_stop_reason = "max_force: 11 N > 10 N at t = 1 s";
  std::vector<std::string> keys;
  for (const auto& [k, v] : all.numeric()) keys.push_back(k);
  // the text keys metrics.json writes after the numbers (Metrics::to_json)
  const std::string json = all.to_json();
  const std::regex key("\"([a-z_0-9]+)\": ");
  for (auto it = std::sregex_iterator(json.begin(), json.end(), key); it != std::sregex_iterator();
       ++it) {
    keys.push_back((*it)[1].str());
  }
  for (const auto& k : keys) {
    EXPECT_TRUE(names.count(k) > 0) << "docs/outputs.md: metrics.json key `" << k
                                    << "` has no row in the metrics.json section";
    ++checked;
  }
  EXPECT_GE(checked, 25);
}

TEST(DocsKeys, EveryTimeseriesColumnHasItsRowInOutputs) {
  const auto names = outputs_names(read(kSrc + "/docs/outputs.md"), kOutputSections[0]);
  ASSERT_FALSE(names.empty()) << "docs/outputs.md: no `timeseries.csv` section";
  int checked = 0;
  // the planar arm, a 7-joint position task and a 6-joint pose task, with each controller's
  // rule strengths (Rule Set 2's three, Rule Set 1's nine)
  for (const auto& [dof, dim, strengths] :
       std::vector<std::tuple<int, int, std::vector<std::string>>>{
           {2, 2, {"w1", "w2", "w3"}},
           {2, 2, {"r1", "r2", "r3", "r4", "r5", "r6", "r7", "r8", "r9"}},
           {7, 3, {"w1", "w2", "w3"}},
           {6, 6, {}}}) {
    for (const auto& col : timeseries_columns(dof, dim, strengths, /*phase=*/true)) {
      EXPECT_TRUE(documented_column(col, names))
          << "docs/outputs.md: timeseries.csv column `" << col << "` (dof " << dof << ", task "
          << dim << ") has no row";
      ++checked;
    }
  }
  EXPECT_GE(checked, 100);
}

/// Every key path (a.b.c) of a YAML map, lists of maps walked through.
void key_paths(const YAML::Node& node, const std::string& prefix,
               std::vector<std::string>& out) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      const std::string k = kv.first.as<std::string>();
      const std::string path = prefix.empty() ? k : prefix + "." + k;
      out.push_back(path);
      key_paths(kv.second, path, out);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) key_paths(item, prefix, out);
  }
}

/// controller.rule_base names its inputs, outputs and terms as the user likes: those keys are the
/// user's, not the format's (the format's keys under them, e.g. an input's k_p, are checked).
bool users_own_name(const std::string& path) {
  if (path.rfind("controller.rule_base.", 0) != 0) return false;
  std::vector<std::string> c;
  std::istringstream parts(path);
  for (std::string part; std::getline(parts, part, '.');) c.push_back(part);
  if (c.size() < 4) return false;
  if (c[2] == "inputs") return c.size() == 4;
  if (c[2] == "outputs") return c.size() == 4 || c.size() == 5;
  if (c[2] == "rules") return c.size() >= 5;  // rules.if.NAME, rules.then.NAME
  return false;
}

TEST(DocsKeys, EveryScenarioKeyHasItsRowInScenarioMd) {
  const std::string doc = read(kSrc + "/docs/scenario.md");
  // the sections are the top level's keys; a heading that is not one (e.g. "3-D surfaces") stays
  // inside the section before it
  const std::vector<std::string> tops{"name",     "robot",     "plant",    "surface",
                                      "contact",  "trajectory", "force",   "disturbances",
                                      "controller", "sensor",  "actuators", "initial",
                                      "simulation", "output",  "metrics",  "phases", "safety"};
  std::vector<std::string> headings;
  for (const auto& t : tops) headings.push_back("### " + t);
  auto names_of = [&](const std::string& top) {
    // the task supervisor's two sections share one heading, "### phases and safety (...)"
    return backticked(section(doc, "### " + (top == "safety" ? std::string("phases") : top),
                              headings));
  };
  const auto top_names = backticked(section(doc, "### top level", headings));
  int checked = 0;
  auto check = [&](const std::string& path, const std::string& where) {
    const auto dot = path.find('.');
    const std::string top = path.substr(0, dot);
    const std::string leaf = path.substr(path.rfind('.') + 1);
    if (dot == std::string::npos) {
      EXPECT_TRUE(top_names.count(top) > 0)
          << "docs/scenario.md: top-level key `" << top << "` (" << where << ") has no row";
    } else {
      EXPECT_TRUE(names_of(top).count(leaf) > 0)
          << "docs/scenario.md: key `" << path << "` (" << where << ") has no row in ### "
          << top;
    }
    ++checked;
  };
  for (const auto& entry : std::filesystem::directory_iterator(kSrc + "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    std::vector<std::string> paths;
    key_paths(YAML::LoadFile(entry.path().string()), "", paths);
    for (const auto& p : paths) {
      if (users_own_name(p)) continue;
      check(p, entry.path().filename().string());
    }
  }
  for (const auto& kind : controller_kinds()) {
    for (const auto& k : kind.keys) check("controller." + k, "controller kind " + kind.name);
  }
  for (const auto& kind : surface_kinds()) {
    for (const auto& k : kind.keys) check("surface." + k, "surface kind " + kind.name);
  }
  EXPECT_GE(checked, 150);
}

}  // namespace
}  // namespace fuzzyforce
