// `fuzzyforce study unidirectional`: study.csv and study.md from the study's results (no run
// here: unidirectional_study.cpp runs the grid)
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "fuzzyforce/arena/unidirectional_study.hpp"

namespace fuzzyforce::arena {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();


std::string num(double v, int digits = 4) {
  if (std::isinf(v)) return "inf";
  return fmt::format("{:.{}g}", v, digits);
}

std::string margin_text(const StudyResult& r) {
  if (r.margin_failed) return "failed";
  if (r.opens_without) return "0 (opens with no pulse)";
  return num(r.margin);
}

std::string ratio_text(const StudyResult& ours, const StudyResult& theirs) {
  if (theirs.opens_without || theirs.margin <= 0.0) {
    return ours.opens_without ? "- (both open with no pulse)" : "inf (fuzzy opens with no pulse)";
  }
  return num(ours.margin / theirs.margin, 3);
}

}  // namespace

std::string unidirectional_study_csv(const UnidirectionalStudy& st) {
  std::string csv;
  csv += "table,controller,contact,condition,variant,status,separations,contact_lost_s,"
         "rms_force_error_N,max_normal_force_N,min_normal_force_N,max_dev_early_N,"
         "max_dev_late_N,max_apparent_mass_kg,push_headroom_N,stable,rms_force_error_pulse_N,"
         "min_normal_force_after_pulse_N,margin_N,opens_without_pulse,margin_runs\n";
  for (std::size_t i = 0; i < st.cells.size(); ++i) {
    const StudyCell& c = st.cells[i];
    const StudyResult& r = st.results[i];
    csv += fmt::format("{},{},{},{},{},{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{},",
                       c.table, c.controller, c.contact, c.condition, c.variant,
                       r.ok ? "ok" : "failed", r.separations, r.lost_s, r.rms_free, r.max_fn,
                       r.min_fn, r.max_dev_early, r.max_dev_late, r.max_mapp,
                       r.push_headroom, r.stable() ? 1 : 0);
    if (c.margin) {
      csv += fmt::format("{:.6g},{:.6g},{:.6g},{},{}\n", r.rms_pulse, r.min_fn_pulse, r.margin,
                         r.opens_without ? 1 : 0, r.margin_runs);
    } else {
      csv += ",,,,\n";
    }
  }
  return csv;
}

