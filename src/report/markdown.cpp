// report.md and the terminal claims table of `fuzzyforce reproduce huang2003`: the claims, the
// margins, the sensitivity studies and the outlook, formatted from ReportData (the set-up table
// is markdown_setup.cpp)
#include "fuzzyforce/report/markdown.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <vector>

#include "fuzzyforce/contact/contact_model.hpp"
#include "fuzzyforce/report/figures.hpp"
#include "fuzzyforce/report/study.hpp"
#include "markdown_detail.hpp"

namespace fuzzyforce {

using namespace report_detail;

namespace {

std::string verdict(bool holds) { return holds ? "**holds**" : "**does not hold**"; }

std::string count_word(std::size_t n) {
  static const char* const words[] = {"no",  "one",   "two",   "three", "four", "five",
                                      "six", "seven", "eight", "nine",  "ten"};
  return n < std::size(words) ? words[n] : fmt::format("{}", n);
}

// "no separation", "1 separation", "2 separations"
std::string separations(long n) {
  if (n == 0) return "no separation";
  return fmt::format("{} separation{}", n, n == 1 ? "" : "s");
}

std::string claims_table(const ReportData& rd, const std::string& dir) {
  const auto& cols = rd.claims.at(dir);
  std::string t = "| claim |";
  std::string sep = "|---|";
  for (const auto& c : cols) {
    t += " " + c.variant + " |";
    sep += "---|";
  }
  t += "\n" + sep + "\n";
  for (std::size_t i = 0; i < claim_names().size(); ++i) {
    t += "| " + claim_names()[i] + " |";
    for (const auto& c : cols) {
      t += fmt::format(" {}: {} |", verdict(c.cells[i].holds), c.cells[i].evidence);
    }
    t += "\n";
  }
  return t;
}

std::string summary_sentences(const ReportData& rd) {
  std::string out;
  const auto& cols = rd.claims.at(st::main_direction().key);
  for (std::size_t i = 0; i < claim_names().size(); ++i) {
    std::vector<std::string> yes, no;
    for (const auto& c : cols) (c.cells[i].holds ? yes : no).push_back(c.variant);
    out += fmt::format("- Claim {}: ", claim_names()[i]);
    if (no.empty()) {
      out += "holds under every environment.\n";
    } else if (yes.empty()) {
      out += "does **not** hold under any environment with the printed parameters.\n";
    } else {
      out += fmt::format("holds under {}; does **not** hold under {}.\n", fmt::join(yes, ", "),
                         fmt::join(no, ", "));
    }
  }
  return out;
}

std::string metrics_table(const ReportData& rd, const std::string& variant) {
  const std::string dir = st::main_direction().key;
  const Metrics& mi = metrics_of(rd, st::run_name("impedance", variant, dir));
  const Metrics& mf = metrics_of(rd, st::run_name("fuzzy", variant, dir));
  std::string t = "| metric | fixed impedance | fuzzy |\n|---|---|---|\n";
  const auto a = mi.numeric(), b = mf.numeric();
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].first == "wall_time_s") continue;
    t += fmt::format("| `{}` | {:.6g} | {:.6g} |\n", a[i].first, a[i].second, b[i].second);
  }
  t += fmt::format("| `status` | {} | {} |\n", mi.status, mf.status);
  return t;
}

std::string all_variants_table(const ReportData& rd) {
  const double t0 = rd.impedance.disturbances.empty() ? rd.impedance.metrics.from
                                                      : rd.impedance.disturbances[0].start;
  std::string t = fmt::format(
      "| environment | controller | min fn after {} s (N) | contact lost (s) | separations | RMS "
      "force error (N) | RMS position error (mm) | peak torque (N m) | d_m range (N s/m) |\n"
      "|---|---|---|---|---|---|---|---|---|\n",
      t0);
  for (const auto& v : rd.variants) {
    for (const char* c : {"impedance", "fuzzy"}) {
      const Metrics& m = metrics_of(rd, st::run_name(c, v.key, st::main_direction().key));
      t += fmt::format(
          "| {} | {} | {:.4g} | {:.4g} | {} | {:.4g} | {:.4g} | {:.4g} | {:.4g} - {:.4g} |\n",
          v.key, c, m.min_normal_force_after_disturbance_N, m.contact_lost_s, m.separations,
          m.rms_force_error_N, 1e3 * m.rms_position_error_m, m.max_abs_torque_Nm, m.dm_min,
          m.dm_max);
    }
  }
  return t;
}

