#include "fuzzyforce/report/markdown.hpp"

#include <fmt/format.h>

#include <fmt/ranges.h>

#include <cmath>
#include <limits>

#include "fuzzyforce/contact/contact_model.hpp"
#include "fuzzyforce/report/figures.hpp"

namespace fuzzyforce {

namespace {

std::string margin_key(const std::string& ctrl, const std::string& variant,
                       const std::string& study, double value) {
  return fmt::format("{}|{}|{}|{}", ctrl, variant, study, value);
}

const MarginResult* find_margin(const ReportData& rd, const std::string& ctrl,
                                const std::string& variant, const std::string& study,
                                double value) {
  const auto it = rd.margins.find(margin_key(ctrl, variant, study, value));
  return it == rd.margins.end() ? nullptr : &it->second;
}

std::string margin_cell(const ReportData& rd, const std::string& ctrl, const std::string& variant,
                        const std::string& study, double value) {
  const MarginResult* r = find_margin(rd, ctrl, variant, study, value);
  return r ? format_margin(*r) : "-";
}

std::string verdict(bool holds) { return holds ? "**holds**" : "**does not hold**"; }

const Metrics& metrics_of(const ReportData& rd, const std::string& run) {
  static const Metrics empty;
  const auto it = rd.metrics.find(run);
  return it == rd.metrics.end() ? empty : it->second;
}

std::string setup_table(const ReportData& rd) {
  const Scenario& s = rd.impedance;
  const Scenario& f = rd.fuzzy;
  const auto& d = s.disturbances.empty() ? DisturbanceSpec{} : s.disturbances[0];
  std::string t =
      "| quantity | paper (Section 4) | here | why |\n|---|---|---|---|\n";
  t += fmt::format("| link lengths l_i | 0.6 m | {} m, {} m | printed |\n", s.robot.link_lengths[0],
                   s.robot.link_lengths[1]);
  t += fmt::format("| link masses m_i | 0.1 kg | {} kg, {} kg | printed |\n", s.robot.masses[0],
                   s.robot.masses[1]);
  t += fmt::format("| centre of mass | middle of each link | {} m, {} m from the joint | printed |\n",
                   s.robot.com[0], s.robot.com[1]);
  t += fmt::format(
      "| link inertia I_i | 0.3 kg m^2 (reference point not stated) | {} kg m^2 about each "
      "centre of mass | the usual convention, and the one MuJoCo and KDL use in our cross-checks "
      "|\n",
      s.robot.inertias[0]);
  t += fmt::format(
      "| gravity | not stated | ({}, {}) m/s^2 | a vertical plane is the harder case; with 0.1 kg "
      "links gravity torques stay near 0.1 N m, and eq. 7 cancels them exactly |\n",
      s.robot.gravity[0], s.robot.gravity[1]);
  t += fmt::format(
      "| surface | (x - 0.8)^2 + (y + 0.4)^2 = 0.09 | circle, centre ({}, {}), radius {} m, solid "
      "inside | printed; the workpiece is the disc, the tool presses on it from outside |\n",
      s.surface.center[0], s.surface.center[1], s.surface.radius);
  t += fmt::format(
      "| reference | x_d = 0.8 - 0.3 sin t, y_d = -0.4 + 0.3 cos t (eq. 21-22) | circle, w = {} "
      "rad/s | printed |\n",
      s.trajectory.angular_velocity);
  t += fmt::format("| forces f_dm, f_max, f_min | 10, 12, 1 N | {}, {}, {} N | printed |\n",
                   s.force.desired, s.force.max, s.force.min);
  t += fmt::format(
      "| disturbance | 2 N at t = 2 s for 0.06 s | {} N at t = {} s for {} s | printed |\n",
      d.magnitude, d.start, d.duration);
  t += "| disturbance direction | not stated | outward normal (main), also inward normal and "
       "tangent | the outward normal pulls the tool off the surface: the direction the claims "
       "are about |\n";
  t += fmt::format(
      "| fixed impedance | m_m = 1.2, d_m = 15, k_m = 60 | m_m = {}, d_m = {}, k_m = {} | "
      "printed |\n",
      s.controller.inertia, s.controller.damping, s.controller.stiffness);
  const auto& z = f.controller.fuzzy;
  t += fmt::format(
      "| fuzzy controller | m_m = 1.2, d_s = 5, d_med = 15, d_b = 25, lambda = 5, k_p = k_n = 1 | "
      "m_m = {}, d_s = {}, d_med = {}, d_b = {}, lambda = {}, k_p = {}, k_n = {} | printed; Rule "
      "Set 2 with eq. 20, k_m = lambda d_m (eq. 19) |\n",
      f.controller.inertia, z.d_small, z.d_medium, z.d_big, z.lambda, z.k_p, z.k_n);
  t += "| gaussian widths k_s, k_med, k_b | not stated | 1 | a centre-average defuzzifier does not "
       "depend on them |\n";
  t += "| environment | not stated | rigid bilateral, rigid unilateral (e = 0), Kelvin-Voigt "
       "1e3, 1e4, 1e5 N/m | the paper's \"negative force along the normal\" is a bilateral "
       "notion; a real workpiece is unilateral and compliant: all are run |\n";
  t += fmt::format(
      "| Kelvin-Voigt damping | not stated | {} N s/m | no dissipation in the workpiece: the "
      "controller alone must damp the contact |\n",
      s.contact.damping);
  t += "| initial state | not stated | at rest at x_d(0) = (0.8, -0.1) m, elbow q2 > 0 | the "
       "reference starts on the surface; the force builds up from 0 |\n";
  t += fmt::format(
      "| integration | not stated | {} at dt = {} s, continuous control | RK4 resolves the "
      "stiffest contact (1e5 N/m) with margin |\n",
      s.simulation.integrator == IntegratorType::kRk4 ? "RK4" : "semi-implicit Euler",
      s.simulation.dt);
  t += fmt::format(
      "| metrics window | - | t >= {} s | excludes the start-up transient in which the force "
      "rises from 0 |\n",
      s.metrics.from);
  return t;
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
  const auto& cols = rd.claims.at("outward");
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

std::string metrics_table(const ReportData& rd) {
  const Metrics& mi = metrics_of(rd, "impedance_kv1e4_outward");
  const Metrics& mf = metrics_of(rd, "fuzzy_kv1e4_outward");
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
  std::string t =
      "| environment | controller | min fn after 2 s (N) | contact lost (s) | separations | RMS "
      "force error (N) | RMS position error (mm) | peak torque (N m) | d_m range (N s/m) |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& v : rd.variants) {
    for (const char* c : {"impedance", "fuzzy"}) {
      const Metrics& m = metrics_of(rd, fmt::format("{}_{}_outward", c, v.key));
      t += fmt::format("| {} | {} | {:.4g} | {:.4g} | {} | {:.4g} | {:.4g} | {:.4g} | {:.4g} - {:.4g} "
                       "|\n",
                       v.key, c, m.min_normal_force_after_disturbance_N, m.contact_lost_s,
                       m.separations, m.rms_force_error_N, 1e3 * m.rms_position_error_m,
                       m.max_abs_torque_Nm, m.dm_min, m.dm_max);
    }
  }
  return t;
}

std::string margins_table(const ReportData& rd) {
  std::string t = "| environment | fixed impedance (N) | fuzzy (N) | fuzzy / impedance |\n"
                  "|---|---|---|---|\n";
  for (const auto& v : rd.variants) {
    const MarginResult* a = find_margin(rd, "impedance", v.key, "m_m", 1.2);
    const MarginResult* b = find_margin(rd, "fuzzy", v.key, "m_m", 1.2);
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
  std::string t = "| environment | k_p = k_n | d_m range over the run (N s/m) | margin (N) |\n"
                  "|---|---|---|---|\n";
  for (const auto& v : rd.variants) {
    for (double k : {1.0, 10.0, 100.0}) {
      const std::string run = k == 1.0 ? fmt::format("fuzzy_{}_outward", v.key)
                                       : fmt::format("fuzzy_kp{}_{}_outward", k, v.key);
      const Metrics& m = metrics_of(rd, run);
      const std::string margin = k == 1.0 ? margin_cell(rd, "fuzzy", v.key, "m_m", 1.2)
                                          : margin_cell(rd, "fuzzy", v.key, "k_p", k);
      t += fmt::format("| {} | {} | {:.5g} - {:.5g} | {} |\n", v.key, k, m.dm_min, m.dm_max,
                       margin);
    }
  }
  return t;
}

std::string mm_table(const ReportData& rd) {
  std::string t = "| environment | m_m | fixed impedance margin (N) | fuzzy margin (N) |\n"
                  "|---|---|---|---|\n";
  for (const auto& v : rd.variants) {
    for (double mm : {1.2, 0.6, 0.3}) {
      t += fmt::format("| {} | {} | {} | {} |\n", v.key, mm,
                       margin_cell(rd, "impedance", v.key, "m_m", mm),
                       margin_cell(rd, "fuzzy", v.key, "m_m", mm));
    }
  }
  return t;
}

// generated from the margin studies: which change (if any) gives each printed claim
std::string what_would_hold(const ReportData& rd) {
  std::string out;
  const double pulse = rd.fuzzy.disturbances.at(0).magnitude;
  const double mm0 = rd.impedance.controller.inertia;
  // claim 1: the impedance margin at the printed m_m against the printed pulse
  out += fmt::format("- Claim 1 needs the fixed impedance margin below the printed {} N pulse. ",
                     pulse);
  std::vector<std::string> needed;
  bool any_below = false;
  for (const auto& v : rd.variants) {
    const MarginResult* r = find_margin(rd, "impedance", v.key, "m_m", mm0);
    if (!r || !r->bracketed || r->opens_without_disturbance) continue;
    if (r->margin <= pulse) any_below = true;
    // margin x m_m is close to constant over the m_m study; report the m_m that brings the
    // margin down to the pulse under that scaling, with the measured products as evidence
    std::vector<std::string> products;
    for (double mm : {1.2, 0.6, 0.3}) {
      const MarginResult* q = find_margin(rd, "impedance", v.key, "m_m", mm);
      if (q && q->bracketed && std::isfinite(q->margin)) {
        products.push_back(fmt::format("{:.3g}", q->margin * mm));
      }
    }
    needed.push_back(fmt::format("{}: margin {:.4g} N, margin x m_m = {} N kg over m_m = 1.2, "
                                 "0.6, 0.3, so m_m >= {:.3g}",
                                 v.key, r->margin, fmt::join(products, ", "),
                                 mm0 * r->margin / pulse));
  }
  out += any_below ? "It is below the pulse in at least one environment.\n"
                   : fmt::format("With m_m = {} it is above the pulse in every environment, so "
                                 "the contact cannot open. The margin scales as 1 / m_m; a "
                                 "target inertia large enough would open it at {} N:\n",
                                 mm0, pulse);
  for (const auto& n : needed) out += "  - " + n + "\n";
  if (!rd.mm_checks.empty()) {
    out += "  Checked with real runs at 1.1 x that m_m, printed pulse along the outward normal:\n\n"
           "  | run | m_m | min fn after the pulse (N) | contact lost (s) | separations |\n"
           "  |---|---|---|---|---|\n";
    for (const auto& [name, mm] : rd.mm_checks) {
      const Metrics& m = metrics_of(rd, name);
      out += fmt::format("  | {} | {:.3g} | {:.4g} | {:.4g} | {} |\n", name, mm,
                         m.min_normal_force_after_disturbance_N, m.contact_lost_s, m.separations);
    }
    out += "\n";
  }
  // claims 1 and 2 together: the fuzzy margin must exceed the impedance one
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (const auto& v : rd.variants) {
    for (double mm : {1.2, 0.6, 0.3}) {
      const MarginResult* a = find_margin(rd, "impedance", v.key, "m_m", mm);
      const MarginResult* b = find_margin(rd, "fuzzy", v.key, "m_m", mm);
      if (a && b && a->bracketed && b->bracketed && a->margin > 0 && std::isfinite(a->margin) &&
          std::isfinite(b->margin)) {
        lo = std::min(lo, b->margin / a->margin);
        hi = std::max(hi, b->margin / a->margin);
      }
    }
    for (double k : {10.0, 100.0}) {
      const MarginResult* a = find_margin(rd, "impedance", v.key, "m_m", 1.2);
      const MarginResult* b = find_margin(rd, "fuzzy", v.key, "k_p", k);
      if (a && b && a->bracketed && b->bracketed && a->margin > 0 && std::isfinite(a->margin) &&
          std::isfinite(b->margin)) {
        lo = std::min(lo, b->margin / a->margin);
        hi = std::max(hi, b->margin / a->margin);
      }
    }
  }
  if (hi > 0.0) {
    out += fmt::format(
        "- Claims 1 and 2 together need a setting in which the pulse opens the contact under the "
        "fixed impedance and not under the fuzzy controller, i.e. a fuzzy margin above the "
        "impedance margin. Over every tested setting (five environments; m_m = 1.2, 0.6, 0.3; "
        "k_p = k_n = 1, 10, 100) the ratio fuzzy / impedance margin lies in [{:.3f}, {:.3f}]{}.\n",
        lo, hi,
        hi < 1.05 ? ": no tested change separates the two controllers, because d_m and k_m "
                    "hardly enter the force response to a short pulse (see the closed form above)"
                  : "");
  }
  // claim 5: where d_m covers at least 10 % of [d_s, d_b]
  const auto& z = rd.fuzzy.controller.fuzzy;
  std::vector<std::string> adapts;
  for (const auto& v : rd.variants) {
    for (double k : {1.0, 10.0, 100.0}) {
      const std::string run = k == 1.0 ? fmt::format("fuzzy_{}_outward", v.key)
                                       : fmt::format("fuzzy_kp{}_{}_outward", k, v.key);
      const Metrics& m = metrics_of(rd, run);
      if (m.dm_max - m.dm_min >= 0.1 * (z.d_big - z.d_small)) {
        adapts.push_back(fmt::format("{} with k_p = k_n = {} (d_m {:.4g} - {:.4g})", v.key, k,
                                     m.dm_min, m.dm_max));
      }
    }
  }
  out += "- Claim 5 (d_m visibly adapts) holds in: " +
         (adapts.empty() ? std::string("no tested setting") : fmt::format("{}", fmt::join(adapts, "; "))) +
         ".\n";
  return out;
}

}  // namespace

std::string format_margin(const MarginResult& r) {
  if (r.opens_without_disturbance) return "0 (opens without disturbance)";
  if (!r.bracketed) return fmt::format("> {:.4g}", r.low);
  return fmt::format("{:.4g}{}", r.margin, r.failed ? " (a trial run failed)" : "");
}

std::string report_markdown(const ReportData& rd) {
  std::string md;
  md += "# Reproduction of Huang, Ge and Lee (2003), Section 4\n\n";
  md += "Generated by `fuzzyforce reproduce huang2003`. Every number on this page comes from "
        "the runs that command made (their `timeseries.csv` and `metrics.json` are in `runs/`); "
        "nothing is typed in. The paper's figures are not available as data, only its text "
        "claims, so each claim is judged against the criterion stated below it.\n\n";
  md += "## Set-up\n\n" + setup_table(rd) + "\n";

  md += "## Claims of Section 4 (disturbance along the outward normal)\n\n";
  md += claims_table(rd, "outward") + "\n";
  md += "Criteria: (1) the fixed impedance controller's normal force reaches 0 or below after the "
        "disturbance starts; (2) the fuzzy controller's normal force stays above 0 over the whole "
        "metrics window; (3) both RMS errors (normal force against f_dm, position against r_d) "
        "are smaller under the fuzzy controller; (4) the fuzzy controller's peak torque is "
        "finite and within twice the fixed impedance controller's; (5) the fuzzy d_m covers at "
        "least 10 % of the interval [d_s, d_b] over the run.\n\n";
  md += "### Summary\n\n" + summary_sentences(rd) + "\n";
  md += "## The same claims with the disturbance along the inward normal\n\n" +
        claims_table(rd, "inward") + "\n";
  md += "## The same claims with the disturbance along the tangent\n\n" +
        claims_table(rd, "tangent") + "\n";

  const MarginOptions mo{};
  md += "## Contact-retention margin\n\n";
  md += fmt::format(
      "The smallest magnitude of the same {} s pulse at t = {} s, along the outward normal, that "
      "makes the contact open (a separation: the normal force drops to 0 or below after t = {} "
      "s), found by doubling from {} N and bisection to {} %. Each trial run ends {} s after the "
      "pulse ends. This is the single number that says which controller keeps contact better.\n\n",
      rd.fuzzy.disturbances.at(0).duration, rd.fuzzy.disturbances.at(0).start,
      rd.fuzzy.metrics.from, mo.first_guess, 100.0 * mo.rel_tol, mo.settle);
  md += margins_table(rd) + "\n";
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
      rd.fuzzy.controller.inertia, margin_cell(rd, "impedance", "rigid_bilateral", "m_m", 1.2));

