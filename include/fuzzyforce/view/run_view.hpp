#pragma once
/// \file run_view.hpp
/// `fuzzyforce view RUN_DIR`: the page of one run (a folder written by `fuzzyforce run --out`):
/// the arm and workpiece animated (link frames computed here from the scenario's plant model,
/// so the page's JavaScript has no kinematics), linked plots of the run's signals decimated with
/// their extremes kept (view/decimate.hpp), the metrics and the scenario file as written.

#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <vector>

#include "fuzzyforce/scenario/scenario.hpp"

namespace fuzzyforce::view {

/// timeseries.csv as read back: the header's column names and one vector per column.
struct RunTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> values;  ///< values[c][row]
  std::size_t rows() const { return values.empty() ? 0 : values.front().size(); }
  /// The column called `name`, or nullptr.
  const std::vector<double>* column(const std::string& name) const;
};

/// Reads a timeseries.csv. Throws std::invalid_argument "PATH:LINE: expected ..., found ..." for
/// a missing header, a row of the wrong length or a field that is no number.
RunTable read_timeseries(const std::string& path);

/// One piece of a link's URDF visual geometry, in the link's frame.
struct LinkVisual {
  std::size_t frame = 0;  ///< index into ArmDrawing::frames()
  std::string type;       ///< box | cylinder | sphere
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box: x, y, z; cylinder: radius, length; sphere: radius, m
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< the visual in the link frame
};

/// The frames of an arm to draw: every link from the base to the tip (fixed links too), then the
/// tool centre point, in base coordinates. planar_2link: base, link 1, link 2 (each at its joint,
/// x along the link) and the tool at the tip; urdf: the links of the path from robot.base to
/// robot.tip, each link's own frame, with the URDF's box, cylinder and sphere visuals (meshes are
/// left out: the lines between the frames stand for them).
class ArmDrawing {
 public:
  /// Throws std::invalid_argument for a spec make_robot would refuse.
  explicit ArmDrawing(const RobotSpec& spec);
  /// The number of frames (links + the tool).
  std::size_t frame_count() const { return names_.size(); }
  const std::vector<std::string>& frame_names() const { return names_; }
  const std::vector<LinkVisual>& visuals() const { return visuals_; }
  /// The frames at joint positions q (dof() values), base coordinates; the last is the tool.
  void frames(const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& out) const;
  int dof() const { return dof_; }

 private:
  struct Step {
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< in the parent link's frame
    int q = -1;              ///< index of the joint value that moves it, -1: fixed
    bool prismatic = false;
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  };
  int dof_ = 0;
  std::vector<std::string> names_;
  std::vector<Step> steps_;  ///< steps_[i] takes frame i - 1 to frame i (steps_[0]: the base)
  std::vector<LinkVisual> visuals_;
};

/// The page's data (a JSON object, view/json.hpp) for the run in `ts` of scenario `sc`:
/// `metrics_json` is the text of metrics.json (may be empty), `scenario_text` the scenario file
/// as written (may be empty), `title` heads the page.
std::string run_view_json(const Scenario& sc, const RunTable& ts, const std::string& metrics_json,
                          const std::string& scenario_text, const std::string& title);

/// Writes the page of the run in `run_dir` (timeseries.csv, metrics.json) of scenario `sc` to
/// `out_html`. Throws std::invalid_argument (bad run folder), std::runtime_error (bundle, I/O).
void write_run_view(const Scenario& sc, const std::string& scenario_text,
                    const std::string& run_dir, const std::string& out_html,
                    const std::string& title);

/// What `run --out DIR` keeps for `view`: DIR/scenario.yaml (the file as written) and DIR/run.json
/// (its absolute path and the --set overrides).
void write_run_provenance(const std::string& run_dir, const std::string& scenario_path,
                          const std::vector<std::string>& sets);

/// `fuzzyforce view RUN_DIR --out FILE`: checks the folder (timeseries.csv, metrics.json,
/// run.json), loads the scenario as run (the original file if it is still there, else the copy),
/// builds the page in memory and only then writes it. `out_html` empty: RUN_DIR/view.html.
/// Returns the path written. Throws std::invalid_argument with one line naming the folder for a
/// missing or invalid run folder (nothing is written), ScenarioError, std::runtime_error.
std::string view_run_folder(const std::string& run_dir, const std::string& out_html);

}  // namespace fuzzyforce::view