std::string margins_table(const ReportData& rd) {
  std::string t =
      "| environment | fixed impedance (N) | fuzzy (N) | fuzzy / impedance |\n"
      "|---|---|---|---|\n";
  for (const auto& v : rd.variants) {
    const MarginResult* a = find_margin(rd, "impedance", v.key, "m_m", main_mm(rd, "impedance"));
    const MarginResult* b = find_margin(rd, "fuzzy", v.key, "m_m", main_mm(rd, "fuzzy"));
    std::string ratio = "-";
    if (a && b && a->bracketed && b->bracketed && a->margin > 0 && std::isfinite(a->margin) &&
        std::isfinite(b->margin)) {
      ratio = fmt::format("{:.3f}", b->margin / a->margin);
    }
    t += fmt::format("| {} | {} | {} | {} |\n", v.key, a ? format_margin(*a) : "-",
                     b ? format_margin(*b) : "-", ratio);
  }
  return t;
}

std::string kp_table(const ReportData& rd) {
  std::string t =
      "| environment | k_p = k_n | d_m range over the run (N s/m) | margin (N) |\n"
      "|---|---|---|---|\n";
  for (const auto& v : rd.variants) {
    for (const auto& c : slope_cases(rd, v.key)) {
      const Metrics& m = metrics_of(rd, c.run);
      t += fmt::format("| {} | {} | {:.5g} - {:.5g} | {} |\n", v.key, c.label, m.dm_min, m.dm_max,
                       margin_cell(rd, "fuzzy", v.key, c.study, c.value));
    }
  }
  return t;
}

std::string mm_table(const ReportData& rd) {
  std::string t =
      "| environment | m_m | fixed impedance margin (N) | fuzzy margin (N) |\n"
      "|---|---|---|---|\n";
  const auto gi = st::inertia_grid(main_mm(rd, "impedance"));
  const auto gf = st::inertia_grid(main_mm(rd, "fuzzy"));
  for (const auto& v : rd.variants) {
    for (std::size_t i = 0; i < gi.size(); ++i) {
      const std::string mm =
          gi[i] == gf[i] ? fmt::format("{}", gi[i]) : fmt::format("{} / {}", gi[i], gf[i]);
      t += fmt::format("| {} | {} | {} | {} |\n", v.key, mm,
                       margin_cell(rd, "impedance", v.key, "m_m", gi[i]),
                       margin_cell(rd, "fuzzy", v.key, "m_m", gf[i]));
    }
  }
  return t;
}

