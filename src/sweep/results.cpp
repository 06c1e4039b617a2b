// results.csv: whole lines appended and fsync'ed, sorted by a streaming merge; sweep.json
#include "fuzzyforce/sweep/results.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/types.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <queue>
#include <stdexcept>

#include "fuzzyforce/io/json.hpp"
#include "fuzzyforce/schema/reader.hpp"
#include "fuzzyforce/schema/tree.hpp"
#include "fuzzyforce/sweep/detail.hpp"

namespace fuzzyforce {

namespace {

using File = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

File open_file(const std::string& path, const char* mode) {
  File f(std::fopen(path.c_str(), mode), &std::fclose);
  if (!f) {
    throw std::runtime_error(fmt::format("{}: cannot open ({})", path, std::strerror(errno)));
  }
  return f;
}

// one line at a time without its '\n'; `complete` is false for a last line without one
class LineReader {
 public:
  explicit LineReader(std::FILE* f) : f_(f) {}
  ~LineReader() { std::free(buf_); }
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  bool next(std::string_view& line, bool& complete) {
    const ssize_t n = ::getline(&buf_, &cap_, f_);
    if (n <= 0) return false;
    complete = buf_[n - 1] == '\n';
    line = std::string_view(buf_, static_cast<std::size_t>(complete ? n - 1 : n));
    return true;
  }

 private:
  std::FILE* f_;
  char* buf_ = nullptr;
  std::size_t cap_ = 0;
};

// a stretch of a file whose rows are in increasing run order: bytes [begin, end)
struct Stretch {
  std::string path;
  long begin = 0;
  long end = 0;
};

// the header, and the file's data split into increasing stretches
std::vector<Stretch> scan_stretches(const std::string& path, std::string& header) {
  File f = open_file(path, "rb");
  LineReader reader(f.get());
  std::string_view line;
  bool complete = false;
  std::vector<Stretch> out;
  if (!reader.next(line, complete)) {
    header.clear();
    return out;
  }
  header = std::string(line);
  long pos = std::ftell(f.get());
  std::size_t prev = 0;
  bool first = true;
  long line_no = 1;
  while (reader.next(line, complete)) {
    ++line_no;
    if (!complete) break;  // a last line still being written (or cut by a kill): not a row yet
    std::size_t index = 0;
    if (!sweep_detail::csv_run_index(line, index)) {
      throw std::invalid_argument(
          fmt::format("{}:{}: expected a row starting with a run index, "
                      "found '{}'",
                      path, line_no, schema::shorten(line)));
    }
    if (first || index <= prev) out.push_back({path, pos, pos});
    out.back().end = std::ftell(f.get());
    pos = out.back().end;
    prev = index;
    first = false;
  }
  return out;
}

void write_all(std::FILE* f, std::string_view text, const std::string& path) {
  if (std::fwrite(text.data(), 1, text.size(), f) != text.size()) {
    throw std::runtime_error(fmt::format("{}: write failed ({})", path, std::strerror(errno)));
  }
}

// k-way merge of increasing stretches into `out` (temporary name, fsync, rename)
std::size_t merge_stretches(const std::vector<Stretch>& stretches, const std::string& header,
                            const std::string& out, bool duplicate_is_error) {
  struct Source {
    File file{nullptr, &std::fclose};
    std::unique_ptr<LineReader> reader;
    long end = 0;
    std::string line;
    std::size_t index = 0;
  };
  std::vector<Source> sources(stretches.size());
  const auto advance = [&](std::size_t s) {
    Source& src = sources[s];
    if (std::ftell(src.file.get()) >= src.end) return false;
    std::string_view line;
    bool complete = false;
    if (!src.reader->next(line, complete)) return false;
    src.line.assign(line);
    sweep_detail::csv_run_index(src.line, src.index);
    return true;
  };
  using Item = std::pair<std::size_t, std::size_t>;  // run index, source
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  for (std::size_t s = 0; s < stretches.size(); ++s) {
    sources[s].file = open_file(stretches[s].path, "rb");
    std::fseek(sources[s].file.get(), stretches[s].begin, SEEK_SET);
    sources[s].reader = std::make_unique<LineReader>(sources[s].file.get());
    sources[s].end = stretches[s].end;
    if (advance(s)) heap.emplace(sources[s].index, s);
  }
  const std::string tmp = fmt::format("{}.tmp-{}", out, static_cast<long>(::getpid()));
  File f = open_file(tmp, "wb");
  write_all(f.get(), header + "\n", tmp);
  std::size_t rows = 0;
  bool have_last = false;
  std::size_t last = 0;
  while (!heap.empty()) {
    const auto [index, s] = heap.top();
    heap.pop();
    if (have_last && index == last) {
      if (duplicate_is_error) {
        std::remove(tmp.c_str());
        throw std::invalid_argument(
            fmt::format("{}: run {} is also in another input (are two folders the same shard?)",
                        stretches[s].path, index));
      }
    } else {
      write_all(f.get(), sources[s].line, tmp);
      write_all(f.get(), "\n", tmp);
      ++rows;
    }
    have_last = true;
    last = index;
    if (advance(s)) heap.emplace(sources[s].index, s);
  }
  if (std::fflush(f.get()) != 0 || ::fsync(::fileno(f.get())) != 0) {
    throw std::runtime_error(fmt::format("{}: write failed ({})", tmp, std::strerror(errno)));
  }
  f.reset();
  if (std::rename(tmp.c_str(), out.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(
        fmt::format("{}: cannot rename from {} ({})", out, tmp, std::strerror(errno)));
  }
  return rows;
}

std::string json_list(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + json_literal(items[i]);
  return out + "]";
}

constexpr const char* kPlotKinds[] = {"none", "line", "scatter", "heatmap"};

}  // namespace

ResultsAppender::ResultsAppender(std::string path) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) {
    throw std::runtime_error(fmt::format("{}: cannot open ({})", path_, std::strerror(errno)));
  }
}

