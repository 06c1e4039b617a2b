// The HTML viewer's C++ side: display decimation (exact on small inputs, every bucket's extremes
// kept, checked by brute force), the JSON writer and reader, the self-contained page, the link
// frames against the library's models, `fuzzyforce view`'s errors, and sweep.html's data.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <set>
#include <string>
#include <sys/wait.h>

#include "fuzzyforce/model/build.hpp"
#include "fuzzyforce/model/serial_chain.hpp"
#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/run.hpp"
#include "fuzzyforce/sweep/html.hpp"
#include "fuzzyforce/view/decimate.hpp"
#include "fuzzyforce/view/html.hpp"
#include "fuzzyforce/view/json.hpp"
#include "fuzzyforce/view/run_view.hpp"

namespace fs = std::filesystem;
using namespace fuzzyforce;
using namespace fuzzyforce::view;

namespace {

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("ff_view_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// a stand-in bundle: the page's machinery without the real JavaScript
struct FakeBundle {
  fs::path path;
  FakeBundle() : path(temp_dir("bundle") / "bundle.js") {
    std::ofstream(path) << "var fuzzyforce={run:function(d){},report:function(d){},sweep:function(d){}};"
                           "var s='</script>';";
    ::setenv("FUZZYFORCE_VIEWER_BUNDLE", path.c_str(), 1);
  }
  ~FakeBundle() { ::unsetenv("FUZZYFORCE_VIEWER_BUNDLE"); }
};

}  // namespace

TEST(Decimate, SmallInputsAreKeptWhole) {
  for (std::size_t n : {0u, 1u, 2u, 17u, 100u}) {
    std::vector<double> a(n);
    for (std::size_t i = 0; i < n; ++i) a[i] = std::sin(0.3 * i);
    const auto rows = extreme_rows({&a}, n, 100);
    ASSERT_EQ(rows.size(), n);
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(rows[i], i);
    EXPECT_EQ(pick(a, rows), a);  // the very same numbers
  }
}

TEST(Decimate, EveryBucketKeepsItsExtremesOfEverySeries) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  const std::size_t n = 100003, max_points = 4000;
  std::vector<double> f(n), g(n);
  for (std::size_t i = 0; i < n; ++i) {
    f[i] = 10.0 + 0.01 * noise(rng);
    g[i] = std::cos(1e-4 * i) + 0.1 * noise(rng);
  }
  f[54321] = -3.0;  // a one-sample dip of the force
  g[777] = 50.0;
  const auto rows = extreme_rows({&f, &g}, n, max_points);
  ASSERT_LE(rows.size(), max_points + 2);
  EXPECT_EQ(rows.front(), 0u);
  EXPECT_EQ(rows.back(), n - 1);
  for (std::size_t k = 1; k < rows.size(); ++k) ASSERT_LT(rows[k - 1], rows[k]);
  const std::set<std::size_t> kept(rows.begin(), rows.end());
  EXPECT_TRUE(kept.count(54321));
  EXPECT_TRUE(kept.count(777));
  // brute force: in each bucket of the same cut, the min and max value of each series are drawn
  const std::size_t buckets = max_points / 4;
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t lo = b * n / buckets, hi = (b + 1) * n / buckets;
    for (const auto* s : {&f, &g}) {
      const double mn = *std::min_element(s->begin() + lo, s->begin() + hi);
      const double mx = *std::max_element(s->begin() + lo, s->begin() + hi);
      bool has_min = false, has_max = false;
      for (auto it = kept.lower_bound(lo); it != kept.end() && *it < hi; ++it) {
        has_min |= (*s)[*it] == mn;
        has_max |= (*s)[*it] == mx;
      }
      ASSERT_TRUE(has_min && has_max) << "bucket " << b;
    }
  }
  // the plotted range of each series is its true range
  const auto pf = pick(f, rows);
  EXPECT_EQ(*std::min_element(pf.begin(), pf.end()), *std::min_element(f.begin(), f.end()));
}

