#pragma once
/// \file reproduce.hpp
/// `fuzzyforce reproduce huang2003`: the paper's Section 4 under every contact model and
/// disturbance direction, the contact-retention margins, the sensitivity to the membership
/// slopes and the target inertia, the figures and report.md with the claims table. Every number
/// in the report is computed here from runs made here.

#include <string>
#include <vector>

#include "fuzzyforce/scenario/scenario.hpp"
#include "fuzzyforce/sim/margin.hpp"
#include "fuzzyforce/sim/metrics.hpp"

namespace fuzzyforce {

struct ReproduceOptions {
  std::string out_dir;       ///< where runs/, figures and report.md go
  std::string scenario_dir;  ///< folder holding huang2003-impedance.yaml and huang2003-fuzzy.yaml
  int jobs = 0;              ///< worker threads (0: all cores)
  bool figures = true;       ///< run gnuplot
};

/// One environment of the study.
struct ContactVariant {
  std::string key;    ///< short name used in folder names and tables
  std::string label;  ///< for humans
  ContactSpec spec;
};

/// The five environments of the claims table: rigid_bilateral, rigid_unilateral and
/// kelvin_voigt at k_e = 1e3, 1e4, 1e5 N/m (damping as in the shipped scenario).
std::vector<ContactVariant> huang2003_contact_variants(const ContactSpec& base);

/// Outcome of one claim under one environment.
struct ClaimCell {
  bool holds = false;
  std::string evidence;  ///< the measured numbers behind the verdict
};

/// The claims of Section 4 for one environment and one disturbance direction.
struct ClaimsColumn {
  std::string variant;
  std::vector<ClaimCell> cells;  ///< claims 1..5 in order
};

/// Verdicts from the two runs (fixed impedance, fuzzy) of one environment and direction.
/// Criteria (documented in the report): 1 impedance: a separation after the disturbance
/// (min fn after the disturbance <= 0); 2 fuzzy: no time with fn <= 0 over t >= metrics.from;
/// 3 fuzzy RMS force error and RMS position error both below the impedance controller's;
/// 4 fuzzy peak torque within 2x the impedance controller's peak, both finite; 5 the fuzzy d_m
/// range covers at least 10 % of [d_s, d_b].
ClaimsColumn judge_claims(const std::string& variant, const Metrics& impedance,
                          const Metrics& fuzzy, const FuzzySpec& fuzzy_spec);

/// Names of the five claims, as the report prints them.
const std::vector<std::string>& claim_names();

/// Runs everything and writes the report. Returns the claims table as plain text (for the
/// terminal). Throws ScenarioError for bad scenarios and std::runtime_error for I/O or a
/// missing gnuplot.
std::string reproduce_huang2003(const ReproduceOptions& options);

}  // namespace fuzzyforce
