// the arena's outputs: arena.csv, arena.json, arena.md (tables, ranking, strengths and
// weaknesses, the unidirectional/fuzzy ratio), all written from the cells' numbers, and the
// gnuplot figures
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzzyforce/arena/arena.hpp"
#include "fuzzyforce/arena/tune.hpp"
#include "fuzzyforce/io/json.hpp"
#include "fuzzyforce/io/process.hpp"
#include "fuzzyforce/io/recorder.hpp"
#include "fuzzyforce/sweep/detail.hpp"
#include "fuzzyforce/sweep/spec.hpp"

namespace fuzzyforce::arena {

namespace fs = std::filesystem;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// the rows with access by column name
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    throw std::invalid_argument(fmt::format("arena.csv: no column {}", name));
  }
  const std::string& at(const std::vector<std::string>& row, const std::string& name) const {
    static const std::string empty;
    const std::size_t c = col(name);
    return c < row.size() ? row[c] : empty;
  }
  double num(const std::vector<std::string>& row, const std::string& name) const {
    const std::string& s = at(row, name);
    if (s == "inf") return kInf;
    if (s.empty() || s == "nan") return std::nan("");
    return std::strtod(s.c_str(), nullptr);
  }
  // the row of a cell, or nullptr
  const std::vector<std::string>* find(const std::string& arm, const std::string& cond,
                                       const std::string& contact, const std::string& ctrl) const {
    for (const auto& r : rows) {
      if (at(r, "arm") == arm && at(r, "condition") == cond && at(r, "contact") == contact &&
          at(r, "controller") == ctrl) {
        return &r;
      }
    }
    return nullptr;
  }
  // distinct values of a column, in first-seen order (optionally within an arm)
  std::vector<std::string> values(const std::string& name, const std::string& arm = {}) const {
    std::vector<std::string> out;
    for (const auto& r : rows) {
      if (!arm.empty() && at(r, "arm") != arm) continue;
      const std::string& v = at(r, name);
      if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
    }
    return out;
  }
};

std::string num(double v, int digits = 4) {
  if (std::isnan(v)) return "-";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{:.{}g}", v, digits);
}

bool failed(const Table& t, const std::vector<std::string>& r) { return t.at(r, "status") != "ok"; }

std::string margin_text(const Table& t, const std::vector<std::string>& r) {
  if (t.at(r, "opens_without_pulse") == "1") return "0 (opens)";
  std::string s = num(t.num(r, "margin_N"));
  if (failed(t, r)) s += " (failed)";
  return s;
}

// a metric of the ranking: its column, whether higher is better, its label
struct RankMetric {
  std::string key, label;
  bool higher_better;
};
const std::vector<RankMetric>& rank_metrics() {
  static const std::vector<RankMetric> m{
      {"margin_min_N", "contact-retention margin (smallest of the three pulse poses)", true},
      {"contact_lost_s", "time out of contact with no pulse", false},
      {"rms_force_error_N", "RMS normal-force error", false},
      {"peak_over_fmax_N", "peak force over f_max", false},
      {"pulse_contact_lost_s", "time out of contact under the printed pulse", false},
      {"approach_overshoot_N", "first-contact overshoot", false},
      {"stable", "stability", true}};
  return m;
}

// the value a ranking compares: a failed cell is the worst
double rank_value(const Table& t, const std::vector<std::string>& r, const RankMetric& m) {
  if (failed(t, r)) return m.higher_better ? -kInf : kInf;
  double v = t.num(r, m.key);
  if (std::isnan(v)) v = m.higher_better ? -kInf : kInf;
  return v;
}

// competition ranks (1 = best, ties share the best rank) of `values`
std::vector<double> ranks(const std::vector<double>& values, bool higher_better) {
  std::vector<double> out(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::size_t better = 0;
    for (std::size_t j = 0; j < values.size(); ++j) {
      if (higher_better ? values[j] > values[i] : values[j] < values[i]) ++better;
    }
    out[i] = 1.0 + static_cast<double>(better);
  }
  return out;
}