TEST(Decimate, EvenRowsSpanTheRun) {
  const auto r = even_rows(10001, 1500);
  ASSERT_EQ(r.size(), 1500u);
  EXPECT_EQ(r.front(), 0u);
  EXPECT_EQ(r.back(), 10000u);
  for (std::size_t k = 1; k < r.size(); ++k) {
    ASSERT_LT(r[k - 1], r[k]);
    EXPECT_LE(r[k] - r[k - 1], 8u);  // 10000 / 1499 = 6.7
  }
  EXPECT_EQ(even_rows(5, 1500).size(), 5u);
}

TEST(Json, StringsRoundTripAndCannotEndAScript) {
  std::string all;
  for (int c = 1; c < 256; ++c) all += static_cast<char>(c);
  all += "</script><!-- & \"q\" \\";
  const std::string lit = json_string(all);
  EXPECT_EQ(lit.find('<'), std::string::npos);
  EXPECT_EQ(lit.find('>'), std::string::npos);
  const JsonValue v = parse_json(lit, "test");
  ASSERT_EQ(v.kind, JsonValue::Kind::kString);
  EXPECT_EQ(v.string, all);
}

TEST(Json, NumbersAndStructure) {
  const JsonValue v = parse_json(
      "{\"a\": [1, -2.5e-3, " + json_number(1.0 / 3.0) + ", " + json_number(NAN) + "], \"b\": {\"c\": true}}",
      "test");
  const JsonValue* a = v.find("a");
  ASSERT_NE(a, nullptr);
  ASSERT_EQ(a->array.size(), 4u);
  EXPECT_EQ(a->array[1].number, -2.5e-3);
  EXPECT_NEAR(a->array[2].number, 1.0 / 3.0, 1e-7);
  EXPECT_EQ(a->array[3].kind, JsonValue::Kind::kNull);
  EXPECT_TRUE(v.find("b")->find("c")->boolean);
  EXPECT_THROW(parse_json("{\"a\": 1,}", "x"), std::invalid_argument);
  EXPECT_THROW(parse_json("[1] 2", "x"), std::invalid_argument);
}

