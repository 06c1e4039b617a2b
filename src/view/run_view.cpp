// the page of one run: timeseries read back, link frames from the plant model, surface
// geometry for drawing, decimated plots, metrics and the scenario text
#include "fuzzyforce/view/run_view.hpp"

#include "surface_view.hpp"

#include <console_bridge/console.h>
#include <fmt/format.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>

#include "fuzzyforce/contact/registry.hpp"
#include "fuzzyforce/geometry/build.hpp"
#include "fuzzyforce/io/recorder.hpp"
#include "fuzzyforce/model/build.hpp"
#include "fuzzyforce/model/planar_2link.hpp"
#include "fuzzyforce/model/urdf.hpp"
#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/supervisor.hpp"
#include "fuzzyforce/view/decimate.hpp"
#include "fuzzyforce/view/html.hpp"
#include "fuzzyforce/view/json.hpp"
#include "fuzzyforce/view/plot.hpp"

namespace fuzzyforce::view {

namespace fs = std::filesystem;
using detail::append_point;
using detail::Box;
using detail::surface_json;

namespace {

constexpr std::size_t kPlotPoints = 12000;   // per plot; the paper's 10 s run (10001 rows) is exact
constexpr std::size_t kFrames2d = 1500;      // animation frames, planar arms
constexpr std::size_t kFrames3d = 800;       // animation frames, spatial arms

double parse_double(std::string_view s, bool& ok) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  ok = ec == std::errc() && end == s.data() + s.size();
  if (!ok && (s == "nan" || s == "-nan")) {
    ok = true;
    v = std::nan("");
  } else if (!ok && (s == "inf" || s == "-inf")) {
    ok = true;
    v = s[0] == '-' ? -HUGE_VAL : HUGE_VAL;
  }
  return v;
}

}  // namespace

const std::vector<double>* RunTable::column(const std::string& name) const {
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c] == name) return &values[c];
  }
  return nullptr;
}

RunTable read_timeseries(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(fmt::format("{}: cannot read", path));
  RunTable t;
  std::string line;
  std::size_t lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (lineno == 1) {
      for (std::size_t a = 0;;) {
        const std::size_t b = line.find(',', a);
        t.columns.push_back(line.substr(a, b == std::string::npos ? std::string::npos : b - a));
        if (b == std::string::npos) break;
        a = b + 1;
      }
      if (t.columns.empty() || t.columns[0] != "t") {
        throw std::invalid_argument(fmt::format(
            "{}:1: expected the header of a timeseries.csv (t,...), found '{}'", path,
            line.substr(0, 40)));
      }
      t.values.resize(t.columns.size());
      continue;
    }
    if (line.empty()) continue;
    std::size_t c = 0, a = 0;
    for (;; ++c) {
      const std::size_t b = line.find(',', a);
      const std::string_view field =
          std::string_view(line).substr(a, b == std::string::npos ? std::string::npos : b - a);
      if (c >= t.columns.size()) break;
      bool ok = false;
      const double v = parse_double(field, ok);
      if (!ok) {
        throw std::invalid_argument(fmt::format("{}:{}: {}: expected a number, found '{}'", path,
                                                lineno, t.columns[c], field));
      }
      t.values[c].push_back(v);
      if (b == std::string::npos) {
        ++c;
        break;
      }
      a = b + 1;
    }
    if (c != t.columns.size()) {
      throw std::invalid_argument(fmt::format("{}:{}: expected {} fields, found {}", path, lineno,
                                              t.columns.size(), c));
    }
  }
  if (t.columns.empty()) {
    throw std::invalid_argument(fmt::format("{}: expected a header line, found an empty file", path));
  }
  return t;
}

namespace {

Eigen::Isometry3d to_isometry(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = t;
  return X;
}

Eigen::Isometry3d urdf_pose(const urdf::Pose& p) {
  const Eigen::Quaterniond q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  return to_isometry(q.normalized().toRotationMatrix(),
                     Eigen::Vector3d(p.position.x, p.position.y, p.position.z));
}

}  // namespace

