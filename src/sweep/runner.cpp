// running a sweep: a oneTBB arena of `jobs` workers pulling run indices, rows queued in order,
// appended and fsync'ed by a monitor thread that also draws the progress
#include "fuzzyforce/sweep/runner.hpp"

#include <fmt/format.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/task_arena.h>
#include <oneapi/tbb/task_group.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <condition_variable>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>

#include "fuzzyforce/core/parallel.hpp"
#include "fuzzyforce/io/recorder.hpp"
#include "fuzzyforce/sweep/plot.hpp"
#include "fuzzyforce/sweep/progress.hpp"
#include "fuzzyforce/sweep/html.hpp"
#include "fuzzyforce/sweep/results.hpp"

namespace fuzzyforce {

namespace {

namespace fs = std::filesystem;
constexpr std::size_t kMaxWarnings = 5;
constexpr std::size_t kFlushRows = 100;

// finished rows, released in the order of the to-do list; only rows waiting for an earlier,
// still running one are held (a few per worker)
class Collector {
 public:
  void add(std::size_t position, SweepRow row) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (row.status == "failed") ++failed_;
    if (row.status == "not_bracketed") ++not_bracketed_;
    if (row.status == "invalid") {
      ++invalid_;
      if (warnings_.size() < kMaxWarnings) warnings_.push_back(row.message);
    }
    pending_.emplace(position, std::move(row.line));
    while (!pending_.empty() && pending_.begin()->first == next_) {
      ready_ += pending_.begin()->second;
      pending_.erase(pending_.begin());
      ++next_;
      ++ready_rows_;
    }
  }
  std::size_t ready_rows() {
    std::lock_guard<std::mutex> lock(mutex_);
    return ready_rows_;
  }
  // the rows released so far (with everything still held when `all`)
  std::string take(bool all) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::string out;
    out.swap(ready_);
    ready_rows_ = 0;
    if (all) {
      for (auto& [pos, line] : pending_) out += line;
      pending_.clear();
    }
    return out;
  }
  void summarize(SweepSummary& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    s.failed = failed_;
    s.invalid = invalid_;
    s.not_bracketed = not_bracketed_;
    s.warnings = warnings_;
  }

 private:
  std::mutex mutex_;
  std::map<std::size_t, std::string> pending_;
  std::size_t next_ = 0, ready_rows_ = 0;
  std::string ready_;
  std::size_t failed_ = 0, invalid_ = 0, not_bracketed_ = 0;
  std::vector<std::string> warnings_;
};

// one writer per sweep folder: an exclusive flock on OUT/.sweep.lock, held while the sweep
// runs, so a second sweep into the same folder (a resubmitted cluster task while the first one
// still runs, say) fails at once instead of writing rows twice. The file stays; the lock goes
// with the process, however it ends.
class FolderLock {
 public:
  explicit FolderLock(const std::string& dir) {
    const std::string path = (fs::path(dir) / ".sweep.lock").string();
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) {
      throw std::runtime_error(fmt::format("{}: cannot open ({})", path, std::strerror(errno)));
    }
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      ::close(fd_);
      fd_ = -1;
      if (err == EWOULDBLOCK) {
        throw std::runtime_error(fmt::format(
            "{}: another fuzzyforce sweep is writing this folder (it holds {}); wait for it to "
            "end or use another --out",
            dir, path));
      }
      throw std::runtime_error(fmt::format("{}: cannot lock ({})", path, std::strerror(err)));
    }
  }
  ~FolderLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