struct Ranking {
  std::string arm, condition;
  std::vector<std::string> ctrls;  // sorted best first
  std::map<std::string, double> mean;
  std::map<std::string, int> place;  // competition rank of the mean rank: ties share a place
  std::map<std::string, std::map<std::string, double>> per_metric;  // ctrl -> metric -> mean
  std::set<std::string> discriminating;  // metrics on which not every entry ties
};

// over the tuned entries (the reference entries are not ranked)
Ranking rank(const Table& t, const std::string& arm, const std::string& cond) {
  Ranking rk{arm, cond, {}, {}, {}, {}};
  std::vector<std::string> ctrls;
  for (const auto& c : t.values("controller", arm)) {
    if (c.find('@') == std::string::npos) ctrls.push_back(c);
  }
  std::map<std::string, double> sum;
  std::map<std::string, std::map<std::string, double>> msum;
  std::map<std::string, int> count;
  int per_metric_count = 0;
  for (const auto& contact : t.values("contact", arm)) {
    std::vector<const std::vector<std::string>*> rows;
    for (const auto& c : ctrls) rows.push_back(t.find(arm, cond, contact, c));
    if (std::find(rows.begin(), rows.end(), nullptr) != rows.end()) continue;
    ++per_metric_count;
    for (const RankMetric& m : rank_metrics()) {
      std::vector<double> v;
      for (const auto* r : rows) v.push_back(rank_value(t, *r, m));
      const std::vector<double> rr = ranks(v, m.higher_better);
      if (std::any_of(rr.begin(), rr.end(), [](double x) { return x != 1.0; })) {
        rk.discriminating.insert(m.key);
      }
      for (std::size_t i = 0; i < ctrls.size(); ++i) {
        sum[ctrls[i]] += rr[i];
        msum[ctrls[i]][m.key] += rr[i];
        ++count[ctrls[i]];
      }
    }
  }
  for (const auto& c : ctrls) {
    rk.mean[c] = count[c] > 0 ? sum[c] / count[c] : kInf;
    for (const RankMetric& m : rank_metrics()) {
      rk.per_metric[c][m.key] = per_metric_count > 0 ? msum[c][m.key] / per_metric_count : kInf;
    }
  }
  rk.ctrls = ctrls;
  std::stable_sort(rk.ctrls.begin(), rk.ctrls.end(),
                   [&](const std::string& a, const std::string& b) { return rk.mean[a] < rk.mean[b]; });
  std::vector<double> means;
  for (const auto& c : rk.ctrls) means.push_back(rk.mean[c]);
  const std::vector<double> places = ranks(means, false);
  for (std::size_t i = 0; i < rk.ctrls.size(); ++i) {
    rk.place[rk.ctrls[i]] = static_cast<int>(places[i]);
  }
  return rk;
}

// the unidirectional / fuzzy margin ratio of one contact model
struct Ratio {
  std::string arm, condition, contact, ours, theirs;
  double ours_margin = 0.0, theirs_margin = 0.0, ratio = 0.0;
  bool theirs_opens = false, ours_opens = false, present = false;
};
Ratio ratio(const Table& t, const std::string& arm, const std::string& cond,
            const std::string& contact, const std::string& ours, const std::string& theirs) {
  Ratio r{arm, cond, contact, ours, theirs};
  const auto* a = t.find(arm, cond, contact, ours);
  const auto* b = t.find(arm, cond, contact, theirs);
  if (a == nullptr || b == nullptr) return r;
  r.present = true;
  r.ours_margin = t.num(*a, "margin_N");
  r.theirs_margin = t.num(*b, "margin_N");
  r.ours_opens = t.at(*a, "opens_without_pulse") == "1";
  r.theirs_opens = t.at(*b, "opens_without_pulse") == "1";
  r.ratio = r.theirs_opens || r.theirs_margin <= 0.0 ? (r.ours_opens ? std::nan("") : kInf)
                                                     : r.ours_margin / r.theirs_margin;
  return r;
}