ArmDrawing::ArmDrawing(const RobotSpec& spec) {
  if (spec.type == "planar_2link") {
    const Planar2LinkParams p = planar_2link_params(spec);
    dof_ = 2;
    names_ = {"base", "link1", "link2", "tool"};
    steps_.resize(4);
    steps_[1].q = 0;
    steps_[2].q = 1;
    steps_[2].origin.translation() = Eigen::Vector3d(p.l[0], 0.0, 0.0);
    steps_[3].origin.translation() = Eigen::Vector3d(p.l[1], 0.0, 0.0);
    return;
  }
  if (spec.type != "urdf") {
    throw std::invalid_argument(
        fmt::format("robot.type: expected planar_2link or urdf, found '{}'", spec.type));
  }
  static std::once_flag quiet;
  std::call_once(quiet, [] { console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE); });
  const UrdfChainOptions opt = urdf_chain_options(spec);
  std::ifstream in(spec.file);
  if (!in) throw std::invalid_argument(fmt::format("{}: cannot read the URDF", spec.file));
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model || !model->getLink(opt.base) || !model->getLink(opt.tip)) {
    throw std::invalid_argument(fmt::format("{}: expected a URDF with links {} and {}", spec.file,
                                            opt.base, opt.tip));
  }
  std::vector<urdf::JointConstSharedPtr> path;
  for (urdf::LinkConstSharedPtr link = model->getLink(opt.tip); link->name != opt.base;) {
    if (!link->parent_joint) {
      throw std::invalid_argument(
          fmt::format("{}: robot.base '{}' is no ancestor of robot.tip", spec.file, opt.base));
    }
    path.push_back(link->parent_joint);
    link = model->getLink(link->parent_joint->parent_link_name);
  }
  std::reverse(path.begin(), path.end());
  const auto add_visuals = [&](const urdf::Link& link, std::size_t frame) {
    for (const auto& v : link.visual_array) {
      if (!v || !v->geometry) continue;
      LinkVisual lv;
      lv.frame = frame;
      lv.origin = urdf_pose(v->origin);
      switch (v->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& b = static_cast<const urdf::Box&>(*v->geometry);
          lv.type = "box";
          lv.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& c = static_cast<const urdf::Cylinder&>(*v->geometry);
          lv.type = "cylinder";
          lv.size = Eigen::Vector3d(c.radius, c.length, 0.0);
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto& s = static_cast<const urdf::Sphere&>(*v->geometry);
          lv.type = "sphere";
          lv.size = Eigen::Vector3d(s.radius, 0.0, 0.0);
          break;
        }
        default: continue;  // meshes: not drawn
      }
      visuals_.push_back(lv);
    }
  };
  names_.push_back(opt.base);
  steps_.emplace_back();
  add_visuals(*model->getLink(opt.base), 0);
  for (const auto& j : path) {
    Step s;
    s.origin = urdf_pose(j->parent_to_joint_origin_transform);
    if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS ||
        j->type == urdf::Joint::PRISMATIC) {
      s.q = dof_++;
      s.prismatic = j->type == urdf::Joint::PRISMATIC;
      s.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z).normalized();
    }
    names_.push_back(j->child_link_name);
    steps_.push_back(s);
    add_visuals(*model->getLink(j->child_link_name), names_.size() - 1);
  }
  Step tool;
  tool.origin = to_isometry(opt.tool.R, opt.tool.t);
  names_.push_back("tool");
  steps_.push_back(tool);
}

void ArmDrawing::frames(const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& out) const {
  out.resize(steps_.size());
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    const Step& s = steps_[i];
    X = X * s.origin;
    if (s.q >= 0) {
      const double v = q[s.q];
      if (s.prismatic) {
        X.translate(v * s.axis);
      } else {
        X.rotate(Eigen::AngleAxisd(v, s.axis));
      }
    }
    out[i] = X;
  }
}

namespace {

// the task-space columns: 2 for a planar task, 3 for a spatial one (a pose's position rows)
struct Axes {
  int n = 2;
  std::vector<const std::vector<double>*> x, xd, f, e;
};

Axes task_axes(const RunTable& ts, const std::string& where) {
  Axes a;
  a.n = ts.column("z") != nullptr ? 3 : 2;
  const char* names[] = {"x", "y", "z"};
  for (int i = 0; i < a.n; ++i) {
    const std::string n = names[i];
    for (auto [list, name] : {std::pair{&a.x, n}, {&a.xd, n + "d"}, {&a.f, "f" + n}, {&a.e, "e" + n}}) {
      const auto* c = ts.column(name);
      if (c == nullptr) {
        throw std::invalid_argument(
            fmt::format("{}: expected a column '{}' in timeseries.csv, found none", where, name));
      }
      list->push_back(c);
    }
  }
  return a;
}

const std::vector<double>& need(const RunTable& ts, const std::string& name,
                                const std::string& where) {
  const auto* c = ts.column(name);
  if (c == nullptr) {
    throw std::invalid_argument(
        fmt::format("{}: expected a column '{}' in timeseries.csv, found none", where, name));
  }
  return *c;
}

std::string metrics_rows(const std::string& text) {
  std::string out = "[";
  if (text.empty()) return out + "]";
  const JsonValue m = parse_json(text, "metrics.json");
  for (const auto& [k, v] : m.object) {
    std::string value;
    if (v.kind == JsonValue::Kind::kNumber) value = fmt::format("{:.6g}", v.number);
    else if (v.kind == JsonValue::Kind::kString) value = v.string;
    else if (v.kind == JsonValue::Kind::kBool) value = v.boolean ? "true" : "false";
    else if (v.kind == JsonValue::Kind::kArray) value = fmt::format("{} entries", v.array.size());
    else continue;
    if (out.size() > 1) out += ',';
    // appended piece by piece: `"[" + std::string&&` trips GCC 12's -Wrestrict (a false positive)
    out += '[';
    out += json_string(k);
    out += ',';
    out += json_string(value);
    out += ']';
  }
  return out + "]";
}

}  // namespace

