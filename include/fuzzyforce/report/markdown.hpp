#pragma once
/// \file markdown.hpp
/// report.md and the terminal claims table of `fuzzyforce reproduce huang2003`, written only
/// from the runs' results (no number is typed in), and the results they are written from
/// (ReportData). The renderers only format: every number they print is computed by
/// reproduce_huang2003 (reproduce.cpp) or claims_outlook (claims_outlook.cpp) into ReportData.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "fuzzyforce/report/reproduce.hpp"

namespace fuzzyforce {

/// A 1/m_m check on a Kelvin-Voigt contact in which the printed pulse did not open the contact
/// under the fixed impedance, with the runs that explain why (compliant_normal_mode).
struct CompliantCheck {
  std::string variant;  ///< ContactVariant::key
  std::string run;      ///< the impedance check run (a key of ReportData::metrics)
  double m_m = 0.0;
  MarginResult margin;  ///< bisection at that m_m, impedance, main direction
  /// the printed pulse held for the mode's peak time instead of its printed duration (empty when
  /// the mode is overdamped and has no peak)
  std::string long_run;
  double long_duration = 0.0;  ///< s
  /// the contact's normal mode (compliant_normal_mode) at m_m, and at each m_m of the impedance
  /// inertia grid (huang2003::inertia_grid of the shipped m_m, which it starts with)
  CompliantNormalMode mode;
  std::vector<std::pair<double, CompliantNormalMode>> grid_modes;
  /// the margin the 1/m_m scaling predicts at m_m from the shipped m_m's, N
  double predicted_margin = 0.0;
  /// the smallest f_n the mode at m_m gives under the printed pulse, f_n at rest - pulse x peak
  /// drop, N
  double predicted_min_force = 0.0;
};

/// One environment of claim 1's outlook: the impedance margin at the shipped m_m and the m_m that
/// would bring it down to the printed pulse if margin x m_m stayed constant (the rigid closed
/// form).
struct InertiaNeeded {
  std::string variant;  ///< ContactVariant::key
  double margin = 0.0;  ///< N, at the shipped m_m
  std::vector<double> products;  ///< margin x m_m over the inertia grid (bracketed, finite), N kg
  double m_m = 0.0;              ///< shipped m_m x margin / pulse
};

/// A fuzzy run of the slope study whose d_m covers at least 10 % of [d_s, d_b] (claim 5).
struct AdaptingCase {
  std::string variant;  ///< ContactVariant::key
  std::string slopes;   ///< the k_p = k_n label of the slope study
  double dm_min = 0.0, dm_max = 0.0;
};

/// "What would make the claims hold": which change (if any) gives each printed claim, from the
/// margin studies and the slope runs (claims_outlook).
struct ClaimsOutlook {
  double pulse = 0.0;             ///< the printed pulse, N
  double m_m = 0.0;               ///< the shipped impedance m_m
  std::vector<double> inertia_grid;  ///< the impedance m_m grid
  bool any_below = false;  ///< the impedance margin is below the pulse in some environment
  std::vector<InertiaNeeded> needed;
  /// fuzzy / impedance margin over every tested setting; ratio_hi = 0: none could be formed
  double ratio_lo = 0.0, ratio_hi = 0.0;
  std::vector<AdaptingCase> adapting;
};

struct ReportData {
  Scenario impedance;  ///< the shipped huang2003-impedance scenario
  Scenario fuzzy;      ///< the shipped huang2003-fuzzy scenario
  std::vector<ContactVariant> variants;
  std::map<std::string, std::vector<ClaimsColumn>> claims;  ///< by direction key
  std::map<std::string, Metrics> metrics;                   ///< by run folder name
  /// by "controller|variant|study|value", study m_m (value m_m) or k_p (value k_p = k_n)
  std::map<std::string, MarginResult> margins;
  std::vector<std::string> figures;  ///< figure base names, in report order
  std::string out_dir;
  /// rigid contact, exact model: during an outward pulse F the normal force is
  /// f_dm - m_m (n^T M_r^-1 n) F to first order, so the margin is f_dm / (m_m n^T M_r^-1 n);
  /// evaluated at the reference pose at the pulse start
  double n_Mrinv_n = 0.0;
  double rigid_margin_closed_form = 0.0;
  /// largest |G_i(q)| over the reference path of the run (inverse kinematics), N m
  double max_gravity_torque_Nm = 0.0;
  /// runs at the m_m predicted to open the contact at the printed pulse: (run name, m_m)
  std::vector<std::pair<std::string, double>> mm_checks;
  std::vector<CompliantCheck> compliant_checks;
  /// the section "On real arms" (report/real_arms.hpp), Markdown; empty when not run
  std::string real_arms;
  /// where the impedance scenario's reference starts (reference_start)
  ReferenceStart reference_start;
  ClaimsOutlook outlook;  ///< claims_outlook of the rest
};

/// The outlook of the claims from rd's margins and runs (everything but rd.outlook).
ClaimsOutlook claims_outlook(const ReportData& rd);

/// The environment of the figures and of the side-by-side metrics: the shipped scenarios' own
/// contact when it is one of rd.variants, else the first variant.
const ContactVariant& figure_variant(const ReportData& rd);

std::string report_markdown(const ReportData& rd);
std::string claims_text(const ReportData& rd);
/// "12.3", "> 4096", "0 (opens without disturbance)"
std::string format_margin(const MarginResult& r);

}  // namespace fuzzyforce