// why a 1/m_m check on a compliant contact kept contact: the contact's own normal mode
// (compliant_normal_mode, run by reproduce_huang2003), with the margins it predicts beside the
// bisection's
std::string compliant_check_text(const ReportData& rd, const CompliantCheck& c) {
  const auto v = std::find_if(rd.variants.begin(), rd.variants.end(),
                              [&](const ContactVariant& x) { return x.key == c.variant; });
  if (v == rd.variants.end() || rd.impedance.disturbances.empty() || c.grid_modes.empty()) {
    return "";
  }
  const Scenario& s = rd.impedance;
  const auto& pulse = s.disturbances[0];
  const double mm0 = main_mm(rd, "impedance");
  const MarginResult* r0 = find_margin(rd, "impedance", c.variant, "m_m", mm0);
  if (!usable(r0)) return "";
  const Metrics& m = metrics_of(rd, c.run);
  // the grid starts at the shipped m_m
  const CompliantNormalMode& here = c.mode;
  const CompliantNormalMode& there = c.grid_modes.front().second;
  std::string out = fmt::format(
      "  - {}: the check at m_m = {:.3g} kept contact (min fn {:.4g} N, {}), where "
      "the 1/m_m scaling predicted a margin of {:.4g} N; the bisection at that m_m finds {} N. "
      "The 1/m_m scaling is the rigid closed form. On a Kelvin-Voigt contact the penetration "
      "delta has a mode of its own: with f_n = k_e delta + c_e delta_dot the normal row of eq. 7 "
      "reads m_m delta_ddot + (d_m + c_e) delta_dot + (k_m + k_e) delta = f_dm - m_m (n^T M_r^-1 "
      "n) F (tangential coupling and curvature left out), a mass-spring-damper with w_n = "
      "sqrt((k_e + k_m) / m_m) and zeta = (d_m + c_e) / (2 sqrt(m_m (k_e + k_m))), at rest at "
      "f_n = f_dm k_e / (k_e + k_m) = {:.4g} N. A pulse held for ever lowers f_n by k_e m_m (n^T "
      "M_r^-1 n) / (k_e + k_m) per N, in proportion to m_m; a pulse much shorter than 1 / w_n "
      "hands over only its impulse, and the drop then grows as sqrt(m_m). The peak drop of this "
      "equation under the printed {} s pulse (k_e = {} N/m, c_e = {} N s/m, d_m = {}, k_m = {}, "
      "n^T M_r^-1 n = {:.4g} 1/kg), and the margin f_n at rest / peak drop per N:\n\n",
      c.variant, c.m_m, m.min_normal_force_after_disturbance_N, separations(m.separations),
      c.predicted_margin, format_margin(c.margin), here.rest_force, pulse.duration,
      st::format_stiffness(v->spec.stiffness), v->spec.damping, s.controller.damping,
      s.controller.stiffness, rd.n_Mrinv_n);
  out +=
      "    | m_m | w_n (rad/s) | w_n T (rad) | zeta | peak / held drop | margin, this model (N) "
      "| margin, bisection (N) |\n"
      "    |---|---|---|---|---|---|---|\n";
  const auto row = [&](double m_m, const CompliantNormalMode& md, const std::string& bisection) {
    out += fmt::format("    | {:.3g} | {:.4g} | {:.3g} | {:.3g} | {:.3g} | {:.4g} | {} |\n", m_m,
                       md.w_n, md.w_n * pulse.duration, md.zeta, md.peak_drop / md.static_drop,
                       md.margin(), bisection);
  };
  for (const auto& [mm, md] : c.grid_modes) {
    row(mm, md, margin_cell(rd, "impedance", c.variant, "m_m", mm));
  }
  row(c.m_m, here, format_margin(c.margin));
  const double d0 = there.peak_drop / there.static_drop, d1 = here.peak_drop / here.static_drop;
  out += fmt::format(
      "\n    At m_m = {} the {} s pulse spans w_n T = {:.3g} rad of the mode and the peak drop is "
      "{:.3g} x the held one; at m_m = {:.3g} it spans {:.3g} rad and the mode passes on {:.3g} "
      "x. So m_m grows {:.3g} x but the drop per N only {:.3g} x{}. Under the printed pulse this "
      "equation gives a minimum f_n of {:.4g} N; the run gave {:.4g} N.",
      mm0, pulse.duration, there.w_n * pulse.duration, d0, c.m_m, here.w_n * pulse.duration, d1,
      c.m_m / mm0, here.peak_drop / there.peak_drop,
      usable(&c.margin) && c.margin.margin > pulse.magnitude
          ? fmt::format(", and the margin stays above the {} N pulse", pulse.magnitude)
          : std::string(),
      c.predicted_min_force, m.min_normal_force_after_disturbance_N);
  if (!c.long_run.empty()) {
    const Metrics& l = metrics_of(rd, c.long_run);
    const bool opens = l.separations > 0;
    out += fmt::format(
        " The same {} N pulse held until the mode's first peak, pi / w_d = {:.3g} s, {} the "
        "contact at m_m = {:.3g} (`{}`: min fn {:.4g} N, contact lost {:.4g} s, {}){}.",
        pulse.magnitude, c.long_duration, opens ? "opens" : "does not open", c.m_m, c.long_run,
        l.min_normal_force_after_disturbance_N, l.contact_lost_s, separations(l.separations),
        opens ? ": the pulse was too short for the mode, not too weak for the controller" : "");
  }
  return out + "\n";
}