std::string run_view_json(const Scenario& sc, const RunTable& ts, const std::string& metrics_json,
                          const std::string& scenario_text, const std::string& title) {
  const std::string where = sc.source.empty() ? sc.name : sc.source;
  const std::size_t n = ts.rows();
  if (n == 0) throw std::invalid_argument(fmt::format("{}: timeseries.csv holds no rows", where));
  const Axes ax = task_axes(ts, where);
  const ArmDrawing arm(sc.plant.type.empty() ? sc.robot : sc.plant);
  std::vector<const std::vector<double>*> q, tau;
  for (int i = 1; i <= arm.dof(); ++i) {
    q.push_back(&need(ts, fmt::format("q{}", i), where));
    tau.push_back(&need(ts, fmt::format("tau{}", i), where));
  }
  const auto& t = need(ts, "t", where);
  const auto& fn = need(ts, "fn", where);

  // errors: |r_d - r| and its part tangential to the surface at the tool
  const auto surface = make_surface(sc.surface);
  SurfaceQuery sq = make_surface_query(surface->dim());
  VectorX p(surface->dim());
  std::vector<double> err(n), tan_err(n);
  for (std::size_t r = 0; r < n; ++r) {
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    for (int i = 0; i < ax.n; ++i) {
      e[i] = (*ax.e[static_cast<std::size_t>(i)])[r];
      p[i] = (*ax.x[static_cast<std::size_t>(i)])[r];
    }
    surface->query(p, sq);
    Eigen::Vector3d nrm = Eigen::Vector3d::Zero();
    for (int i = 0; i < ax.n; ++i) nrm[i] = sq.normal[i];
    err[r] = e.norm();
    tan_err[r] = (e - nrm.dot(e) * nrm).norm();
  }

  // animation frames
  const auto frames = even_rows(n, ax.n == 2 ? kFrames2d : kFrames3d);
  std::vector<Eigen::Isometry3d> X;
  Eigen::VectorXd qv(arm.dof());
  Box box;
  std::string fr = "[", tool = "[", ref = "[", force = "[", fmin = "[";
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const std::size_t r = frames[k];
    for (int i = 0; i < arm.dof(); ++i) qv[i] = (*q[static_cast<std::size_t>(i)])[r];
    arm.frames(qv, X);
    if (ax.n == 2) {
      for (const auto& f : X) append_point(fr, f.translation(), 2);
    } else {
      for (const auto& f : X) {
        const Eigen::Matrix3d R = f.linear();
        for (int a = 0; a < 3; ++a) {
          for (int b = 0; b < 3; ++b) {
            fr += fr.back() == '[' ? "" : ",";
            fr += json_number(R(a, b));
          }
        }
        append_point(fr, f.translation(), 3);
      }
    }
    Eigen::Vector3d x = Eigen::Vector3d::Zero(), xd = x, f = x;
    for (int i = 0; i < ax.n; ++i) {
      const auto u = static_cast<std::size_t>(i);
      x[i] = (*ax.x[u])[r];
      xd[i] = (*ax.xd[u])[r];
      f[i] = (*ax.f[u])[r];
    }
    box.add(x);
    box.add(xd);
    append_point(tool, x, ax.n);
    append_point(ref, xd, ax.n);
    append_point(force, f, ax.n);
    // the smallest fn since the previous frame: the path's colour shows a one-sample dip
    const std::size_t lo = k == 0 ? 0 : frames[k - 1] + 1;
    double m = fn[r];
    for (std::size_t i = lo; i <= r; ++i) m = std::min(m, fn[i]);
    fmin += fmin.size() > 1 ? "," : "";
    fmin += json_number(m);
  }
  fr += "]";
  tool += "]";
  ref += "]";
  force += "]";
  fmin += "]";

  std::string visuals = "[";
  for (const auto& v : arm.visuals()) {
    if (visuals.size() > 1) visuals += ',';
    const Eigen::Matrix3d R = v.origin.linear();
    std::vector<double> o;
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) o.push_back(R(a, b));
    }
    for (int a = 0; a < 3; ++a) o.push_back(v.origin.translation()[a]);
    visuals += fmt::format("{{\"frame\":{},\"type\":{},\"size\":{},\"origin\":{}}}", v.frame,
                           json_string(v.type),
                           json_numbers({v.size.x(), v.size.y(), v.size.z()}), json_numbers(o));
  }
  visuals += "]";
  std::string names = "[";
  for (const auto& nm : arm.frame_names()) names += (names.size() > 1 ? "," : "") + json_string(nm);
  names += "]";

  std::vector<PlotSeries> torques;
  for (int i = 0; i < arm.dof(); ++i) {
    torques.push_back({fmt::format("tau{}", i + 1), *tau[static_cast<std::size_t>(i)], ""});
  }
  std::string plots = "[";
  plots += plot_json("force", "Normal force", "N", t, {{"f_n", fn, ""}}, kPlotPoints,
                     {{"f_dm", sc.force.desired}, {"f_max", sc.force.max}, {"f_min", sc.force.min},
                      {"0", 0.0}});
  plots += ",";
  // errors in mm (the plots' unit per quantity: mm, N, N m)
  for (std::size_t r = 0; r < n; ++r) err[r] *= 1e3, tan_err[r] *= 1e3;
  plots += plot_json("error", "Position error", "mm", t,
                     {{"|r_d - r|", err, ""}, {"tangential", tan_err, ""}}, kPlotPoints, {});
  plots += ",";
  plots += plot_json("torque", "Joint torques", "N m", t, torques, kPlotPoints, {});
  plots += ",";
  plots += plot_json("impedance", "Target damping and stiffness", "", t,
                     {{"d_m (N s/m)", need(ts, "dm", where), "dm"},
                      {"k_m (N/m)", need(ts, "km", where), "km"}},
                     kPlotPoints, {});
  plots += ",";
  plots += plot_json("contact", "Contact state", "", t, {{"contact", need(ts, "contact", where), ""}},
                     kPlotPoints, {});
  plots += "]";

  std::string disturbances = "[";
  for (const auto& d : sc.disturbances) {
    if (disturbances.size() > 1) disturbances += ',';
    disturbances += fmt::format("[{},{}]", json_number(d.start), json_number(d.start + d.duration));
  }
  disturbances += "]";

  // the supervisor's phases (the column `phase`, only with phases:) as runs [t0, t1, phase]
  std::string phases = "[";
  if (const auto* ph = ts.column("phase"); ph != nullptr && n > 0) {
    std::size_t from = 0;
    for (std::size_t r = 1; r <= n; ++r) {
      if (r < n && (*ph)[r] == (*ph)[from]) continue;
      if (phases.size() > 1) phases += ',';
      phases += fmt::format("[{},{},{}]", json_number(t[from]), json_number(t[r < n ? r : n - 1]),
                            static_cast<long>((*ph)[from]));
      from = r;
    }
  }
  phases += "]";
  std::string phase_names = "[";
  for (const auto& nm : kPhaseNames) phase_names += (phase_names.size() > 1 ? "," : "") + json_string(std::string(nm));
  phase_names += "]";

  std::string out = "{";
  out += fmt::format("\"kind\":\"run\",\"title\":{},\"name\":{},\"space\":{},", json_string(title),
                     json_string(sc.name), ax.n);
  out += fmt::format("\"controller\":{},\"contact\":{},", json_string(controller_name(sc.controller)),
                     json_string(contact_name(sc.contact)));
  out += fmt::format("\"force\":{{\"desired\":{},\"max\":{},\"min\":{}}},",
                     json_number(sc.force.desired), json_number(sc.force.max),
                     json_number(sc.force.min));
  out += "\"disturbances\":" + disturbances + ",";
  out += "\"phases\":" + phases + ",\"phase_names\":" + phase_names + ",";
  out += "\"rows\":" + fmt::format("{}", n) + ",";
  out += "\"anim\":{\"t\":" + json_numbers(pick(t, frames)) + ",\"frames\":" + fr +
         ",\"frame_names\":" + names + ",\"tool\":" + tool + ",\"reference\":" + ref +
         ",\"force\":" + force + ",\"fn\":" + fmin + ",\"visuals\":" + visuals + "},";
  out += "\"surface\":" + surface_json(sc.surface, box) + ",";
  out += "\"plots\":" + plots + ",";
  out += "\"metrics\":" + metrics_rows(metrics_json) + ",";
  out += "\"scenario\":" + json_string(scenario_text) + ",";
  out += "\"scenario_source\":" + json_string(sc.source);
  out += "}";
  return out;
}