TEST(Html, PageIsSelfContainedAndItsDataParsesBack) {
  const std::string json = "{\"kind\":\"run\",\"text\":" + json_string("a </script> b") + "}";
  const std::string page = html_page(PageKind::kRun, "t <1>", json, "var x='</script>';");
  // no resource from elsewhere
  EXPECT_FALSE(std::regex_search(page, std::regex(R"((src|href)\s*=\s*["']?\s*(https?:)?//)", std::regex::icase)));
  EXPECT_EQ(page.find("<link"), std::string::npos);
  // exactly three script elements: the data, the bundle, the call (the bundle's "</script" escaped)
  std::size_t n = 0;
  for (std::size_t at = 0; (at = page.find("</script>", at)) != std::string::npos; ++at) ++n;
  EXPECT_EQ(n, 3u);
  const std::string open = "<script id=\"ff-data\" type=\"application/json\">";
  const std::size_t a = page.find(open) + open.size();
  const std::size_t b = page.find("</script>", a);
  const JsonValue v = parse_json(page.substr(a, b - a), "page");
  EXPECT_EQ(v.find("text")->string, "a </script> b");
  EXPECT_NE(page.find("fuzzyforce.run("), std::string::npos);
}

TEST(ArmDrawing, UrdfToolFrameIsTheModels) {
  for (const char* name : {"panda-plane-circle.yaml", "huang2003-urdf.yaml"}) {
    const Scenario sc = load_scenario(std::string(FF_SOURCE_DIR) + "/scenarios/" + name);
    const ArmDrawing arm(sc.plant);
    const auto model = make_robot(sc.plant);
    const auto* chain = dynamic_cast<const SerialChain*>(model.get());
    ASSERT_NE(chain, nullptr);
    ASSERT_EQ(arm.dof(), model->dof());
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    std::vector<Eigen::Isometry3d> X;
    for (int k = 0; k < 20; ++k) {
      VectorQ q(model->dof());
      for (int i = 0; i < model->dof(); ++i) q[i] = u(rng);
      arm.frames(q, X);
      const Transform tool = chain->tool_pose(q);
      EXPECT_LT((X.back().translation() - tool.t).norm(), 1e-12) << name;
      EXPECT_LT((X.back().linear() - tool.R).norm(), 1e-12) << name;
    }
  }
}

TEST(RunView, PaperRunPageFramesMatchTheRecordedPath) {
  const FakeBundle bundle;
  const fs::path dir = temp_dir("paper");
  const std::string path = std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-fuzzy.yaml";
  const std::vector<std::string> sets{"simulation.duration=0.8"};
  Scenario sc = load_scenario(path, {parse_override(sets[0])});
  RunOptions ro;
  ro.out_dir = dir.string();
  ASSERT_TRUE(run_scenario(sc, ro).ok);
  write_run_provenance(dir.string(), path, sets);
  const std::string out = view_run_folder(dir.string(), "");
  EXPECT_EQ(out, (dir / "view.html").string());
  const std::string page = slurp(out);
  const std::string open = "<script id=\"ff-data\" type=\"application/json\">";
  const std::size_t a = page.find(open) + open.size();
  const JsonValue v = parse_json(page.substr(a, page.find("</script>", a) - a), out);
  EXPECT_EQ(v.find("space")->number, 2);
  ASSERT_EQ(v.find("plots")->array.size(), 5u);
  // the last frame of the arm (the tool, computed from q) is where the simulator put the tool
  const JsonValue& anim = *v.find("anim");
  const auto& frames = anim.find("frames")->array;
  const auto& tool = anim.find("tool")->array;
  const std::size_t nf = anim.find("frame_names")->array.size(), count = anim.find("t")->array.size();
  ASSERT_EQ(frames.size(), 2 * nf * count);
  ASSERT_EQ(tool.size(), 2 * count);
  for (std::size_t k = 0; k < count; ++k) {
    for (int i = 0; i < 2; ++i) {
      ASSERT_NEAR(frames[2 * nf * k + 2 * (nf - 1) + i].number, tool[2 * k + i].number, 2e-6);
    }
  }
  // the paper's run is short enough to be plotted whole
  const RunTable ts = read_timeseries((dir / "timeseries.csv").string());
  EXPECT_EQ(v.find("plots")->array[0].find("t")->array.size(), ts.rows());
  fs::remove_all(dir);
}

// the supervisor's phases as runs [t0, t1, phase] that tile the run and follow the `phase`
// column; the position error plotted in mm, 1000 |e| of the timeseries' error columns
TEST(RunView, PhaseBandsAndErrorInMillimetres) {
  const std::string path = std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-fuzzy.yaml";
  for (const bool phased : {false, true}) {
    std::vector<Override> o{{"simulation.duration", "1.0"}, {"metrics.from", "0"}};
    if (phased) {
      o.push_back({"initial.at", "standoff"});
      o.push_back({"initial.standoff", "0.002"});
      o.push_back({"phases", "{approach: {speed: 0.01}}"});
    }
    const Scenario sc = load_scenario(path, o);
    const fs::path dir = temp_dir(phased ? "phased" : "plain");
    RunOptions ro;
    ro.out_dir = dir.string();
    ASSERT_TRUE(run_scenario(sc, ro).ok);
    const RunTable ts = read_timeseries((dir / "timeseries.csv").string());
    const JsonValue v = parse_json(run_view_json(sc, ts, "", "", "t"), "page");
    const auto& runs = v.find("phases")->array;
    const auto& t = *ts.column("t");
    if (!phased) {
      EXPECT_TRUE(runs.empty());
    } else {
      const auto& ph = *ts.column("phase");
      ASSERT_GE(runs.size(), 2u);  // approach, then ramp at the contact
      EXPECT_EQ(runs.front().array[0].number, t.front());
      EXPECT_EQ(runs.back().array[1].number, t.back());
      std::size_t r = 0;
      for (std::size_t i = 0; i < runs.size(); ++i) {
        const auto& run = runs[i].array;
        if (i > 0) {
          EXPECT_EQ(run[0].number, runs[i - 1].array[1].number);
          EXPECT_NE(run[2].number, runs[i - 1].array[2].number);
        }
        for (; r < t.size() && t[r] < run[1].number; ++r) ASSERT_EQ(ph[r], run[2].number) << t[r];
      }
      EXPECT_EQ(v.find("phase_names")->array[static_cast<std::size_t>(runs.front().array[2].number)].string,
                "approach");
    }
    const JsonValue& err = v.find("plots")->array[1];
    EXPECT_EQ(err.find("unit")->string, "mm");
    const std::size_t row = ts.rows() / 2;
    const double e = std::hypot((*ts.column("ex"))[row], (*ts.column("ey"))[row]);
    EXPECT_NEAR(err.find("series")->array[0].find("values")->array[row].number, 1e3 * e, 1e-6 * (1.0 + 1e3 * e));
    fs::remove_all(dir);
  }
}

namespace {

struct Result {
  int code;
  std::string err;
};

Result run_cli(const std::string& args, const fs::path& err_file) {
  const std::string cmd = std::string(FF_BINARY_DIR) + "/fuzzyforce " + args + " > /dev/null 2>'" + err_file.string() + "'";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(err_file)};
}

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST(ViewCli, BadRunFoldersGiveOneLineAndWriteNothing) {
  const fs::path work = temp_dir("cli");
  const fs::path err = work / "err.txt";
  const fs::path html = work / "out.html";
  // missing folder
  Result r = run_cli("view '" + (work / "nope").string() + "' --out '" + html.string() + "'", err);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("error: "), std::string::npos);
  EXPECT_FALSE(fs::exists(html));
  // a folder that is no run folder
  fs::create_directories(work / "empty");
  r = run_cli("view '" + (work / "empty").string() + "' --out '" + html.string() + "'", err);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("timeseries.csv"), std::string::npos);
  EXPECT_FALSE(fs::exists(html));
  // a run folder whose timeseries.csv is broken
  const fs::path bad = work / "bad";
  fs::create_directories(bad);
  const std::string path = std::string(FF_SOURCE_DIR) + "/scenarios/huang2003-fuzzy.yaml";
  write_run_provenance(bad.string(), path, {});
  std::ofstream(bad / "metrics.json") << "{}";
  std::ofstream(bad / "timeseries.csv") << "t,q1\n0,1\n0.1,x\n";
  r = run_cli("view '" + bad.string() + "' --out '" + html.string() + "'", err);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("timeseries.csv:3"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(html));
  // the bundle missing: one line, nothing written (a valid run folder)
  const fs::path good = work / "good";
  r = run_cli("run '" + path + "' --set simulation.duration=0.8 --out '" + good.string() + "'", err);
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_cli("view '" + good.string() + "' --out '" + html.string() + "'", err);
  const bool have_bundle = r.code == 0;
  if (have_bundle) EXPECT_TRUE(fs::exists(html));
  fs::remove(html);
  ::setenv("FUZZYFORCE_VIEWER_BUNDLE", (work / "no-bundle.js").c_str(), 1);
  r = run_cli("view '" + good.string() + "' --out '" + html.string() + "'", err);
  ::unsetenv("FUZZYFORCE_VIEWER_BUNDLE");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("bundle"), std::string::npos);
  EXPECT_FALSE(fs::exists(html));
  fs::remove_all(work);
}

