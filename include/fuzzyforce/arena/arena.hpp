#pragma once
/// \file arena.hpp
/// `fuzzyforce arena`: every controller type side by side on the same task under the same
/// imperfections (docs/arena/README.md). A cell is one controller x contact model x condition on
/// one arm; its metrics come from four kinds of runs of the arm's scenario: the margin
/// (sim/margin.hpp, the reproduction's bisection), the run with the printed pulse, the run with
/// no pulse (spontaneous loss, force error, stability) and an approach from 5 mm off the surface
/// at 0.1 m/s (first-contact overshoot). Cells are rows of the sweep engine (sweep/runner.hpp,
/// run_rows): computed on its workers, appended to DIR/cells/results.csv, resumable.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "fuzzyforce/arena/signals.hpp"
#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/metrics.hpp"

namespace fuzzyforce {
class Simulator;
}  // namespace fuzzyforce

namespace fuzzyforce::arena {

/// One entry of the arena: a controller type with a set of gains.
struct ArenaController {
  std::string key;         ///< unique: the type, or TYPE@paper / TYPE@defaults
  std::string type;        ///< controller.type
  std::string gains;       ///< tuned | paper | defaults (no tuned file found)
  std::string controller;  ///< the `controller=` override text
};

/// A named set of overrides (a contact model, a condition, an arm's scenario).
struct Variant {
  std::string key;
  std::string label;
  std::vector<Override> sets;
};

/// The contact models of issue 14: rigid unilateral (a plastic impact), Kelvin-Voigt 1e3, 1e4,
/// 1e5, 1e6 N/m (undamped, as the shipped scenario) and Hunt-Crossley 1e5 N/m^1.5.
std::vector<Variant> contact_models();

/// ideal (continuous control, exact sensing) and realistic digital: 1 kHz control with a
/// zero-order hold, 1 ms force delay, 0.5 N force noise, 100 Hz force low-pass, torque limits
/// (20 N m per joint on the paper's arm, the Panda's rated 87/12 N m on the Panda) and model
/// error (+10 % link masses and inertias on the paper's arm; an unmodelled 0.3 kg payload on the
/// Panda, whose URDF links cannot be scaled).
std::vector<Variant> conditions(bool planar);

/// Which cells to run.
struct ArenaOptions {
  std::string out_dir = "out/arena";
  std::string scenario_dir = "scenarios";   ///< huang2003-fuzzy.yaml, panda-plane-circle.yaml
  std::string tuned_dir = "docs/arena/tuned";  ///< TYPE.yaml fragments of `fuzzyforce tune`
  int jobs = 0;
  bool quick = false;  ///< the reduced grid (docs/arena/README.md)
  bool panda = true;   ///< the Panda cells (not in --quick)
  bool progress = true;
};

/// One cell to run.
struct CellDef {
  std::string arm, controller, type, gains, contact, condition;
  std::string scenario;             ///< the arm's scenario file
  std::vector<Override> overrides;  ///< contact, condition, controller
};

/// The arena's entries: each type of arena_controller_types() with its tuned gains (from
/// tuned_dir/TYPE.yaml), then the references: the paper's impedance and fuzzy controllers at the
/// printed gains and `unidirectional` at its defaults (the configuration docs/controllers.md's
/// claims are made for). A type whose file is missing (or every type, for an empty tuned_dir)
/// runs at its defaults as TYPE@defaults, never under the tuned label, and one line per such
/// type is added to `warnings` (when not null); a reference of the same key stands for it.
/// Throws ScenarioError for a tuned file that exists but cannot be read.
std::vector<ArenaController> arena_controllers(const std::string& tuned_dir,
                                               std::vector<std::string>* warnings = nullptr);

/// Every cell of the grid `options` selects, in row order; `warnings` as arena_controllers'.
std::vector<CellDef> arena_cells(const ArenaOptions& options,
                                 std::vector<std::string>* warnings = nullptr);

/// The pulse's start times at which a cell's margin is searched (s): the printed pulse's, then
/// two more poses along the path.
inline constexpr double kPulsePoses[] = {2.0, 4.2, 5.5};

/// What a cell measures (docs/arena/README.md defines each).
struct CellResult {
  // margin (sim/margin.hpp, default MarginOptions)
  double margin_N = 0.0;             ///< 0 when the contact opens with no pulse
  bool opens_without_pulse = false;
  bool margin_bracketed = true;      ///< false: no opening up to 4096 N (margin_N = inf)
  int margin_runs = 0;
  /// the margin with the pulse moved to the other poses of kPulsePoses (t = 4.2 s, 5.5 s: the
  /// arm elsewhere on its path, another apparent mass), and the smallest of the three
  double margin_t4_2_N = 0.0;
  double margin_t5_5_N = 0.0;
  double margin_min_N = 0.0;
  // no pulse, the whole run, metrics from metrics.from
  long separations = 0;
  double contact_lost_s = 0.0;
  double rms_force_error_N = 0.0;
  double peak_force_N = 0.0;
  double peak_over_fmax_N = 0.0;     ///< max(0, peak - f_max)
  double over_max_s = 0.0;
  Stability stability;
  /// chatter over the no-pulse run's last second (Metrics::limit_cycle, sim/limit_cycle.hpp)
  bool limit_cycle = false;
  double limit_cycle_amplitude_N = 0.0;
  double limit_cycle_period_s = 0.0;
  // the printed pulse
  long pulse_separations = 0;
  double pulse_contact_lost_s = 0.0;
  double pulse_rms_force_error_N = 0.0;
  // approach from 5 mm at 0.1 m/s
  Overshoot approach;
  bool ok = true;
  std::string failure;  ///< the first failed run's message
};

/// Approach start: the arm's scenario with the tool `gap` off the surface along the outward
/// normal at the reference's start point, moving toward it at `speed` (and along the reference's
/// tangential velocity), no pulse, `duration` long. Throws ScenarioError when the offset start
/// cannot be reached.
Scenario approach_scenario(const Scenario& sc, double gap = 5e-3, double speed = 0.1,
                           double duration = 1.5);

/// A run stepped by the caller's loop rather than run_scenario, for what a cell measures beyond
/// the metrics: `each_step` sees the simulator after every step (its sample, plant and step).
struct SteppedRun {
  Metrics metrics;  ///< from metrics.from to the end (or the fault)
  bool ok = true;   ///< no fault
  std::string failure;  ///< the simulator's reason when !ok
};
/// Steps `scenario` as given (the no-pulse run of the arena and of the unidirectional study:
/// the caller zeroes the pulse) to its end or its first fault.
SteppedRun stepped_run(const Scenario& scenario,
                       const std::function<void(const Simulator&)>& each_step);

/// Runs one cell's four kinds of runs. `trace_path` non-empty: the approach's f_n(t) is written
/// there (t - t_contact, f_n; every 1 ms). Never throws for a failed run (ok = false).
CellResult run_cell(const CellDef& cell, const std::string& trace_path = {});

/// The columns of arena.csv after index (header order).
const std::vector<std::string>& cell_columns();

/// What run_arena tells its caller.
struct ArenaRun {
  std::string table;     ///< the ranking tables, for a terminal
  std::string summary;   ///< one line: cells computed, resumed and failed, the time, the folder
  std::vector<std::string> warnings;  ///< entries that fell back to their defaults
};

/// Runs the arena, writes DIR/arena.csv, arena.json, arena.md and the figures. Throws
/// std::invalid_argument / ScenarioError for bad input, std::runtime_error for I/O or gnuplot.
ArenaRun run_arena(const ArenaOptions& options);

/// Builds arena.md from the rows of an arena.csv (header + rows): the report is a function of
/// the numbers only. `wall_s` < 0: not stated.
std::string arena_markdown(const std::vector<std::vector<std::string>>& rows,
                           const std::vector<std::string>& header, bool quick, double wall_s);

}  // namespace fuzzyforce::arena