ResultsAppender::~ResultsAppender() {
  if (fd_ >= 0) ::close(fd_);
}

void ResultsAppender::append(std::string_view lines) {
  while (!lines.empty()) {
    const ssize_t n = ::write(fd_, lines.data(), lines.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      throw std::runtime_error(fmt::format("{}: write failed ({})", path_, std::strerror(errno)));
    }
    lines.remove_prefix(static_cast<std::size_t>(n));
  }
  if (::fsync(fd_) != 0 && errno != EINVAL) {
    throw std::runtime_error(fmt::format("{}: fsync failed ({})", path_, std::strerror(errno)));
  }
}

std::vector<char> read_done_runs(const std::string& path, const std::string& header,
                                 std::size_t run_count) {
  std::vector<char> done(run_count, 0);
  long good_end = 0;
  bool cut = false;
  {
    File f = open_file(path, "rb");
    LineReader reader(f.get());
    std::string_view line;
    bool complete = false;
    long line_no = 0;
    while (reader.next(line, complete)) {
      ++line_no;
      if (!complete) {
        cut = true;
        break;
      }
      if (line_no == 1) {
        if (line != header) {
          throw std::invalid_argument(fmt::format(
              "{}:1: --resume: expected the columns of this sweep, found other columns (a "
              "different sweep? use another --out or --force)",
              path));
        }
      } else {
        std::size_t index = 0;
        if (!sweep_detail::csv_run_index(line, index) || index >= run_count) {
          throw std::invalid_argument(
              fmt::format("{}:{}: --resume: expected a row of this sweep (run index below {}), "
                          "found '{}'",
                          path, line_no, run_count, schema::shorten(line)));
        }
        done[index] = 1;
      }
      good_end = std::ftell(f.get());
    }
  }
  if (good_end == 0) {
    // nothing complete, not even the header: start the file again
    File f = open_file(path, "wb");
    write_all(f.get(), header + "\n", path);
  } else if (cut && ::truncate(path.c_str(), good_end) != 0) {
    throw std::runtime_error(
        fmt::format("{}: cannot cut the partial last line ({})", path, std::strerror(errno)));
  }
  return done;
}

std::size_t count_done_runs(const std::string& path, const std::string& header, std::size_t runs,
                            std::size_t shard, std::size_t shards) {
  std::FILE* raw = std::fopen(path.c_str(), "rb");
  if (raw == nullptr || shards == 0) {
    if (raw != nullptr) std::fclose(raw);
    return 0;
  }
  File f(raw, &std::fclose);
  LineReader reader(f.get());
  std::string_view line;
  bool complete = false;
  if (!reader.next(line, complete) || !complete || line != header) return 0;
  std::vector<char> seen(runs, 0);
  std::size_t done = 0;
  while (reader.next(line, complete) && complete) {
    std::size_t index = 0;
    if (sweep_detail::csv_run_index(line, index) && index < runs && index % shards == shard &&
        !seen[index]) {
      seen[index] = 1;
      ++done;
    }
  }
  return done;
}