std::string json_num(double v) {
  if (std::isnan(v)) return "null";
  if (std::isinf(v)) return v > 0 ? "\"inf\"" : "\"-inf\"";
  return format_number(v);
}

std::string md_table(const std::vector<std::string>& head,
                     const std::vector<std::vector<std::string>>& body) {
  std::string o = "|";
  for (const auto& h : head) o += " " + h + " |";
  o += "\n|";
  for (std::size_t i = 0; i < head.size(); ++i) o += " --- |";
  o += "\n";
  for (const auto& r : body) {
    o += "|";
    for (const auto& c : r) o += " " + c + " |";
    o += "\n";
  }
  return o + "\n";
}

std::string arm_label(const std::string& arm) {
  return arm == "paper" ? "the paper's 2-link arm (scenarios/huang2003-fuzzy.yaml)"
                        : "Panda (scenarios/panda-plane-circle.yaml)";
}

std::string contact_label(const std::string& key) {
  for (const auto& v : contact_models()) {
    if (v.key == key) return v.label;
  }
  return key;
}

std::string cond_label(const std::string& arm, const std::string& key) {
  for (const auto& v : conditions(arm == "paper")) {
    if (v.key == key) return v.label;
  }
  return key;
}

std::vector<Ratio> all_ratios(const Table& t) {
  std::vector<Ratio> out;
  for (const auto& arm : t.values("arm")) {
    for (const auto& cond : t.values("condition", arm)) {
      for (const auto& contact : t.values("contact", arm)) {
        for (const auto& [ours, theirs] :
             std::vector<std::pair<std::string, std::string>>{
                 {"unidirectional@defaults", "fuzzy_unidirectional@paper"},
                 {"unidirectional", "fuzzy_unidirectional"}}) {
          Ratio r = ratio(t, arm, cond, contact, ours, theirs);
          if (r.present) out.push_back(r);
        }
      }
    }
  }
  return out;
}

std::string ratio_text(const Ratio& r) {
  if (std::isnan(r.ratio)) return "- (both open with no pulse)";
  if (std::isinf(r.ratio)) return "inf (fuzzy opens with no pulse)";
  return num(r.ratio, 3);
}

}  // namespace