// which change (if any) gives each printed claim: the outlook claims_outlook computed
std::string what_would_hold(const ReportData& rd) {
  const ClaimsOutlook& o = rd.outlook;
  std::string out;
  // claim 1: the impedance margin at the printed m_m against the printed pulse
  out += fmt::format("- Claim 1 needs the fixed impedance margin below the printed {} N pulse. ",
                     o.pulse);
  out += o.any_below ? "It is below the pulse in at least one environment.\n"
                     : fmt::format(
                           "With m_m = {} it is above the pulse in every environment, so "
                           "the contact cannot open. On a rigid contact the margin scales "
                           "as 1 / m_m (the closed form above); if it did everywhere, a "
                           "target inertia large enough would open it at {} N:\n",
                           o.m_m, o.pulse);
  for (const auto& n : o.needed) {
    std::vector<std::string> products;
    for (double p : n.products) products.push_back(fmt::format("{:.3g}", p));
    out += "  - " +
           fmt::format(
               "{}: margin {:.4g} N, margin x m_m = {} N kg over m_m = {}, so "
               "m_m >= {:.3g}",
               n.variant, n.margin, fmt::join(products, ", "), joined(o.inertia_grid), n.m_m) +
           "\n";
  }
  if (!rd.mm_checks.empty()) {
    out += fmt::format(
        "  Checked with real runs at {} x that m_m, printed pulse along the {}:\n\n"
        "  | run | m_m | min fn after the pulse (N) | contact lost (s) | separations |\n"
        "  |---|---|---|---|---|\n",
        st::kInertiaCheckFactor, st::main_direction().label);
    for (const auto& [name, mm] : rd.mm_checks) {
      const Metrics& m = metrics_of(rd, name);
      out += fmt::format("  | {} | {:.3g} | {:.4g} | {:.4g} | {} |\n", name, mm,
                         m.min_normal_force_after_disturbance_N, m.contact_lost_s, m.separations);
    }
    out += "\n";
    if (!rd.compliant_checks.empty()) {
      out += "  Where a check kept contact under the fixed impedance, the scaling did not hold:\n";
      for (const auto& c : rd.compliant_checks) out += compliant_check_text(rd, c);
      out += "\n";
    }
  }
  // claims 1 and 2 together: the fuzzy margin must exceed the impedance one
  if (o.ratio_hi > 0.0) {
    out += fmt::format(
        "- Claims 1 and 2 together need a setting in which the pulse opens the contact under the "
        "fixed impedance and not under the fuzzy controller, i.e. a fuzzy margin above the "
        "impedance margin. Over every tested setting ({} environments; m_m = {}; k_p = k_n = {}) "
        "the ratio fuzzy / impedance margin lies in [{:.3f}, {:.3f}]{}.\n",
        count_word(rd.variants.size()), joined(o.inertia_grid), fmt::join(slope_labels(rd), ", "),
        o.ratio_lo, o.ratio_hi,
        o.ratio_hi < 1.05
            ? ": no tested change separates the two controllers, because d_m and k_m "
              "hardly enter the force response to a short pulse (see the closed form above)"
            : "");
  }
  // claim 5: where d_m covers at least 10 % of [d_s, d_b]
  std::vector<std::string> adapts;
  for (const auto& a : o.adapting) {
    adapts.push_back(fmt::format("{} with k_p = k_n = {} (d_m {:.4g} - {:.4g})", a.variant,
                                 a.slopes, a.dm_min, a.dm_max));
  }
  out += "- Claim 5 (d_m visibly adapts) holds in: " +
         (adapts.empty() ? std::string("no tested setting")
                         : fmt::format("{}", fmt::join(adapts, "; "))) +
         ".\n";
  return out;
}

}  // namespace