void sort_results(const std::string& path) {
  std::string header;
  const std::vector<Stretch> stretches = scan_stretches(path, header);
  if (stretches.size() <= 1) return;
  merge_stretches(stretches, header, path, false);
}

std::size_t merge_results(const std::vector<std::string>& inputs, const std::string& header,
                          const std::string& out) {
  std::vector<Stretch> all;
  for (const std::string& in : inputs) {
    std::string h;
    const std::vector<Stretch> s = scan_stretches(in, h);
    if (h != header) {
      throw std::invalid_argument(
          fmt::format("{}:1: expected the columns of the other shards, found other columns", in));
    }
    all.insert(all.end(), s.begin(), s.end());
  }
  return merge_stretches(all, header, out, true);
}

std::string results_header(const SweepSpec& spec) {
  std::string out;
  for (const std::string& c : spec.columns()) out += (out.empty() ? "" : ",") + c;
  return out;
}

SweepInfo sweep_info(const SweepSpec& spec, std::size_t shard, std::size_t shards) {
  SweepInfo info;
  info.sweep = spec.source;
  info.fingerprint = spec.fingerprint;
  info.runs = spec.run_count();
  info.shard = shard;
  info.shards = shards;
  info.header = results_header(spec);
  info.plot = spec.plot;
  return info;
}

std::string sweep_info_json(const SweepInfo& i) {
  const PlotSpec& p = i.plot;
  return fmt::format(
      "{{\n  \"sweep\": {},\n  \"fingerprint\": {},\n  \"runs\": {},\n  \"shard\": {},\n"
      "  \"shards\": {},\n  \"header\": {},\n  \"plot\": {{\"kind\": {}, \"metric\": {}, "
      "\"label\": {}, \"x\": {}, \"y\": {}, \"log_x\": {}, \"log_y\": {}, \"series\": {}}}\n"
      "}}\n",
      json_literal(i.sweep), json_literal(i.fingerprint), i.runs, i.shard, i.shards,
      json_literal(i.header), json_literal(kPlotKinds[static_cast<int>(p.kind)]),
      json_literal(p.metric), json_literal(p.label), json_literal(p.x), json_literal(p.y), p.log_x,
      p.log_y, json_list(p.series));
}

SweepInfo read_sweep_info(const std::string& path) {
  const schema::TreeNode root = schema::parse_document(schema::read_scenario_file(path), path);
  const schema::Reader r(path);
  const schema::Field top{&root, "", root.where};
  r.check_keys(top, {"sweep", "fingerprint", "runs", "shard", "shards", "header", "plot"});
  SweepInfo info;
  const auto text = [&](const schema::Field& f) {
    if (f.node == nullptr || f.node->kind != schema::TreeNode::Kind::kScalar) {
      r.expected(f, "a string");
    }
    return f.node->text;
  };
  const auto count = [&](const char* key) {
    return static_cast<std::size_t>(r.number(r.child(top, key), schema::non_negative()));
  };
  const auto flag = [&](const schema::Field& f) { return r.choice(f, {"false", "true"}) == 1; };
  info.sweep = text(r.child(top, "sweep"));
  info.fingerprint = text(r.child(top, "fingerprint"));
  info.header = text(r.child(top, "header"));
  info.runs = count("runs");
  info.shard = count("shard");
  info.shards = count("shards");
  if (info.shards == 0 || info.shard >= info.shards) {
    r.expected(r.child(top, "shard"), fmt::format("a shard below shards = {}", info.shards));
  }
  const schema::Field plot = r.child(top, "plot");
  r.require_map(plot, "a map");
  PlotSpec& p = info.plot;
  p.kind = static_cast<PlotSpec::Kind>(
      r.choice(r.child(plot, "kind"), {"none", "line", "scatter", "heatmap"}));
  p.metric = text(r.child(plot, "metric"));
  p.label = text(r.child(plot, "label"));
  p.x = text(r.child(plot, "x"));
  p.y = text(r.child(plot, "y"));
  p.log_x = flag(r.child(plot, "log_x"));
  p.log_y = flag(r.child(plot, "log_y"));
  for (const schema::Field& s : r.items(r.child(plot, "series"), "a list")) {
    p.series.push_back(text(s));
  }
  return info;
}

}  // namespace fuzzyforce
