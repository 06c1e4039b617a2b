// progress bar (terminal) or periodic lines (pipe, file) on stderr
#include "fuzzyforce/sweep/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <string>

namespace fuzzyforce {

namespace {

constexpr double kBarPeriod = 0.2;    // s between redraws of the bar
constexpr double kLinePeriod = 10.0;  // s between plain lines
constexpr int kBarWidth = 30;

std::string clock_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "--:--";
  const auto s = static_cast<long>(std::lround(seconds));
  return s >= 3600 ? fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60)
                   : fmt::format("{:02}:{:02}", s / 60, s % 60);
}

}  // namespace

SweepProgress::SweepProgress(std::FILE* out, ProgressStyle style, std::size_t total,
                             std::size_t before)
    : out_(out), style_(style), total_(total), before_(before) {
  if (style_ == ProgressStyle::kAuto) {
    style_ =
        out_ != nullptr && ::isatty(::fileno(out_)) ? ProgressStyle::kBar : ProgressStyle::kLines;
  }
  if (out_ == nullptr) style_ = ProgressStyle::kNone;
  start_ = last_ = std::chrono::steady_clock::now();
}

void SweepProgress::update(std::size_t done_now) {
  if (style_ == ProgressStyle::kNone) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (since < (style_ == ProgressStyle::kBar ? kBarPeriod : kLinePeriod)) return;
  last_ = now;
  print(done_now, false);
}

void SweepProgress::finish(std::size_t done_now) {
  if (style_ == ProgressStyle::kNone) return;
  print(done_now, true);
  if (style_ == ProgressStyle::kBar) std::fputc('\n', out_);
  std::fflush(out_);
}

void SweepProgress::print(std::size_t done_now, bool last) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::size_t done = before_ + done_now;
  const double rate = elapsed > 0.0 ? static_cast<double>(done_now) / elapsed : 0.0;
  const double left = total_ > done ? static_cast<double>(total_ - done) : 0.0;
  const double eta = rate > 0.0 ? left / rate : std::nan("");
  const double fraction =
      total_ > 0 ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  if (style_ == ProgressStyle::kBar) {
    const int filled = static_cast<int>(fraction * kBarWidth);
    fmt::print(out_, "\r[{}{}] {}/{} runs  {:.1f} runs/s  ETA {}\x1b[K", std::string(filled, '#'),
               std::string(kBarWidth - filled, '.'), done, total_, rate, clock_text(eta));
  } else {
    fmt::print(out_, "sweep: {}/{} runs ({:.0f}%), {:.1f} runs/s, {} {}\n", done, total_,
               100.0 * fraction, rate, last ? "elapsed" : "ETA", clock_text(last ? elapsed : eta));
  }
  std::fflush(out_);
}

}  // namespace fuzzyforce