std::string arena_markdown(const std::vector<std::vector<std::string>>& rows,
                           const std::vector<std::string>& header, bool quick, double wall_s) {
  const Table t{header, rows};
  std::string md = "# Controller arena\n\n";
  md += fmt::format(
      "Generated by `fuzzyforce arena{}`{}; do not edit by hand. The method, the tuning, the "
      "conditions and every metric are defined in [README.md](README.md). {} cells.\n\n",
      quick ? " --quick" : "",
      wall_s >= 0.0 ? fmt::format(" in {:.0f} s", wall_s) : std::string(" (resumed)"),
      rows.size());
  md += "Entries: each controller type with its tuned gains (`docs/arena/tuned/TYPE.yaml`, "
        "by `fuzzyforce tune`), and three references: `impedance@paper` and "
        "`fuzzy_unidirectional@paper` at the paper's printed gains (their margins are the "
        "reproduction's), `unidirectional@defaults` (`controller: {type: unidirectional}`, the "
        "configuration docs/controllers.md's claims are made for). `fuzzy_rule_base` is not in "
        "the arena: its rules are the user's own, there is no fixed law to tune or compare.\n\n";
  std::vector<Ranking> rankings;
  for (const auto& arm : t.values("arm")) {
    const auto contacts = t.values("contact", arm);
    const auto ctrls = t.values("controller", arm);
    for (const auto& cond : t.values("condition", arm)) {
      md += fmt::format("## {}: {}\n\n", arm == "paper" ? "Paper's arm" : "Panda",
                        cond_label(arm, cond));
      md += fmt::format("On {}.\n\n", arm_label(arm));
      std::vector<std::string> head{"controller (gains)"};
      for (const auto& c : contacts) head.push_back(contact_label(c));
      const auto table = [&](const std::string& title, const auto& cellf) {
        std::vector<std::vector<std::string>> body;
        for (const auto& c : ctrls) {
          std::vector<std::string> line{c};
          for (const auto& contact : contacts) {
            const auto* r = t.find(arm, cond, contact, c);
            line.push_back(r == nullptr ? "-" : cellf(*r));
          }
          body.push_back(std::move(line));
        }
        md += "**" + title + "**\n\n" + md_table(head, body);
      };
      table("Contact-retention margin (N): the smallest outward pulse (t = 2 s, 0.06 s) that "
            "opens the contact; 0 (opens): it opens with no pulse",
            [&](const auto& r) { return margin_text(t, r); });
      table("Margin at the three pulse poses (N): the pulse at t = 2 / 4.2 / 5.5 s, and their "
            "minimum (ranked)",
            [&](const auto& r) {
              if (t.at(r, "opens_without_pulse") == "1") return std::string("0 (opens)");
              return fmt::format("{} / {} / {}; **{}**", num(t.num(r, "margin_N")),
                                 num(t.num(r, "margin_t4_2_N")), num(t.num(r, "margin_t5_5_N")),
                                 num(t.num(r, "margin_min_N")));
            });
      table("No pulse: separations / time out of contact (s)", [&](const auto& r) {
        return fmt::format("{} / {}", t.at(r, "separations"), num(t.num(r, "contact_lost_s")));
      });
      table("No pulse: RMS normal-force error (N)",
            [&](const auto& r) { return num(t.num(r, "rms_force_error_N")); });
      table("No pulse: peak normal force over f_max (N)",
            [&](const auto& r) { return num(t.num(r, "peak_over_fmax_N")); });
      table("Printed pulse (2 N): time out of contact (s)",
            [&](const auto& r) { return num(t.num(r, "pulse_contact_lost_s")); });
      table("Approach from 5 mm at 0.1 m/s: first-contact overshoot over f_dm (N)",
            [&](const auto& r) {
              return t.at(r, "approach_contact") == "1" ? num(t.num(r, "approach_overshoot_N"))
                                                        : std::string("no contact");
            });
      table("Stable (no growing oscillation over the 10 s run with no pulse; late / early force "
            "envelope, N)",
            [&](const auto& r) {
              return fmt::format("{}, {} / {}", t.at(r, "stable") == "1" ? "yes" : "**no**",
                                 num(t.num(r, "late_envelope_N"), 3),
                                 num(t.num(r, "early_envelope_N"), 3));
            });
      table("Limit cycle (chatter within a second of the run with no pulse: a sustained "
            "periodic oscillation of f_n or repeated separations; half peak-to-peak in N and "
            "period in ms when there is one; not ranked: its separations and time out of contact "
            "are)",
            [&](const auto& r) {
              if (t.at(r, "limit_cycle") != "1") return std::string("no");
              const double period = t.num(r, "limit_cycle_period_s");
              return period > 0.0 ? fmt::format("**yes**, {} N, {} ms",
                                                num(t.num(r, "limit_cycle_amplitude_N"), 3),
                                                num(1e3 * period, 3))
                                  : std::string("**yes**, repeated separations");
            });
      std::vector<std::string> fails;
      for (const auto& r : rows) {
        if (t.at(r, "arm") == arm && t.at(r, "condition") == cond && failed(t, r)) {
          fails.push_back(fmt::format("{} on {}: {}", t.at(r, "controller"),
                                      t.at(r, "contact"), t.at(r, "failure")));
        }
      }
      if (!fails.empty()) {
        md += "Failed runs (a fault: divergence, penetration or energy bound; counted as the "
              "worst in the ranking):\n\n";
        for (const auto& f : fails) md += "- " + f + "\n";
        md += "\n";
      }
      rankings.push_back(rank(t, arm, cond));
    }
  }

  md += "## Ranking\n\n";
  md += "Per arm and condition, over the tuned entries: on every contact model each metric ranks "
        "the controllers (1 = best; ties share the best rank; a failed cell is the worst): "
        "margin (the smallest of the three pulse poses; higher is better), time out of contact with no pulse, RMS normal-force error, "
        "peak force over f_max, time out of contact under the printed pulse, first-contact "
        "overshoot (lower is better) and stability (stable is better). The score is the mean "
        "rank over all of them; entries with the same score share a place.\n\n";
  for (const Ranking& rk : rankings) {
    md += fmt::format("**{}, {}**\n\n", rk.arm == "paper" ? "Paper's arm" : "Panda",
                      rk.condition);
    std::vector<std::vector<std::string>> body;
    for (std::size_t i = 0; i < rk.ctrls.size(); ++i) {
      const std::string& c = rk.ctrls[i];
      std::vector<std::string> line{fmt::format("{}", rk.place.at(c)), c, num(rk.mean.at(c), 3)};
      for (const RankMetric& m : rank_metrics()) line.push_back(num(rk.per_metric.at(c).at(m.key), 2));
      body.push_back(std::move(line));
    }
    std::vector<std::string> head{"rank", "controller", "mean rank"};
    for (const RankMetric& m : rank_metrics()) head.push_back(m.label);
    md += md_table(head, body);
  }

  md += "## What each controller is good and bad at\n\n";
  md += "From the ranking tables above: a metric is a strength where the controller's mean rank "
        "on it is at most 3 and among the best third of the entries, a weakness where it is among "
        "the worst three and the worst third (metrics on which every entry ties are neither); the "
        "counts are over the cells of the paper's arm (and the Panda's where run).\n\n";
  for (const auto& c : t.values("controller")) {
    if (c.find('@') != std::string::npos) continue;
    std::vector<std::string> good, bad;
    for (const Ranking& rk : rankings) {
      if (rk.mean.count(c) == 0) continue;
      const double n = static_cast<double>(rk.ctrls.size());
      for (const RankMetric& m : rank_metrics()) {
        if (rk.discriminating.count(m.key) == 0) continue;  // every entry ties: no strength
        const double v = rk.per_metric.at(c).at(m.key);
        const std::string where = fmt::format("{} ({} {}, mean rank {})", m.label, rk.arm,
                                              rk.condition, num(v, 2));
        if (v <= std::min(3.0, 1.0 + n / 3.0)) good.push_back(where);
        if (v > std::max(n - 3.0, 1.0 + 2.0 * n / 3.0)) bad.push_back(where);
      }
    }
    long keep = 0, total = 0, stable = 0, failures = 0, cycles = 0;
    double mmin = kInf, mmax = 0.0;
    for (const auto& r : rows) {
      if (t.at(r, "controller") != c) continue;
      ++total;
      if (t.at(r, "separations") == "0" && !failed(t, r)) ++keep;
      if (t.at(r, "stable") == "1") ++stable;
      if (t.at(r, "limit_cycle") == "1") ++cycles;
      if (failed(t, r)) ++failures;
      const double m = t.num(r, "margin_N");
      if (std::isfinite(m)) {
        mmin = std::min(mmin, m);
        mmax = std::max(mmax, m);
      }
    }
    md += fmt::format(
        "- **{}**: keeps contact with no pulse in {} of {} cells, stable in {}, a limit cycle "
        "in {}, failed in {}; margin {} to {} N.\n  Good at: {}.\n  Bad at: {}.\n",
        c, keep, total, stable, cycles, failures, num(mmin), num(mmax),
        good.empty() ? "nothing in the best third" : fmt::format("{}", fmt::join(good, "; ")),
        bad.empty() ? "nothing in the worst third" : fmt::format("{}", fmt::join(bad, "; ")));
  }
  md += "\n";

  md += "## Unidirectional against the paper's fuzzy controller\n\n";
  md += "The margin ratio of `unidirectional` over `fuzzy_unidirectional`, as the project states "
        "its goal (at least 2x under the realistic digital conditions on every contact model): "
        "the references (ours at its defaults, the paper's at its printed gains) and the tuned "
        "pair.\n\n";
  const std::vector<Ratio> ratios = all_ratios(t);
  {
    std::vector<std::vector<std::string>> body;
    for (const Ratio& r : ratios) {
      body.push_back({r.arm, r.condition, r.contact, r.ours + " / " + r.theirs,
                      r.theirs_opens ? "0 (opens)" : num(r.theirs_margin),
                      r.ours_opens ? "0 (opens)" : num(r.ours_margin), ratio_text(r),
                      std::isnan(r.ratio) ? "no" : (r.ratio >= 2.0 ? "yes" : "**no**")});
    }
    md += md_table({"arm", "condition", "contact", "pair", "fuzzy margin (N)",
                    "unidirectional margin (N)", "ratio", ">= 2x"},
                   body);
  }
  for (const Ratio& r : ratios) {
    if (r.condition != "realistic" || std::isnan(r.ratio) || r.ratio >= 2.0) continue;
    const bool at_fdm = std::abs(r.ours_margin - 10.0) <= 0.5;
    // the tuned pair: both entries carry the tuner's gains, not a reference's
    const bool tuned_pair = r.ours.find('@') == std::string::npos &&
                            r.theirs.find('@') == std::string::npos;
    md += fmt::format(
        "- Not met: {} on {} ({}): {} N against {} N, ratio {}.{}\n", r.ours, r.contact, r.arm,
        num(r.ours_margin), num(r.theirs_margin), ratio_text(r),
        at_fdm ? " Ours sits at f_dm = 10 N, the bound of any causal controller on a surface "
                 "faster than the force measurement (docs/controllers.md, \"What bounds the "
                 "margin\")."
        : tuned_pair
            ? " Both are tuned: the tuner also raised the fuzzy controller's own margin (its "
              "target inertia m_m in docs/arena/tuned/fuzzy_unidirectional.yaml is below the "
              "paper's 1.2, and the margin grows about as 1/m_m: "
              "docs/huang2003/report.md, the sensitivity to m_m), while ours is bounded by the "
              "torque headroom and the latency (docs/controllers.md, \"What bounds the margin\")."
            : " See docs/controllers.md, \"What bounds the margin\" (torque headroom, "
              "latency).");
  }
  md += "\n## Figures\n\n";
  md += "Margins per controller and contact model (a margin of 0, the contact opens with no "
        "pulse, is drawn at 0.1 N on the log axis):\n\n";
  for (const auto& arm : t.values("arm")) {
    for (const auto& cond : t.values("condition", arm)) {
      md += fmt::format("![margins, {} {}](margin_{}_{}.png)\n\n", arm, cond, arm, cond);
    }
  }
  md += "Normal force of the approach from 5 mm at 0.1 m/s, tuned entries, time from the first "
        "contact:\n\n";
  for (const auto& arm : t.values("arm")) {
    for (const auto& cond : t.values("condition", arm)) {
      for (const auto& contact : t.values("contact", arm)) {
        md += fmt::format("![approach, {} {} {}](approach_{}_{}_{}.png)\n", arm, cond, contact,
                          arm, cond, contact);
      }
      md += "\n";
    }
  }
  return md;
}