std::string unidirectional_study_markdown(const UnidirectionalStudy& st) {
  std::string md;
  const auto row = [&](std::vector<std::string> cols) {
    md += "| ";
    for (std::size_t i = 0; i < cols.size(); ++i) md += cols[i] + (i + 1 < cols.size() ? " | " : " |\n");
  };
  for (const Variant& cond : {st.realistic, st.ideal}) {
    const std::string table = cond.key == "ideal" ? "ideal" : "contract";
    if (!st.wanted(table)) continue;
    md += fmt::format("\n**{}**\n\n", cond.label);
    const bool with_ideal = table == "contract" && st.wanted("ideal");
    row({"contact model", "fuzzy margin (N)", "unidirectional margin (N)", "ratio",
         with_ideal ? "fuzzy ideal margin (N), ratio to it" : "-",
         "torque headroom at t = 2 s (N)",
         "fuzzy separations / lost (s), no pulse", "unidirectional separations / lost (s), no pulse",
         "fuzzy RMS force error (N), pulse / no pulse",
         "unidirectional RMS force error (N), pulse / no pulse", "unidirectional stable"});
    row({"---", "---", "---", "---", "---", "---", "---", "---", "---", "---", "---"});
    for (const Variant& contact : st.contacts) {
      const StudyResult* f = st.find(table, "fuzzy", contact.key, cond.key, "default");
      const StudyResult* u = st.find(table, "unidirectional", contact.key, cond.key, "default");
      const StudyResult* fi = with_ideal ? st.find("ideal", "fuzzy", contact.key, "ideal", "default") : nullptr;
      row({contact.label, margin_text(*f), margin_text(*u), ratio_text(*u, *f),
           fi ? fmt::format("{}, {}", margin_text(*fi), ratio_text(*u, *fi)) : "-",
           std::isinf(u->push_headroom) ? "unlimited" : num(u->push_headroom),
           fmt::format("{} / {}", f->separations, num(f->lost_s)),
           fmt::format("{} / {}", u->separations, num(u->lost_s)),
           fmt::format("{} / {}", num(f->rms_pulse), num(f->rms_free)),
           fmt::format("{} / {}", num(u->rms_pulse), num(u->rms_free)),
           u->stable() ? "yes" : (u->ok ? "no" : "failed: " + u->failure)});
    }
    // the claims of this table in one paragraph, from the rows above
    double worst = kInf, worst_ideal = kInf;
    std::string worst_at, worst_ideal_at, rms_worse;
    int fuzzy_opens = 0;
    long our_separations = 0;
    double mapp = 0.0;
    bool all_stable = true;
    for (const Variant& contact : st.contacts) {
      const StudyResult* f = st.find(table, "fuzzy", contact.key, cond.key, "default");
      const StudyResult* u = st.find(table, "unidirectional", contact.key, cond.key, "default");
      const StudyResult* fi = with_ideal ? st.find("ideal", "fuzzy", contact.key, "ideal", "default") : nullptr;
      our_separations += u->separations;
      mapp = std::max(mapp, u->max_mapp);
      all_stable = all_stable && u->stable();
      if (u->rms_pulse > f->rms_pulse) rms_worse += (rms_worse.empty() ? "" : ", ") + contact.key;
      if (f->opens_without || f->margin <= 0.0) {
        ++fuzzy_opens;
      } else if (u->margin / f->margin < worst) {
        worst = u->margin / f->margin;
        worst_at = contact.key;
      }
      if (fi && fi->margin > 0.0 && u->margin / fi->margin < worst_ideal) {
        worst_ideal = u->margin / fi->margin;
        worst_ideal_at = contact.key;
      }
    }
    md += fmt::format(
        "\nThe runs with no pulse (10 s) pass the arm through an apparent mass along the normal "
        "of up to {} kg. Over these {} contact models: unidirectional separates {} times with no "
        "pulse and is {}; the fuzzy controller opens with no pulse on {} of them; where it does "
        "not, the smallest margin ratio is {} ({}); unidirectional's RMS force error under the "
        "pulse is above the fuzzy one's on {}.",
        num(mapp, 3), st.contacts.size(), our_separations,
        all_stable ? "stable on all" : "NOT stable on all", fuzzy_opens, num(worst, 3), worst_at,
        rms_worse.empty() ? "none" : rms_worse);
    if (with_ideal) {
      md += fmt::format(" Against the fuzzy controller's margins under ideal conditions the "
                        "smallest ratio is {} ({}).",
                        num(worst_ideal, 3), worst_ideal_at);
    }
    md += "\n";
  }
  if (st.wanted("spontaneous")) {
    md += "\n**No pulse, one imperfection at a time: separations / time out of contact (s)**\n\n";
    std::vector<std::string> head{"condition"}, rule{"---"};
    for (const Variant& contact : st.contacts) {
      head.push_back(contact.key + " fuzzy");
      head.push_back(contact.key + " ours");
      rule.push_back("---");
      rule.push_back("---");
    }
    row(head);
    row(rule);
    for (const Variant& cond : st.single_conditions) {
      std::vector<std::string> cols{cond.label};
      for (const Variant& contact : st.contacts) {
        for (const char* c : {"fuzzy", "unidirectional"}) {
          const StudyResult* r = st.find("spontaneous", c, contact.key, cond.key, "default");
          cols.push_back(fmt::format("{} / {}", r->separations, num(r->lost_s, 3)));
        }
      }
      row(cols);
    }
    long ours = 0, theirs = 0;
    for (std::size_t i = 0; i < st.cells.size(); ++i) {
      if (st.cells[i].table != "spontaneous") continue;
      (st.cells[i].controller == "fuzzy" ? theirs : ours) += st.results[i].separations;
    }
    md += fmt::format("\nSeparations over these {} runs of 10 s: fuzzy {}, unidirectional {}.\n",
                      st.single_conditions.size() * st.contacts.size(), theirs, ours);
  }
  if (st.wanted("stiffness")) {
    md += "\n**Stiffness range, no pulse (Kelvin-Voigt, undamped): separations, max |f_n - f_dm| "
          "first 2 s / last 2 s (N), stable**\n\n";
    row({"k_e (N/m)", "realistic fuzzy", "realistic ours", "ideal fuzzy", "ideal ours"});
    row({"---", "---", "---", "---", "---"});
    for (const Variant& contact : st.stiffnesses) {
      std::vector<std::string> cols{contact.label};
      for (const char* cond : {"realistic", "ideal"}) {
        for (const char* c : {"fuzzy", "unidirectional"}) {
          const StudyResult* r = st.find("stiffness", c, contact.key, cond, "default");
          cols.push_back(fmt::format("{}, {} / {}, {}", r->separations, num(r->max_dev_early, 3),
                                     num(r->max_dev_late, 3),
                                     r->stable() ? "stable" : (r->ok ? "not stable" : "failed")));
        }
      }
      row(cols);
    }
    int unstable = 0;
    for (std::size_t i = 0; i < st.cells.size(); ++i) {
      if (st.cells[i].table == "stiffness" && st.cells[i].controller == "unidirectional") {
        unstable += !st.results[i].stable();
      }
    }
    md += fmt::format(
        "\nStable: the run ends without a fault, with no separation, and the force's envelope over "
        "the last 2 s is no wider than over the first 2 s after t = 0.5 s (or 0.5 N). "
        "Unidirectional is not stable in {} of these {} runs.\n",
        unstable, 2 * st.stiffnesses.size());
  }
  if (st.wanted("sensitivity")) {
    md += "\n**What bounds the margin: the realistic conditions with one change: margin (N), "
          "separations with no pulse (fuzzy / unidirectional where both ran)**\n\n";
    std::vector<std::string> head{"change"}, rule{"---"};
    for (const Variant& contact : st.contacts) {
      head.push_back(contact.key);
      rule.push_back("---");
    }
    row(head);
    row(rule);
    const auto cell_text = [&](const StudyResult* r) {
      return r ? fmt::format("{}, {}", margin_text(*r), r->separations) : std::string("-");
    };
    {
      std::vector<std::string> cols{"none (the defaults)"};
      for (const Variant& contact : st.contacts) {
        const StudyResult* f = st.find("contract", "fuzzy", contact.key, "realistic", "default");
        const StudyResult* u = st.find("contract", "unidirectional", contact.key, "realistic", "default");
        cols.push_back(fmt::format("{} / {}", cell_text(f), cell_text(u)));
      }
      row(cols);
    }
    for (const StudyChange& s : st.changes) {
      std::vector<std::string> cols{s.label};
      for (const Variant& contact : st.contacts) {
        const StudyResult* u = st.find("sensitivity", "unidirectional", contact.key, "realistic", s.label);
        if (s.both) {
          const StudyResult* f = st.find("sensitivity", "fuzzy", contact.key, "realistic", s.label);
          std::string text = fmt::format("{} / {}", cell_text(f), cell_text(u));
          // a torque-limit row: how much normal force the joints could add at the pulse
          if (s.label.rfind("torque limits", 0) == 0) {
            text += fmt::format(" (headroom {} N)", num(u->push_headroom, 3));
          }
          cols.push_back(text);
        } else {
          cols.push_back(cell_text(u));
        }
      }
      row(cols);
    }
  }
  return md;
}

}  // namespace fuzzyforce::arena