void write_run_view(const Scenario& sc, const std::string& scenario_text,
                    const std::string& run_dir, const std::string& out_html,
                    const std::string& title) {
  const fs::path dir(run_dir);
  const RunTable ts = read_timeseries((dir / "timeseries.csv").string());
  std::error_code ec;
  const std::string metrics = fs::exists(dir / "metrics.json", ec)
                                  ? read_text_file((dir / "metrics.json").string())
                                  : std::string();
  const std::string json = run_view_json(sc, ts, metrics, scenario_text, title);
  write_html_page(out_html, PageKind::kRun, title, json);
}

void write_run_provenance(const std::string& run_dir, const std::string& scenario_path,
                          const std::vector<std::string>& sets) {
  const fs::path dir(run_dir);
  write_file_atomic((dir / "scenario.yaml").string(), read_text_file(scenario_path));
  std::error_code ec;
  const fs::path abs = fs::absolute(scenario_path, ec);
  std::string json = fmt::format("{{\"scenario\":{},\"set\":[",
                                 json_string(ec ? scenario_path : abs.string()));
  for (std::size_t i = 0; i < sets.size(); ++i) {
    if (i > 0) json += ',';
    json += json_string(sets[i]);
  }
  write_file_atomic((dir / "run.json").string(), json + "]}\n");
}