  md += "## Sensitivity to the membership slopes\n\n";
  md += "The paper's k_p = k_n = 1 act on s (m and m/s) and on the force errors (N) alike. Two "
        "effects keep d_m near d_med. Near the reference s is of the order of millimetres per "
        "second, where a slope of 1 leaves both sigmoids of s near 1/2; with k_p = k_n and "
        "d_med midway between d_s and d_b, the small and big weights of Rule Set 2 are then "
        "equal and d_m = d_med exactly at s = 0. And the steeper the slopes on the force errors, "
        "the more the in-band rule (rule 5, medium) dominates while f_min < f_m < f_max, so "
        "d_m moves only when the force nears a bound of the band.\n\n";
  md += kp_table(rd) + "\n";

  md += "## Sensitivity to the target inertia m_m\n\n" + mm_table(rd) + "\n";

  md += "## What would make the claims hold\n\n" + what_would_hold(rd) + "\n";
  md += "## Metrics side by side (Kelvin-Voigt 1e4 N/m, outward pulse: the shipped scenarios)\n\n";
  md += metrics_table(rd) + "\n";
  md += "## Every environment (outward pulse)\n\n" + all_variants_table(rd) + "\n";

  if (!rd.figures.empty()) {
    md += "## Figures\n\nEach figure is also in SVG beside the PNG; `figures.gp` redraws them.\n\n";
    for (const auto& f : rd.figures) {
      md += fmt::format("### {}\n\n![{}]({}.png)\n\n", figure_caption(f), figure_caption(f), f);
    }
  }
  return md;
}

std::string claims_text(const ReportData& rd) {
  const auto& cols = rd.claims.at("outward");
  std::string t = fmt::format("{:<62}", "claim (outward pulse)");
  for (const auto& c : cols) t += fmt::format(" {:>17}", c.variant);
  t += "\n";
  for (std::size_t i = 0; i < claim_names().size(); ++i) {
    t += fmt::format("{:<62}", claim_names()[i]);
    for (const auto& c : cols) t += fmt::format(" {:>17}", c.cells[i].holds ? "holds" : "no");
    t += "\n";
  }
  t += fmt::format("{:<62}", "contact-retention margin, impedance (N)");
  for (const auto& v : rd.variants) t += fmt::format(" {:>17}", margin_cell(rd, "impedance", v.key, "m_m", 1.2));
  t += "\n";
  t += fmt::format("{:<62}", "contact-retention margin, fuzzy (N)");
  for (const auto& v : rd.variants) t += fmt::format(" {:>17}", margin_cell(rd, "fuzzy", v.key, "m_m", 1.2));
  t += "\n";
  return t;
}

}  // namespace fuzzyforce