// the to-do list: this shard's runs not yet in results.csv; prepares the folder
std::vector<std::size_t> prepare(const SweepInfo& info, const SweepOptions& opt,
                                 SweepSummary& summary, std::optional<FolderLock>& lock) {
  const fs::path out(opt.out_dir);
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec)) {
    throw std::invalid_argument(
        fmt::format("{}: --out: expected a folder, found a file", opt.out_dir));
  }
  fs::create_directories(out, ec);
  if (ec) {
    throw std::runtime_error(
        fmt::format("{}: cannot create folder ({})", opt.out_dir, ec.message()));
  }
  lock.emplace(opt.out_dir);
  const std::string info_path = (out / "sweep.json").string();
  summary.results = (out / "results.csv").string();
  const std::size_t n = info.runs;
  std::vector<char> done(n, 0);
  if (fs::exists(summary.results, ec) && opt.resume && !opt.force) {
    if (fs::exists(info_path, ec)) {
      const SweepInfo old = read_sweep_info(info_path);
      if (old.fingerprint != info.fingerprint || old.shard != info.shard ||
          old.shards != info.shards) {
        throw std::invalid_argument(fmt::format(
            "{}: --resume: expected the sweep that wrote this folder ({}, shard {}/{}), found "
            "another sweep or shard ({}, shard {}/{}); use another --out or --force",
            info_path, old.sweep, old.shard, old.shards, info.sweep, opt.shard, opt.shards));
      }
    }
    done = read_done_runs(summary.results, info.header, n);
  } else if (fs::exists(summary.results, ec) && !opt.force) {
    throw std::invalid_argument(fmt::format(
        "{}: --out: the folder already holds results.csv; pass --resume to continue it or "
        "--force to start over",
        opt.out_dir));
  } else {
    write_file_atomic(summary.results, info.header + "\n");
  }
  write_file_atomic(info_path, sweep_info_json(info));
  std::vector<std::size_t> todo;
  for (std::size_t i = opt.shard; i < n; i += opt.shards) {
    ++summary.total;
    if (done[i]) {
      ++summary.done_before;
    } else {
      todo.push_back(i);
    }
  }
  if (opt.max_runs > 0 && todo.size() > opt.max_runs) todo.resize(opt.max_runs);
  return todo;
}

}  // namespace