std::string view_run_folder(const std::string& run_dir, const std::string& out_html) {
  const fs::path dir(run_dir);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw std::invalid_argument(fmt::format("{}: expected a run folder (fuzzyforce run SCENARIO "
                                            "--out DIR), found {}", run_dir,
                                            fs::exists(dir, ec) ? "a file" : "nothing"));
  }
  for (const char* f : {"timeseries.csv", "metrics.json", "run.json", "scenario.yaml"}) {
    if (!fs::is_regular_file(dir / f, ec)) {
      throw std::invalid_argument(fmt::format(
          "{}: expected a run folder written by `fuzzyforce run SCENARIO --out DIR`, found no {}",
          run_dir, f));
    }
  }
  // the bundle first: a missing bundle must not cost the reading of a long run
  viewer_bundle_path();
  const JsonValue run = parse_json(read_text_file((dir / "run.json").string()),
                                   (dir / "run.json").string());
  const JsonValue* path = run.find("scenario");
  if (path == nullptr || path->kind != JsonValue::Kind::kString) {
    throw std::invalid_argument(
        fmt::format("{}: scenario: expected the scenario's path, found none", (dir / "run.json").string()));
  }
  std::vector<Override> overrides;
  std::vector<std::string> sets;
  if (const JsonValue* s = run.find("set"); s != nullptr) {
    for (const auto& v : s->array) {
      sets.push_back(v.string);
      overrides.push_back(parse_override(v.string));
    }
  }
  const std::string copy = (dir / "scenario.yaml").string();
  const std::string text = read_text_file(copy);
  // the original (relative paths in it resolve against its folder) if it still reads the same,
  // else the copy
  const bool original = fs::is_regular_file(path->string, ec) && read_text_file(path->string) == text;
  const Scenario sc = load_scenario(original ? path->string : copy, overrides);
  const RunTable ts = read_timeseries((dir / "timeseries.csv").string());
  const std::string metrics = read_text_file((dir / "metrics.json").string());
  std::string title = sc.name;
  for (const auto& s : sets) title += " --set " + s;
  std::string shown = text;
  if (!sets.empty()) {
    shown += "\n# run with:";
    for (const auto& s : sets) shown += " --set " + s;
    shown += "\n";
  }
  const std::string json = run_view_json(sc, ts, metrics, shown, title);
  const std::string out = out_html.empty() ? (dir / "view.html").string() : out_html;
  write_html_page(out, PageKind::kRun, title, json);
  return out;
}

}  // namespace fuzzyforce::view
