#pragma once
/// \file unidirectional_study.hpp
/// `fuzzyforce study unidirectional`: the measured comparison of docs/controllers.md, section
/// "unidirectional": our unidirectional controller against the paper's fuzzy controller on the
/// paper's arm, on every contact model of the arena (contact_models()), under ideal and
/// realistic digital conditions (and each imperfection alone), with no pulse (spontaneous
/// contact loss, stability) and with the outward pulse (RMS force error, contact-retention
/// margin by sim/margin.hpp). unidirectional_study() runs the grid into typed results;
/// unidirectional_study_csv() and unidirectional_study_markdown() only format them
/// (scripts/unidirectional-study.sh splices the Markdown into docs/controllers.md).

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "fuzzyforce/arena/arena.hpp"
#include "fuzzyforce/scenario/loader.hpp"

namespace fuzzyforce::arena {

struct UnidirectionalStudyOptions {
  std::string scenario = "scenarios/huang2003-fuzzy.yaml";  ///< the paper scenario (fuzzy)
  std::string candidate = "controller={type: unidirectional}";  ///< selects our controller
  std::vector<std::string> sets;  ///< key.path=value overrides for every cell
  /// tables to run: contract, ideal, spontaneous, stiffness, sensitivity (empty: all)
  std::vector<std::string> only;
  int jobs = 0;               ///< worker threads (0: all cores)
  double torque_limit = 10.0;  ///< the realistic conditions' torque limit per joint, N m
  /// called after each finished cell, from the worker threads (may be empty)
  std::function<void()> cell_done;
};

/// One changed setting of the sensitivity table (the realistic conditions with one change).
struct StudyChange {
  std::string label;
  std::vector<Override> sets;
  bool both = false;  ///< the fuzzy controller runs it too (else only ours)
};

/// One run of the grid: a table's controller x contact x condition (x change).
struct StudyCell {
  std::string table, controller, contact, condition, variant;
  std::vector<Override> sets;
  bool margin = false;  ///< also the run with the printed pulse and the margin
};

/// What a cell measures.
struct StudyResult {
  // no pulse, whole run
  long separations = 0;
  double lost_s = 0.0, rms_free = 0.0, max_fn = 0.0, min_fn = 0.0;
  /// max |f_n - f_dm| over the last 2 s and over [metrics.from, metrics.from + 2 s], N
  double max_dev_late = 0.0, max_dev_early = 0.0;
  double max_mapp = 0.0;  ///< the largest apparent mass along the normal over the run, kg
  /// with torque limits: the most normal force the joints can add at the pulse's start
  /// (t = 2 s) on top of what they apply there, N (inf without limits)
  double push_headroom = std::numeric_limits<double>::infinity();
  bool ok = true;
  std::string failure;
  // printed pulse, whole run
  double rms_pulse = 0.0, min_fn_pulse = 0.0;
  long separations_pulse = 0;
  // margin
  double margin = 0.0;
  bool opens_without = false, margin_failed = false;
  int margin_runs = 0;

  /// bounded: the run finished, no separation, and the force envelope of the last 2 s is no
  /// wider than that of the first 2 s (or 0.5 N): no growing oscillation
  bool stable() const;
};

/// The grid and, once run, its results (results[i] of cells[i]).
struct UnidirectionalStudy {
  UnidirectionalStudyOptions options;
  std::vector<Variant> contacts;           ///< contact_models()
  Variant ideal, realistic;                ///< the conditions of the contract and ideal tables
  std::vector<Variant> single_conditions;  ///< each imperfection alone (spontaneous table)
  std::vector<Variant> stiffnesses;        ///< Kelvin-Voigt 1e3 .. 1e6 N/m, 4 a decade
  std::vector<StudyChange> changes;        ///< the sensitivity table's rows
  std::vector<StudyCell> cells;
  std::vector<StudyResult> results;

  bool wanted(const std::string& table) const;
  /// the result of a cell, or nullptr when the grid has no such cell
  const StudyResult* find(const std::string& table, const std::string& controller,
                          const std::string& contact, const std::string& condition,
                          const std::string& variant) const;
};

/// The grid `options` selects, not run (results empty). Throws ScenarioError for a malformed
/// override.
UnidirectionalStudy unidirectional_study_grid(const UnidirectionalStudyOptions& options);

/// Runs one cell: the no-pulse run (overrides + disturbances[0].magnitude=0), and with
/// cell.margin the printed-pulse run and the margin. Throws ScenarioError for a bad scenario.
StudyResult run_study_cell(const std::string& scenario, const StudyCell& cell);

/// The grid, run on options.jobs workers. Throws ScenarioError for bad input.
UnidirectionalStudy unidirectional_study(const UnidirectionalStudyOptions& options);

/// study.csv: one row per cell, every metric.
std::string unidirectional_study_csv(const UnidirectionalStudy& study);

/// study.md: the tables of docs/controllers.md's section, each with its summary paragraph.
std::string unidirectional_study_markdown(const UnidirectionalStudy& study);

}  // namespace fuzzyforce::arena
