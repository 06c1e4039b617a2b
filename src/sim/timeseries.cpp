#include "fuzzyforce/sim/timeseries.hpp"

#include <algorithm>
#include <stdexcept>

namespace fuzzyforce {

namespace {

// columns with a name per joint or per task axis
void add_joints(std::vector<std::string>& cols, const char* prefix, int dof) {
  for (int i = 1; i <= dof; ++i) cols.push_back(prefix + std::to_string(i));
}
void add_axes(std::vector<std::string>& cols, const char* prefix, const char* suffix, int dim) {
  for (int i = 0; i < dim; ++i) cols.push_back(prefix + task_axis_name(i) + suffix);
}

}  // namespace

std::string task_axis_name(int i) {
  static const char* const kNames[] = {"x", "y", "z", "rx", "ry", "rz"};
  return i >= 0 && i < 6 ? kNames[i] : "a" + std::to_string(i + 1);
}

std::vector<std::string> timeseries_columns(int dof, int task_dim,
                                            const std::vector<std::string>& strength_names,
                                            bool phase) {
  if (task_dim != 2 && task_dim != 3 && task_dim != 6) {
    throw std::invalid_argument("timeseries: expected a task of 2, 3 or 6 rows, got " +
                                std::to_string(task_dim));
  }
  // a pose's angular rows have no reference position: the axes are the position rows
  const int p = task_dim == 6 ? 3 : task_dim;
  const bool spatial = p == 3;
  std::vector<std::string> c{"t"};
  add_joints(c, "q", dof);
  add_joints(c, "dq", dof);
  add_axes(c, "", "", p);
  add_axes(c, "", "d", p);
  c.push_back("fn");
  add_axes(c, "f", "", p);
  if (spatial) add_axes(c, "t", "", 3);
  add_joints(c, "tau", dof);
  for (const char* name : {"dm", "km", "s", "contact"}) c.push_back(name);
  c.insert(c.end(), strength_names.begin(), strength_names.end());
  c.push_back("delta");
  c.push_back("fm_meas");
  add_axes(c, "fd", "", p);
  add_axes(c, "e", "", p);
  c.push_back("damped");
  c.push_back("saturated");
  if (spatial) {
    add_axes(c, "n", "", 3);
    c.push_back("rot_err");
  }
  if (phase) c.push_back("phase");
  return c;
}

namespace {

std::vector<std::size_t> flag_columns(const std::vector<std::string>& cols) {
  std::vector<std::size_t> flags;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (cols[i] == "contact") flags.push_back(i);
  }
  return flags;
}

}  // namespace

TimeseriesRecorder::TimeseriesRecorder(std::string path, int dof, int task_dim,
                                       std::vector<std::string> strength_names,
                                       std::size_t capacity, bool phase)
    : n_strengths_(strength_names.size()),
      spatial_(task_dim != 2),
      phase_(phase),
      out_(std::move(path), timeseries_columns(dof, task_dim, strength_names, phase), capacity,
           flag_columns(timeseries_columns(dof, task_dim, strength_names, phase))) {
  if (n_strengths_ > static_cast<std::size_t>(kMaxRuleStrengths)) {
    throw std::runtime_error("recorder: too many rule strengths");
  }
  row_.assign(out_.columns().size(), 0.0);
}

bool TimeseriesRecorder::push(const SimSample& s) noexcept {
  timeseries_row(s, n_strengths_, spatial_, row_.data(), phase_);
  return out_.push(row_.data());
}

void timeseries_row(const SimSample& s, std::size_t n_strengths, bool spatial,
                    double* row, bool phase) noexcept {
  // in the order of timeseries_columns
  std::size_t c = 0;
  auto put = [&](double v) noexcept { row[c++] = v; };
  auto put_all = [&](const auto& v) noexcept {
    for (Eigen::Index i = 0; i < v.size(); ++i) row[c++] = v[i];
  };
  // the first p rows of a task vector (p = the position rows), then for a spatial task the
  // moment rows (zero unless the task is a pose)
  const Eigen::Index p = s.x.size();
  auto put_force = [&](const VectorX& f) noexcept {
    for (Eigen::Index i = 0; i < p; ++i) put(f[i]);
  };
  auto put_moment = [&](const VectorX& f) noexcept {
    for (Eigen::Index i = 3; i < 6; ++i) put(i < f.size() ? f[i] : 0.0);
  };
  put(s.t);
  put_all(s.q);
  put_all(s.dq);
  put_all(s.x);
  put_all(s.ref.x);
  put(s.fn);
  put_force(s.force);
  if (spatial) put_moment(s.force);
  put_all(s.tau);
  put(s.ctrl.d_m);
  put(s.ctrl.k_m);
  put(s.ctrl.s);
  put(s.fn > 0.0 ? 1.0 : 0.0);
  for (std::size_t i = 0; i < n_strengths; ++i) put(s.ctrl.strengths[i]);
  put(s.delta);
  put(s.ctrl.f_m);
  put_force(s.fdist);
  for (Eigen::Index i = 0; i < p; ++i) put(s.ref.x[i] - s.x[i]);
  put(s.ctrl.damped_inverse ? 1.0 : 0.0);
  put(s.saturated ? 1.0 : 0.0);
  if (spatial) {
    for (Eigen::Index i = 0; i < p; ++i) put(s.normal[i]);
    put(s.ctrl.rot_err);
  }
  if (phase) put(static_cast<double>(s.phase));
}

}  // namespace fuzzyforce
