#include "fuzzyforce/io/recorder.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace fuzzyforce {

namespace {

// diagnostics after the contract columns and the rule strengths
const std::vector<std::string>& diagnostic_columns() {
  static const std::vector<std::string> cols = {"delta", "fm_meas", "fdx", "fdy", "ex", "ey",
                                                       "damped", "saturated"};
  return cols;
}

std::string tmp_name(const std::string& path) {
  return fmt::format("{}.tmp-{}", path, static_cast<long>(::getpid()));
}

}  // namespace

const std::vector<std::string>& contract_columns() {
  static const std::vector<std::string> cols = {
      "t",  "q1", "q2", "dq1", "dq2", "x",  "y",  "xd", "yd", "fn", "fx", "fy",
      "tau1", "tau2", "dm", "km", "s", "contact"};
  return cols;
}

Recorder::Recorder(std::string path, std::vector<std::string> strength_names,
                   std::size_t capacity)
    : path_(std::move(path)), n_strengths_(strength_names.size()), capacity_(capacity) {
  if (n_strengths_ > static_cast<std::size_t>(kMaxRuleStrengths)) {
    throw std::runtime_error("recorder: too many rule strengths");
  }
  columns_ = contract_columns();
  columns_.insert(columns_.end(), strength_names.begin(), strength_names.end());
  columns_.insert(columns_.end(), diagnostic_columns().begin(), diagnostic_columns().end());
  buf_.resize(capacity_ * columns_.size());
  tmp_path_ = tmp_name(path_);
  file_ = std::fopen(tmp_path_.c_str(), "w");
  if (file_ == nullptr) {
    throw std::runtime_error(
        fmt::format("{}: cannot create file ({})", tmp_path_, std::strerror(errno)));
  }
  std::string header;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i) header += ',';
    header += columns_[i];
  }
  header += '\n';
  std::fputs(header.c_str(), file_);
  line_.reserve(columns_.size() * 26);
}

Recorder::~Recorder() {
  if (file_ != nullptr) {
    // not closed: the run was abandoned; keep the partial data under the temporary name only
    std::fclose(file_);
  }
}

bool Recorder::push(const SimSample& s) noexcept {
  if (rows_ == capacity_) return false;
  double* r = &buf_[rows_ * columns_.size()];
  const double row[] = {s.t,        s.q[0],      s.q[1],      s.dq[0],   s.dq[1],  s.x[0],
                        s.x[1],     s.ref.x[0],  s.ref.x[1],  s.fn,      s.force[0], s.force[1],
                        s.tau[0],   s.tau[1],    s.ctrl.d_m,  s.ctrl.k_m, s.ctrl.s,
                        s.fn > 0.0 ? 1.0 : 0.0};
  std::size_t c = 0;
  for (double v : row) r[c++] = v;
  for (std::size_t i = 0; i < n_strengths_; ++i) r[c++] = s.ctrl.strengths[i];
  r[c++] = s.delta;
  r[c++] = s.ctrl.f_m;
  r[c++] = s.fdist[0];
  r[c++] = s.fdist[1];
  r[c++] = s.ref.x[0] - s.x[0];
  r[c++] = s.ref.x[1] - s.x[1];
  r[c++] = s.ctrl.damped_inverse ? 1.0 : 0.0;
  r[c++] = s.saturated ? 1.0 : 0.0;
  ++rows_;
  return true;
}

void Recorder::flush() {
  if (file_ == nullptr) return;
  const std::size_t nc = columns_.size();
  const std::size_t contact_col = 17;
  for (std::size_t i = 0; i < rows_; ++i) {
    line_.clear();
    const double* r = &buf_[i * nc];
    for (std::size_t c = 0; c < nc; ++c) {
      if (c) line_ += ',';
      if (c == contact_col) {
        line_ += r[c] > 0.5 ? '1' : '0';
      } else {
        fmt::format_to(std::back_inserter(line_), "{}", r[c]);
      }
    }
    line_ += '\n';
    if (std::fputs(line_.c_str(), file_) < 0) {
      throw std::runtime_error(fmt::format("{}: write failed ({})", tmp_path_, std::strerror(errno)));
    }
  }
  rows_ = 0;
}

void Recorder::close() {
  if (file_ == nullptr) return;
  flush();
  const bool bad = std::fflush(file_) != 0 || std::ferror(file_);
  std::fclose(file_);
  file_ = nullptr;
  if (bad) throw std::runtime_error(fmt::format("{}: write failed", tmp_path_));
  if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
    throw std::runtime_error(fmt::format("{}: cannot rename from {} ({})", path_, tmp_path_,
                                         std::strerror(errno)));
  }
}

void write_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = tmp_name(path);
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (f == nullptr) {
    throw std::runtime_error(fmt::format("{}: cannot create file ({})", tmp, std::strerror(errno)));
  }
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) {
    std::remove(tmp.c_str());
    throw std::runtime_error(fmt::format("{}: write failed", path));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(
        fmt::format("{}: cannot rename from {} ({})", path, tmp, std::strerror(errno)));
  }
}

}  // namespace fuzzyforce
