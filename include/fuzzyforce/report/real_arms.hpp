#pragma once
/// \file real_arms.hpp
/// The section "On real arms" of `fuzzyforce reproduce huang2003`: the paper's two controllers
/// (the fixed impedance of eq. 7 and the fuzzy unidirectional one) on the shipped 3-D scenarios
/// (URDF arms, 3-D workpieces) under every environment of the study, with the claims of
/// Section 4 judged as for the paper's arm, the contact-retention margins found by bisection,
/// and the rigid-contact closed form generalised to operational space,
///
///     margin = f_dm / (m_m n^T Lambda^-1 n),   Lambda^-1 = J_p M^-1 J_p^T,
///
/// (J_p the position rows of the task Jacobian, n the surface's outward normal, both at the
/// state of the run at the pulse's start) checked against the bisection on each arm. Every
/// number is computed here from runs made here.

#include <string>
#include <vector>

#include "fuzzyforce/report/reproduce.hpp"

namespace fuzzyforce {

struct RealArmsOptions {
  std::string out_dir;       ///< runs go to out_dir/runs/arms/<scenario>/, figures beside report.md
  std::string scenario_dir;  ///< folder holding the shipped scenarios
  int jobs = 0;              ///< worker threads (0: all cores)
  bool figures = true;       ///< run gnuplot
  StudyProgress progress;    ///< empty: quiet
  /// scenario file stems, in report order; each must have one outward pulse and a fuzzy
  /// controller (the impedance variant takes d_m and k_m from huang2003-impedance.yaml)
  std::vector<std::string> scenarios = {"huang2003-urdf", "panda-plane-circle",
                                        "ur5e-sphere-polish", "panda-heightfield-raster",
                                        "ur5e-mesh-contour"};
};

/// One arm, task and workpiece: a shipped scenario.
struct RealArm {
  std::string name;       ///< the scenario file's stem
  Scenario fuzzy;         ///< as shipped (fuzzy_unidirectional)
  Scenario impedance;     ///< the same with eq. 7's fixed d_m and k_m of the paper's study
  int dof = 0;
  std::string task;       ///< planar | position | pose
  std::string surface;    ///< the surface type
  /// n^T J_p M^-1 J_p^T n (1 / the apparent mass along n), 1/kg, at the state of the shipped
  /// fuzzy run at the pulse's start (its own contact), simulated
  double inv_apparent_mass = 0.0;
  /// f_dm / (m_m n^T Lambda^-1 n), N
  double closed_form_margin = 0.0;
};

/// One (arm, controller, environment) cell: the full run with the printed pulse and the margin.
struct RealArmCell {
  std::string arm;         ///< RealArm::name
  std::string controller;  ///< impedance | fuzzy
  std::string variant;     ///< ContactVariant::key
  std::string run;         ///< run folder, relative to out_dir/runs
  Metrics metrics;
  MarginResult margin;
  /// non-empty: the cell cannot be simulated (the simulator's reason, e.g. a constraint whose
  /// start is off the surface) and has no run or margin
  std::string skipped;
};

struct RealArmsData {
  std::vector<RealArm> arms;
  std::vector<ContactVariant> variants;  ///< the study's environments (huang2003_contact_variants)
  std::vector<RealArmCell> cells;
  std::vector<std::string> figures;  ///< figure base names, one per 3-D arm
  std::string out_dir;
};

/// Runs the study (2 controllers x arms x environments: one full run and one margin search each).
/// Throws ScenarioError for bad scenarios, std::runtime_error for I/O or gnuplot.
RealArmsData real_arms_study(const RealArmsOptions& options);

/// The cell of (arm, controller, variant), or nullptr.
const RealArmCell* find_cell(const RealArmsData& d, const std::string& arm,
                             const std::string& controller, const std::string& variant);

/// n^T J_p M^-1 J_p^T n at the simulator's current state (1/kg): the inverse of the arm's
/// apparent mass along the surface normal at the tool.
double inverse_apparent_mass(const class Simulator& sim);

/// The section's Markdown, from "## On real arms" to its figures.
std::string real_arms_markdown(const RealArmsData& d);

}  // namespace fuzzyforce
