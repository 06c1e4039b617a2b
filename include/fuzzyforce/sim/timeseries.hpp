#pragma once
/// \file timeseries.hpp
/// timeseries.csv: the columns of a run, named from the model (joints, task axes), and the
/// recorder that writes a SimSample per row (docs/outputs.md). A planar 2-link run has the
/// contract columns t,q1,q2,dq1,dq2,x,y,xd,yd,fn,fx,fy,tau1,tau2,dm,km,s,contact, then the
/// controller's rule strengths, then the diagnostics delta,fm_meas,fdx,fdy,ex,ey,damped,saturated.
/// A spatial task (position or pose) has x,y,z for every position axis, the moment at the
/// force sensor tx,ty,tz after fx,fy,fz, and the surface normal nx,ny,nz and the orientation
/// error rot_err (rad, 0 unless a pose) at the end. A supervised run (scenario key phases) has
/// one column more at the very end, phase (the Phase number of sim/supervisor.hpp).

#include <string>
#include <vector>

#include "fuzzyforce/io/recorder.hpp"
#include "fuzzyforce/sim/simulator.hpp"

namespace fuzzyforce {

/// Name of task axis i (x, y, z; then rx, ry, rz for an orientation).
std::string task_axis_name(int i);

/// The columns of timeseries.csv for `dof` joints, a task of `task_dim` rows (2 planar, 3
/// position, 6 pose; others throw std::invalid_argument) and the controller's rule strengths.
/// `phase`: the supervisor's phase column at the end.
std::vector<std::string> timeseries_columns(int dof, int task_dim,
                                            const std::vector<std::string>& strength_names,
                                            bool phase = false);

/// One row of timeseries.csv for `s` into `row` (timeseries_columns(...).size() values, in
/// that order), `n_strengths` rule strengths; `spatial` for a task of 3 or 6 rows. The flag
/// columns (contact, damped, saturated) are 0 or 1. noexcept, no heap.
void timeseries_row(const SimSample& s, std::size_t n_strengths, bool spatial,
                    double* row, bool phase = false) noexcept;

/// The rows of timeseries.csv kept in memory instead of (or besides) the file: the same columns
/// and the same doubles the file holds (its numbers read back to them exactly).
struct TimeseriesTable {
  std::vector<std::string> columns;
  std::vector<double> values;  ///< row-major, columns.size() per row
  std::size_t rows() const noexcept { return columns.empty() ? 0 : values.size() / columns.size(); }
};

/// Records SimSamples as rows of timeseries.csv; push() is noexcept and allocation-free.
class TimeseriesRecorder {
 public:
  /// Throws std::runtime_error when the file cannot be created.
  TimeseriesRecorder(std::string path, int dof, int task_dim,
                     std::vector<std::string> strength_names, std::size_t capacity,
                     bool phase = false);
  /// Buffer one row; false when the buffer is full (flush() and push again).
  bool push(const SimSample& s) noexcept;
  bool full() const noexcept { return out_.full(); }
  void flush() { out_.flush(); }
  void close() { out_.close(); }
  const std::vector<std::string>& columns() const noexcept { return out_.columns(); }

 private:
  std::size_t n_strengths_;
  bool spatial_;
  bool phase_;
  Recorder out_;
  std::vector<double> row_;
};

}  // namespace fuzzyforce
