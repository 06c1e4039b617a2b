#pragma once
/// \file markdown.hpp
/// report.md and the terminal claims table of `fuzzyforce reproduce huang2003`, written only
/// from the runs' results (no number is typed in).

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
};

/// The environment of the figures and of the side-by-side metrics: the shipped scenarios' own
/// contact when it is one of rd.variants, else the first variant.
const ContactVariant& figure_variant(const ReportData& rd);

std::string report_markdown(const ReportData& rd);
std::string claims_text(const ReportData& rd);
/// "12.3", "> 4096", "0 (opens without disturbance)"
std::string format_margin(const MarginResult& r);

}  // namespace fuzzyforce