namespace {

std::string arena_json(const Table& t, bool quick, double wall_s) {
  std::string j = fmt::format("{{\n  \"generator\": \"fuzzyforce arena{}\",\n  \"wall_s\": {},\n",
                              quick ? " --quick" : "", json_num(wall_s));
  j += "  \"cells\": [\n";
  const std::set<std::string> text{"arm", "controller", "type", "gains", "contact",
                                   "condition", "status", "failure"};
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    j += "    {";
    for (std::size_t c = 0; c < t.header.size(); ++c) {
      const std::string& v = c < t.rows[i].size() ? t.rows[i][c] : std::string();
      j += fmt::format("{}{}: ", c ? ", " : "", json_literal(t.header[c]));
      j += text.count(t.header[c]) ? json_literal(v) : json_num(t.num(t.rows[i], t.header[c]));
    }
    j += i + 1 < t.rows.size() ? "},\n" : "}\n";
  }
  j += "  ],\n  \"ratios\": [\n";
  const auto ratios = all_ratios(t);
  for (std::size_t i = 0; i < ratios.size(); ++i) {
    const Ratio& r = ratios[i];
    j += fmt::format(
        "    {{\"arm\": {}, \"condition\": {}, \"contact\": {}, \"ours\": {}, \"theirs\": {}, "
        "\"ours_margin_N\": {}, \"theirs_margin_N\": {}, \"theirs_opens_without_pulse\": {}, "
        "\"ours_opens_without_pulse\": {}, \"ratio\": {}}}{}\n",
        json_literal(r.arm), json_literal(r.condition), json_literal(r.contact), json_literal(r.ours),
        json_literal(r.theirs), json_num(r.ours_margin), json_num(r.theirs_margin),
        r.theirs_opens ? "true" : "false", r.ours_opens ? "true" : "false", json_num(r.ratio),
        i + 1 < ratios.size() ? "," : "");
  }
  j += "  ],\n  \"ranking\": [\n";
  std::vector<std::string> items;
  for (const auto& arm : t.values("arm")) {
    for (const auto& cond : t.values("condition", arm)) {
      const Ranking rk = rank(t, arm, cond);
      for (std::size_t i = 0; i < rk.ctrls.size(); ++i) {
        items.push_back(fmt::format(
            "    {{\"arm\": {}, \"condition\": {}, \"rank\": {}, \"controller\": {}, "
            "\"mean_rank\": {}}}",
            json_literal(arm), json_literal(cond), rk.place.at(rk.ctrls[i]), json_literal(rk.ctrls[i]),
            json_num(rk.mean.at(rk.ctrls[i]))));
      }
    }
  }
  for (std::size_t i = 0; i < items.size(); ++i) j += items[i] + (i + 1 < items.size() ? ",\n" : "\n");
  j += "  ]\n}\n";
  return j;
}