namespace {

// the JSON of a page's ff-data element
JsonValue page_data(const fs::path& html) {
  const std::string page = slurp(html);
  const std::string open = "<script id=\"ff-data\" type=\"application/json\">";
  const std::size_t a = page.find(open);
  EXPECT_NE(a, std::string::npos);
  const std::size_t b = page.find("</script>", a);
  return parse_json(page.substr(a + open.size(), b - a - open.size()), html.string());
}

}  // namespace

TEST(SweepPage, TableAndFigureCarryTheResults) {
  const FakeBundle bundle;
  const fs::path dir = temp_dir("sweep");
  // two controllers, each missing one stiffness; a quoted field with a comma and a quote
  std::ofstream(dir / "results.csv")
      << "run,controller.type,contact.stiffness,margin,note\n"
         "0,impedance,1000,12,\"a, \"\"b\"\"\"\n"
         "1,impedance,10000,8,x\n"
         "2,fuzzy,1000,14,\n"
         "3,fuzzy,100000,9.5,\n";
  PlotSpec plot;
  plot.kind = PlotSpec::Kind::kLine;
  plot.metric = "margin";
  plot.label = "margin (N)";
  plot.x = "contact.stiffness";
  plot.log_x = true;
  plot.series = {"controller.type"};
  ASSERT_TRUE(write_sweep_html(plot, dir.string(), "s"));
  const JsonValue v = page_data(dir / "sweep.html");
  EXPECT_EQ(v.find("kind")->string, "sweep");
  // the table: every field as in the file
  const std::vector<std::vector<std::string>> want = {
      {"run", "controller.type", "contact.stiffness", "margin", "note"},
      {"0", "impedance", "1000", "12", "a, \"b\""},
      {"1", "impedance", "10000", "8", "x"},
      {"2", "fuzzy", "1000", "14", ""},
      {"3", "fuzzy", "100000", "9.5", ""}};
  std::vector<std::vector<std::string>> got(1);
  for (const auto& h : v.find("header")->array) got[0].push_back(h.string);
  for (const auto& r : v.find("rows")->array) {
    got.emplace_back();
    for (const auto& c : r.array) got.back().push_back(c.string);
  }
  EXPECT_EQ(got, want);
  // the figure: the union of the x values, one series per controller, null where a run is missing
  const auto& figs = v.find("figures")->array;
  ASSERT_EQ(figs.size(), 1u);
  const JsonValue& f = figs[0];
  EXPECT_EQ(f.find("x_label")->string, "contact.stiffness");
  ASSERT_NE(f.find("log_x"), nullptr);
  EXPECT_TRUE(f.find("log_x")->boolean);
  std::vector<double> t;
  for (const auto& x : f.find("t")->array) t.push_back(x.number);
  EXPECT_EQ(t, (std::vector<double>{1000, 10000, 100000}));
  std::map<std::string, std::vector<std::string>> series;  // values as text: "null" when missing
  for (const auto& s : f.find("series")->array) {
    for (const auto& x : s.find("values")->array) {
      series[s.find("label")->string].push_back(x.kind == JsonValue::Kind::kNull ? "null" : fmt::format("{}", x.number));
    }
  }
  EXPECT_EQ(series, (std::map<std::string, std::vector<std::string>>{
                        {"controller.type = fuzzy", {"14", "null", "9.5"}},
                        {"controller.type = impedance", {"12", "8", "null"}}}));
  // a logarithmic x axis needs x > 0: with an x of 0 the page's axis is linear
  std::ofstream(dir / "results.csv") << "run,controller.type,contact.stiffness,margin,note\n"
                                        "0,impedance,0,12,\n1,impedance,10,8,\n";
  ASSERT_TRUE(write_sweep_html(plot, dir.string(), "s"));
  EXPECT_FALSE(page_data(dir / "sweep.html").find("figures")->array[0].find("log_x")->boolean);
  fs::remove_all(dir);
}

TEST(SweepPage, NothingWithoutABundle) {
  const fs::path dir = temp_dir("sweep_nobundle");
  std::ofstream(dir / "results.csv") << "run,m\n0,1\n";
  ::setenv("FUZZYFORCE_VIEWER_BUNDLE", (dir / "missing.js").c_str(), 1);
  PlotSpec plot;
  const bool wrote = write_sweep_html(plot, dir.string(), "s");
  ::unsetenv("FUZZYFORCE_VIEWER_BUNDLE");
  // a $FUZZYFORCE_VIEWER_BUNDLE that names no file is "no bundle": skipped, nothing written
  EXPECT_FALSE(wrote);
  EXPECT_FALSE(fs::exists(dir / "sweep.html"));
  fs::remove_all(dir);
}