const ContactVariant& figure_variant(const ReportData& rd) {
  if (const ContactVariant* v = shipped_variant(rd.variants, rd.impedance.contact)) return *v;
  return rd.variants.at(0);
}

std::string format_margin(const MarginResult& r) {
  if (r.opens_without_disturbance) return "0 (opens without disturbance)";
  if (!r.bracketed) return fmt::format("> {:.4g}", r.low);
  return fmt::format("{:.4g}{}", r.margin, r.failed ? " (a trial run failed)" : "");
}

std::string report_markdown(const ReportData& rd) {
  const auto& main_dir = st::main_direction();
  std::string md;
  md += "# Reproduction of Huang, Ge and Lee (2003), Section 4\n\n";
  md +=
      "Generated by `fuzzyforce reproduce huang2003 --out DIR`. Every number on this page comes "
      "from the runs that command made; it writes their `timeseries.csv` and `metrics.json` to "
      "`DIR/runs/`, and the figures as PNG and SVG beside `report.md` (the released copy in "
      "`docs/huang2003/` keeps only this page and the PNGs). Nothing is typed in. The paper's "
      "figures are not available as data, only its text claims, so each claim is judged "
      "against the criterion stated below it.\n\n";
  md += "## Set-up\n\n" + setup_table(rd) + "\n";

  md += fmt::format("## Claims of Section 4 (disturbance along the {})\n\n", main_dir.label);
  md += claims_table(rd, main_dir.key) + "\n";
  md +=
      "Criteria: (1) the fixed impedance controller's normal force reaches 0 or below after the "
      "disturbance starts; (2) the fuzzy controller's normal force stays above 0 over the whole "
      "metrics window; (3) both RMS errors (normal force against f_dm, position against r_d) "
      "are smaller under the fuzzy controller; (4) the fuzzy controller's peak torque is "
      "finite and within twice the fixed impedance controller's; (5) the fuzzy d_m covers at "
      "least 10 % of the interval [d_s, d_b] over the run.\n\n";
  md += "### Summary\n\n" + summary_sentences(rd) + "\n";
  for (std::size_t i = 1; i < st::kDirections.size(); ++i) {
    md += fmt::format("## The same claims with the disturbance along the {}\n\n",
                      st::kDirections[i].label) +
          claims_table(rd, st::kDirections[i].key) + "\n";
  }

  const MarginOptions mo{};
  md += "## Contact-retention margin\n\n";
  md += fmt::format(
      "The smallest magnitude of the same {} s pulse at t = {} s, along the {}, that makes the "
      "contact open (a separation: the normal force drops to 0 or below after t = {} s), found by "
      "doubling from {} N and bisection to {} %. Each trial run ends {} s after the pulse ends. "
      "This is the single number that says which controller keeps contact better.\n\n",
      rd.fuzzy.disturbances.at(0).duration, rd.fuzzy.disturbances.at(0).start, main_dir.label,
      rd.fuzzy.metrics.from, mo.first_guess, 100.0 * mo.rel_tol, mo.settle);
  md += margins_table(rd) + "\n";
  const auto rigid = std::find_if(
      rd.variants.begin(), rd.variants.end(),
      [](const ContactVariant& v) { return v.spec.model == ContactModelType::kRigidBilateral; });
  md += fmt::format(
      "A closed form explains the rigid rows. With the exact model, eq. 7 makes the task-space "
      "acceleration r_ddot = r_ddot_d + m_m^-1 (d_m e_dot + k_m e + f - f_d) + M_r^-1 f~, and the "
      "constraint fixes n^T r_ddot, so along the normal f_n = f_dm - m_m n^T M_r^-1 f~ - n^T "
      "(d_m e_dot + k_m e) - m_m n^T (r_ddot_d - r_ddot). On the surface the last two terms are "
      "second order in the tangential error, so an outward pulse F lowers the force by m_m (n^T "
      "M_r^-1 n) F, whatever d_m and k_m are. At the reference pose at t = {} s, n^T M_r^-1 n = "
      "{:.4g} 1/kg, which predicts a margin of f_dm / (m_m n^T M_r^-1 n) = {:.4g} N for m_m = {}; "
      "the bisection above found {}. This is why neither the fuzzy tuning of d_m and k_m nor "
      "the membership slopes move the rigid margin, and why it scales as 1 / m_m.\n\n",
      rd.fuzzy.disturbances.at(0).start, rd.n_Mrinv_n, rd.rigid_margin_closed_form,
      rd.fuzzy.controller.inertia,
      rigid == rd.variants.end()
          ? std::string("-")
          : margin_cell(rd, "impedance", rigid->key, "m_m", main_mm(rd, "impedance")));

  md += "## Sensitivity to the membership slopes\n\n";
  md +=
      "The paper's k_p = k_n = 1 act on s (m and m/s) and on the force errors (N) alike. Two "
      "effects keep d_m near d_med. Near the reference s is of the order of millimetres per "
      "second, where a slope of 1 leaves both sigmoids of s near 1/2; with k_p = k_n and "
      "d_med midway between d_s and d_b, the small and big weights of Rule Set 2 are then "
      "equal and d_m = d_med exactly at s = 0. And the steeper the slopes on the force errors, "
      "the more the in-band rule (rule 5, medium) dominates while f_min < f_m < f_max, so "
      "d_m moves only when the force nears a bound of the band.\n\n";
  md += kp_table(rd) + "\n";

  md += "## Sensitivity to the target inertia m_m\n\n" + mm_table(rd) + "\n";

  md += "## What would make the claims hold\n\n" + what_would_hold(rd) + "\n";
  const ContactVariant& fv = figure_variant(rd);
  const bool shipped = shipped_variant(rd.variants, rd.impedance.contact) != nullptr;
  md += fmt::format("## Metrics side by side ({}, {} pulse{})\n\n", contact_title(fv), main_dir.key,
                    shipped ? ": the shipped scenarios" : "");
  md += metrics_table(rd, fv.key) + "\n";
  md += fmt::format("## Every environment ({} pulse)\n\n", main_dir.key) + all_variants_table(rd) +
        "\n";

  md += rd.real_arms;

  if (!rd.figures.empty()) {
    md +=
        "## Figures\n\nThe command writes each figure as PNG and SVG beside `report.md`, with "
        "`figures.gp`, which redraws them from `DIR/runs/`; the released copy keeps only the "
        "PNGs.\n\n";
    for (const auto& f : rd.figures) {
      md += fmt::format("### {}\n\n![{}]({}.png)\n\n", figure_caption(f), figure_caption(f), f);
    }
  }
  return md;
}

std::string claims_text(const ReportData& rd) {
  const auto& cols = rd.claims.at(st::main_direction().key);
  std::string t = fmt::format("{:<62}", fmt::format("claim ({} pulse)", st::main_direction().key));
  for (const auto& c : cols) t += fmt::format(" {:>17}", c.variant);
  t += "\n";
  for (std::size_t i = 0; i < claim_names().size(); ++i) {
    t += fmt::format("{:<62}", claim_names()[i]);
    for (const auto& c : cols) t += fmt::format(" {:>17}", c.cells[i].holds ? "holds" : "no");
    t += "\n";
  }
  for (const char* ctrl : {"impedance", "fuzzy"}) {
    t += fmt::format("{:<62}", fmt::format("contact-retention margin, {} (N)", ctrl));
    for (const auto& v : rd.variants) {
      t += fmt::format(" {:>17}", margin_cell(rd, ctrl, v.key, "m_m", main_mm(rd, ctrl)));
    }
    t += "\n";
  }
  return t;
}

}  // namespace fuzzyforce