// gnuplot: a clustered bar chart of margins and the approach traces
void plots(const std::string& dir, const Table& t) {
  require_gnuplot();
  const fs::path out(dir);
  fs::create_directories(out / "plot");
  std::string gp = "# written by fuzzyforce arena; rerun with: gnuplot arena.gp\n"
                   + gnuplot_terminal("pngcairo", "size 1100,520 font ',10'") +
                   "set grid ytics\nset key outside right\n";
  for (const auto& arm : t.values("arm")) {
    const auto contacts = t.values("contact", arm);
    const auto ctrls = t.values("controller", arm);
    for (const auto& cond : t.values("condition", arm)) {
      // rows: controllers; columns: contact models
      std::string dat = "controller";
      for (const auto& c : contacts) dat += " " + c;
      dat += "\n";
      for (const auto& c : ctrls) {
        dat += c;
        for (const auto& contact : contacts) {
          const auto* r = t.find(arm, cond, contact, c);
          double m = r == nullptr ? std::nan("") : t.num(*r, "margin_N");
          if (r != nullptr && (t.at(*r, "opens_without_pulse") == "1" || m <= 0.0)) m = 0.1;
          dat += ' ';
          dat += std::isfinite(m) ? format_number(m) : std::string("NaN");
        }
        dat += "\n";
      }
      const std::string name = fmt::format("margin_{}_{}", arm, cond);
      write_file_atomic((out / "plot" / (name + ".dat")).string(), dat);
      gp += fmt::format(
          "set output '{0}.png'\nset title 'Contact-retention margin, {1}, {2}'\n"
          "set style data histograms\nset style histogram clustered gap 1\n"
          "set style fill solid 0.8 border -1\nset logscale y\nset ylabel 'margin (N)'\n"
          "set xtics rotate by -30\nset yrange [0.05:*]\n"
          "plot for [i=2:{3}] 'plot/{0}.dat' using i:xtic(1) title columnheader(i)\n"
          "unset logscale y\nset yrange [*:*]\nset style data lines\nset xtics norotate\n",
          name, arm, cond, contacts.size() + 1);
      for (const auto& contact : contacts) {
        const std::string an = fmt::format("approach_{}_{}_{}", arm, cond, contact);
        std::string plot_cmd;
        // one colour and dash per controller, the same in every figure (gnuplot's own cycle
        // repeats after 8 colours): 10 colours, then the dash pattern changes
        static constexpr const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                                   "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
                                                   "#bcbd22", "#17becf"};
        std::size_t style = 0;
        for (const auto& c : ctrls) {
          if (c.find('@') != std::string::npos) continue;
          const std::size_t k = style++;
          const auto* r = t.find(arm, cond, contact, c);
          if (r == nullptr) continue;
          const std::string trace = fmt::format("traces/{}.dat", t.at(*r, "index"));
          if (!fs::exists(out / trace)) continue;
          plot_cmd += fmt::format("{}'{}' using 1:2 with lines lw 1.5 lc rgb '{}' dt {} title '{}'",
                                  plot_cmd.empty() ? "" : ", ", trace, kColours[k % 10],
                                  1 + (k / 10 + k % 3) % 5, c);
        }
        if (plot_cmd.empty()) continue;
        gp += fmt::format(
            "set output '{}.png'\nset title 'Approach from 5 mm at 0.1 m/s: {}, {}, {}'\n"
            "set xlabel 't - t_contact (s)'\nset ylabel 'f_n (N)'\nset xrange [-0.02:0.5]\n"
            "plot {}\nset xrange [*:*]\nset xlabel ''\n",
            an, arm, cond, contact, plot_cmd);
      }
    }
  }
  const GnuplotRun run = run_gnuplot(dir, "arena.gp", gp, "arena-plot.log");
  if (!run.ok) throw std::runtime_error(run.message);
}

}  // namespace