SweepSummary run_sweep(const SweepSpec& spec, const SweepOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  if (opt.shards == 0 || opt.shard >= opt.shards) {
    throw std::invalid_argument(
        fmt::format("--shard: expected K/N with 0 <= K < N, found {}/{}", opt.shard, opt.shards));
  }
  const bool plotting = opt.plot && opt.shards == 1 && spec.plot.kind != PlotSpec::Kind::kNone;
  if (plotting) require_sweep_gnuplot();
  RowJob job;
  job.info = sweep_info(spec, opt.shard, opt.shards);
  // the rows' cells by run index, for a caller that takes them (options.rows)
  std::mutex cells_mutex;
  std::map<std::size_t, std::vector<SweepCell>> cells;
  job.row = [&](std::size_t index, const std::atomic<bool>* stop) {
    const std::string dir =
        opt.keep_timeseries
            ? (fs::path(opt.out_dir) / "runs" / fmt::format("{}", index)).string()
            : std::string();
    std::optional<SweepRow> row = sweep_row(spec, index, dir, stop);
    if (row && opt.rows != nullptr) {
      std::lock_guard<std::mutex> lock(cells_mutex);
      cells.emplace(index, row->cells);
    }
    return row;
  };
  SweepSummary summary = run_rows(job, opt);
  if (opt.rows != nullptr) {
    opt.rows->clear();
    for (auto& [index, row] : cells) opt.rows->push_back(std::move(row));
  }
  if (plotting && !summary.interrupted) summary.images = plot_sweep(spec.plot, opt.out_dir);
  // the page of the results (sortable table, interactive figure) when the viewer is built
  if (!summary.interrupted &&
      write_sweep_html(spec.plot, opt.out_dir, fs::path(opt.out_dir).filename().string())) {
    summary.images.push_back("sweep.html");
  }
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

SweepSummary run_rows(const RowJob& job, const SweepOptions& opt,
                      std::vector<std::string>* lines) {
  const auto t0 = std::chrono::steady_clock::now();
  if (opt.shards == 0 || opt.shard >= opt.shards) {
    throw std::invalid_argument(
        fmt::format("--shard: expected K/N with 0 <= K < N, found {}/{}", opt.shard, opt.shards));
  }
  const bool in_memory = opt.out_dir.empty();
  SweepSummary summary;
  std::optional<FolderLock> lock;
  std::vector<std::size_t> todo;
  if (in_memory) {
    for (std::size_t i = opt.shard; i < job.info.runs; i += opt.shards) todo.push_back(i);
    summary.total = todo.size();
  } else {
    todo = prepare(job.info, opt, summary, lock);
  }

  Collector collector;
  std::atomic<std::size_t> next{0}, finished{0};
  std::atomic<bool> halt{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto fail = [&] {
    std::lock_guard<std::mutex> lock(error_mutex);
    if (!error) error = std::current_exception();
    halt = true;
  };
  const auto stopping = [&] { return halt.load() || (opt.stop != nullptr && opt.stop->load()); };

  // the monitor: periodic append + fsync of released rows, and the progress
  std::optional<ResultsAppender> appender;
  if (!in_memory) appender.emplace(summary.results);
  std::string kept;  // in memory: every row, in to-do order
  const auto emit = [&](const std::string& rows) {
    if (rows.empty()) return;
    if (appender) {
      appender->append(rows);
    } else {
      kept += rows;
    }
  };
  SweepProgress progress(opt.progress_stream, opt.progress, summary.total, summary.done_before);
  std::mutex monitor_mutex;
  std::condition_variable wake;
  bool workers_done = false;
  std::thread monitor([&] {
    auto last_flush = std::chrono::steady_clock::now();
    std::unique_lock<std::mutex> lock(monitor_mutex);
    while (!workers_done) {
      wake.wait_for(lock, std::chrono::milliseconds(100));
      const auto now = std::chrono::steady_clock::now();
      if (std::chrono::duration<double>(now - last_flush).count() >= opt.flush_interval_s ||
          collector.ready_rows() >= kFlushRows) {
        last_flush = now;
        try {
          emit(collector.take(false));
        } catch (...) {
          fail();
        }
      }
      progress.update(finished.load());
    }
  });

  const auto worker = [&] {
    while (!stopping()) {
      const std::size_t p = next.fetch_add(1);
      if (p >= todo.size()) return;
      try {
        std::optional<SweepRow> row = job.row(todo[p], opt.stop);
        if (!row) return;
        collector.add(p, std::move(*row));
        ++finished;
      } catch (...) {
        fail();
      }
    }
  };
  const int jobs = static_cast<int>(resolve_jobs(opt.jobs));
  {
    // more threads than cores only when asked for
    std::optional<tbb::global_control> allow;
    if (jobs > tbb::info::default_concurrency()) {
      allow.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(jobs));
    }
    tbb::task_arena arena(jobs);
    arena.execute([&] {
      tbb::task_group group;
      for (int w = 0; w < jobs; ++w) group.run(worker);
      group.wait();
    });
  }
  {
    std::lock_guard<std::mutex> lock(monitor_mutex);
    workers_done = true;
  }
  wake.notify_all();
  monitor.join();

  // everything that finished, then the rows in run order
  emit(collector.take(true));
  if (!in_memory) sort_results(summary.results);
  progress.finish(finished.load());
  summary.done_now = finished.load();
  collector.summarize(summary);
  if (error) std::rethrow_exception(error);
  summary.interrupted = summary.done_before + summary.done_now < summary.total;
  if (lines != nullptr) {
    lines->clear();
    std::size_t start = 0;
    for (std::size_t end = kept.find('\n'); end != std::string::npos;
         start = end + 1, end = kept.find('\n', start)) {
      lines->push_back(kept.substr(start, end - start));
    }
  }
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

}  // namespace fuzzyforce