std::string write_arena_outputs(const std::string& dir, const std::vector<std::string>& header,
                                const std::vector<std::vector<std::string>>& rows, bool quick,
                                double wall_s) {
  const Table t{header, rows};
  std::string csv;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (i > 0) csv += ',';
    csv += header[i];
  }
  csv += "\n";
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (i > 0) csv += ',';
      csv += sweep_detail::csv_field(r[i]);
    }
    csv += "\n";
  }
  const fs::path out(dir);
  write_file_atomic((out / "arena.csv").string(), csv);
  write_file_atomic((out / "arena.json").string(), arena_json(t, quick, wall_s));
  write_file_atomic((out / "arena.md").string(), arena_markdown(rows, header, quick, wall_s));
  plots(dir, t);
  // the terminal: the ranking of each arm and condition
  std::string text;
  for (const auto& arm : t.values("arm")) {
    for (const auto& cond : t.values("condition", arm)) {
      const Ranking rk = rank(t, arm, cond);
      text += fmt::format("{} {}:", arm, cond);
      for (const auto& c : rk.ctrls) text += fmt::format(" {}. {}", rk.place.at(c), c);
      text += "\n";
    }
  }
  return text + fmt::format("wrote {0}/arena.md, {0}/arena.csv, {0}/arena.json and figures\n", dir);
}

}  // namespace fuzzyforce::arena
