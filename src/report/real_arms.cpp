#include "fuzzyforce/report/real_arms.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>

#include "fuzzyforce/core/error.hpp"
#include "fuzzyforce/core/parallel.hpp"
#include "fuzzyforce/io/process.hpp"
#include "fuzzyforce/io/recorder.hpp"
#include "fuzzyforce/model/build.hpp"
#include "fuzzyforce/model/robot_model.hpp"
#include "fuzzyforce/report/figures.hpp"
#include "fuzzyforce/report/study.hpp"
#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/margin.hpp"
#include "fuzzyforce/sim/run.hpp"
#include "fuzzyforce/sim/simulator.hpp"

namespace fs = std::filesystem;

namespace fuzzyforce {

namespace {

const char* task_name(TaskKind k) {
  return k == TaskKind::kPlanar ? "planar" : k == TaskKind::kPosition ? "position" : "pose";
}

std::string run_folder(const std::string& arm, const std::string& ctrl, const std::string& v) {
  return fmt::format("arms/{}/{}_{}", arm, ctrl, v);
}

// the state of the shipped run at the pulse's start: 1 / m_app along n there
double inverse_apparent_mass_at_pulse(const Scenario& sc) {
  Simulator sim(sc);
  const double start = sc.disturbances.at(0).start;
  const double dt = sc.simulation.dt;
  const auto before_pulse = [&](const Simulator& s) { return s.sample().t < start - 0.5 * dt; };
  if (before_pulse(sim) &&
      step_until(sim, sim.total_steps(), nullptr, before_pulse) != Status::kOk) {
    throw std::runtime_error(fmt::format("on real arms: the run of {} failed before its pulse: {}",
                                         sc.source, sim.failure()));
  }
  return inverse_apparent_mass(sim);
}

// the 1-based gnuplot column of `name` in a run's timeseries.csv (read from its header)
int csv_column(const std::string& file, const std::string& name) {
  std::ifstream in(file);
  std::string header;
  if (!std::getline(in, header)) throw std::runtime_error(file + ": cannot read its header");
  int col = 1;
  std::size_t pos = 0;
  for (;;) {
    const std::size_t end = header.find(',', pos);
    if (header.substr(pos, end == std::string::npos ? std::string::npos : end - pos) == name) {
      return col;
    }
    if (end == std::string::npos) break;
    pos = end + 1;
    ++col;
  }
  throw std::runtime_error(fmt::format("{}: no column {}", file, name));
}

// the environment of the figures: the scenario's own contact when it is one of the variants
const ContactVariant& figure_variant_of(const RealArmsData& d, const RealArm& arm) {
  if (const ContactVariant* v = shipped_variant(d.variants, arm.fuzzy.contact)) return *v;
  return d.variants.at(0);
}

// force, tangential error and orientation error against time, both controllers, one figure
std::vector<std::string> make_arm_figures(const RealArmsData& d) {
  std::string script =
      "# written by fuzzyforce reproduce huang2003 (On real arms); rerun with: gnuplot "
      "figures_arms.gp\n";
  std::vector<std::string> names;
  for (const RealArm& arm : d.arms) {
    if (arm.task == "planar") continue;  // the paper's arm: its figures are the report's own
    const ContactVariant& v = figure_variant_of(d, arm);
    const std::string name = fmt::format("arms_{}", arm.name);
    // files: as gnuplot reads them from out_dir; paths: to read their headers from here
    std::string files[2], paths[2];
    for (int c = 0; c < 2; ++c) {
      files[c] = "runs/" + run_folder(arm.name, c == 0 ? "impedance" : "fuzzy", v.key) +
                 "/timeseries.csv";
      paths[c] = (fs::path(d.out_dir) / files[c]).string();
    }
    // each file's own columns (the controllers record different signals)
    struct Cols {
      std::string t, fn, et, rot;
    } col[2];
    for (int c = 0; c < 2; ++c) {
      const auto n = [&](const char* name) { return csv_column(paths[c], name); };
      // |e - (e.n) n| = sqrt(|e|^2 - (e.n)^2), in mm
      const std::string e2 =
          fmt::format("(${0}**2+${1}**2+${2}**2-(${0}*${3}+${1}*${4}+${2}*${5})**2)", n("ex"),
                      n("ey"), n("ez"), n("nx"), n("ny"), n("nz"));
      col[c] = {std::to_string(n("t")), std::to_string(n("fn")),
                fmt::format("(1e3*sqrt({0} > 0 ? {0} : 0))", e2),
                arm.task == "pose" ? fmt::format("(${}*180/pi)", n("rot_err")) : std::string()};
    }
    const double T = arm.fuzzy.simulation.duration;
    const std::string title =
        fmt::format("{} ({} joints, {} task, {}), {}", arm.name, arm.dof, arm.task, arm.surface,
                    contact_title(v));
    std::string body = fmt::format(
        "set multiplot layout 3,1 title '{}'\nset xrange [0:{}]\n"
        "set ylabel 'f_n (N)'\nplot '{}' u {}:{} w l lw 1.5 t 'impedance', '{}' u {}:{} w l lw 1.5 "
        "t 'fuzzy', {} w l dt 2 lc 'gray' t 'f_dm', 0 w l lc 'black' t '0'\n"
        "set ylabel 'tangential error (mm)'\nplot '{}' u {}:{} w l lw 1.5 t 'impedance', '{}' u "
        "{}:{} w l lw 1.5 t 'fuzzy'\n",
        title, T, files[0], col[0].t, col[0].fn, files[1], col[1].t, col[1].fn,
        arm.fuzzy.force.desired, files[0], col[0].t, col[0].et, files[1], col[1].t, col[1].et);
    if (arm.task == "pose") {
      body += fmt::format(
          "set xlabel 't (s)'\nset ylabel 'orientation error (deg)'\nplot '{}' u {}:{} "
          "w l lw 1.5 t 'impedance', '{}' u {}:{} w l lw 1.5 t 'fuzzy'\n",
          files[0], col[0].t, col[0].rot, files[1], col[1].t, col[1].rot);
    } else {
      body += "set xlabel 't (s)'\nset ylabel 'orientation error'\nset label 1 'a position task: "
              "the orientation is free' at graph 0.3,0.5\nplot NaN notitle\nunset label 1\n";
    }
    body += "unset multiplot\n";
    script += fmt::format(
        "reset\nset datafile separator ','\nset grid\nset key top right box opaque\n"
        "{}set output '{}.png'\n{}unset output\n",
        gnuplot_terminal("pngcairo", "size 1000,900 font ',10'"), name, body);
    names.push_back(name);
  }
  const GnuplotRun run = run_gnuplot(d.out_dir, "figures_arms.gp", script, "figures_arms.log");
  if (!run.ok) throw std::runtime_error(run.message);
  return names;
}

}  // namespace

double inverse_apparent_mass(const Simulator& sim) {
  const RobotModel& m = sim.plant();
  RobotData d = make_data(m);
  m.compute(sim.sample().q, sim.sample().dq, d);
  const int p = position_rows(m.task_dim());
  const Eigen::MatrixXd Jp = d.J.topRows(p);
  const Eigen::MatrixXd M = d.M;
  const Eigen::VectorXd n = sim.sample().normal.head(p);
  const Eigen::VectorXd JTn = Jp.transpose() * n;
  return JTn.dot(M.llt().solve(JTn));
}

const RealArmCell* find_cell(const RealArmsData& d, const std::string& arm,
                             const std::string& controller, const std::string& variant) {
  for (const auto& c : d.cells) {
    if (c.arm == arm && c.controller == controller && c.variant == variant) return &c;
  }
  return nullptr;
}

RealArmsData real_arms_study(const RealArmsOptions& opt) {
  namespace st = huang2003;
  if (opt.figures) require_gnuplot("--no-figures");
  const Scenario paper_imp = load_scenario(opt.scenario_dir + "/huang2003-impedance.yaml");
  RealArmsData d;
  d.out_dir = opt.out_dir;
  for (const std::string& name : opt.scenarios) {
    RealArm a;
    a.name = name;
    a.fuzzy = load_scenario(opt.scenario_dir + "/" + name + ".yaml");
    if (a.fuzzy.disturbances.empty()) {
      throw std::runtime_error(a.fuzzy.source + ": on real arms needs a scenario with a pulse");
    }
    for (auto& dist : a.fuzzy.disturbances) dist.direction = st::main_direction().dir;
    a.impedance = a.fuzzy;
    a.impedance.controller.type = ControllerType::kImpedance;
    a.impedance.controller.damping = paper_imp.controller.damping;
    a.impedance.controller.stiffness = paper_imp.controller.stiffness;
    a.dof = make_robot(a.fuzzy.robot)->dof();
    a.task = a.fuzzy.robot.type == "urdf" ? task_name(a.fuzzy.robot.task) : "planar";
    a.surface = a.fuzzy.surface.type;
    d.arms.push_back(std::move(a));
  }
  // the environments of the paper's study, with each workpiece's own contact settings
  d.variants = huang2003_contact_variants(paper_imp.contact);

  struct Job {
    RealArmCell cell;
    Scenario sc;
  };
  std::vector<Job> jobs;
  for (const RealArm& a : d.arms) {
    for (const auto* base : {&a.impedance, &a.fuzzy}) {
      for (const ContactVariant& v : huang2003_contact_variants(a.fuzzy.contact)) {
        Job j;
        j.cell.arm = a.name;
        j.cell.controller = base == &a.impedance ? "impedance" : "fuzzy";
        j.cell.variant = v.key;
        j.cell.run = run_folder(a.name, j.cell.controller, v.key);
        j.sc = *base;
        j.sc.contact = v.spec;
        try {
          Simulator probe(j.sc);  // a scenario the simulator refuses is a skipped cell
        } catch (const ScenarioError& e) {
          // the reason without the scenario file's path (the cell names the scenario)
          std::string why = e.what();
          const std::string prefix = j.sc.source + ": ";
          if (why.rfind(prefix, 0) == 0) why.erase(0, prefix.size());
          j.cell.skipped = why;
        }
        jobs.push_back(std::move(j));
      }
    }
  }
  std::vector<double> inv_m(d.arms.size(), 0.0);
  // one task list: the full runs, the margins, the apparent mass at each arm's pulse
  const std::size_t n_jobs = jobs.size();
  tracked_parallel_for(2 * n_jobs + d.arms.size(), opt.jobs, opt.progress, "real arms",
                       [&](std::size_t i) {
    if (i < 2 * n_jobs && !jobs[i % n_jobs].cell.skipped.empty()) return;
    if (i < n_jobs) {
      const std::string dir = (fs::path(opt.out_dir) / "runs" / jobs[i].cell.run).string();
      fs::create_directories(dir);
      RunOptions ro;
      ro.out_dir = dir;
      jobs[i].cell.metrics = run_scenario(jobs[i].sc, ro);
    } else if (i < 2 * n_jobs) {
      jobs[i - n_jobs].cell.margin = contact_margin(jobs[i - n_jobs].sc);
    } else {
      inv_m[i - 2 * n_jobs] = inverse_apparent_mass_at_pulse(d.arms[i - 2 * n_jobs].fuzzy);
    }
  });
  for (std::size_t i = 0; i < d.arms.size(); ++i) {
    RealArm& a = d.arms[i];
    a.inv_apparent_mass = inv_m[i];
    a.closed_form_margin = a.fuzzy.force.desired / (a.fuzzy.controller.inertia * inv_m[i]);
  }
  for (auto& j : jobs) d.cells.push_back(std::move(j.cell));
  if (opt.figures) d.figures = make_arm_figures(d);
  return d;
}

std::string real_arms_markdown(const RealArmsData& d) {
  if (d.arms.empty()) return {};
  const RealArm& first = d.arms.front();
  const auto& dist = first.fuzzy.disturbances.at(0);
  std::string md = "## On real arms\n\n";
  md += fmt::format(
      "The paper's two controllers on the shipped 3-D scenarios: URDF arms with a position or "
      "pose task, in Khatib's operational space (Lambda, mu, p of the task; the null-space pull "
      "toward `initial.q_rest` on a redundant arm; the orientation impedance on a pose task), "
      "against 3-D workpieces, plus the paper's own arm read from URDF (`huang2003-urdf`, the "
      "general path). Each scenario runs as shipped (fuzzy unidirectional, Rule Set 2) and with "
      "the fixed impedance of the paper's study (d_m = {}, k_m = {}, the same m_m), under every "
      "environment of the study, with its printed pulse ({} N for {} s at t = {} s) along the "
      "outward normal. The claims are judged by the same criteria as above, the margins by the "
      "same bisection. Run folders: `DIR/runs/arms/<scenario>/`.\n\n",
      first.impedance.controller.damping, first.impedance.controller.stiffness, dist.magnitude,
      dist.duration, dist.start);

  md += "### The arms\n\n";
  md +=
      "| scenario | joints | task | workpiece | f_dm (N) | m_m (kg) | n^T Lambda^-1 n at the "
      "pulse (1/kg) | apparent mass m_app (kg) | closed-form rigid margin f_dm m_app / m_m (N) "
      "|\n|---|---|---|---|---|---|---|---|---|\n";
  for (const RealArm& a : d.arms) {
    md += fmt::format("| `{}` | {} | {} | {} | {} | {} | {:.4g} | {:.4g} | {:.4g} |\n", a.name,
                      a.dof, a.task, a.surface, a.fuzzy.force.desired, a.fuzzy.controller.inertia,
                      a.inv_apparent_mass, 1.0 / a.inv_apparent_mass, a.closed_form_margin);
  }
  md +=
      "\nThe closed form generalises the rigid rows' explanation above: eq. 7 in operational "
      "space makes the task acceleration w + Lambda^-1 f~ for a pulse f~ that the sensor does "
      "not see, and on a rigid surface the constraint holds n^T r_ddot, so the pulse F n lowers "
      "the normal force by m_m (n^T Lambda^-1 n) F, whatever d_m and k_m are; n^T Lambda^-1 n is "
      "n^T J_p M^-1 J_p^T n at the state of the shipped run at the pulse's start (simulated, "
      "its own contact).\n\n";

  // claims
  const auto& names = claim_names();
  md += "### Claims of Section 4 on each arm (outward pulse)\n\n| scenario | environment |";
  for (std::size_t i = 0; i < names.size(); ++i) md += fmt::format(" {} |", i + 1);
  md += "\n|---|---|";
  for (std::size_t i = 0; i < names.size(); ++i) md += "---|";
  md += "\n";
  std::vector<int> holds(names.size(), 0);
  int columns = 0;
  for (const RealArm& a : d.arms) {
    for (const ContactVariant& v : d.variants) {
      const RealArmCell* ci = find_cell(d, a.name, "impedance", v.key);
      const RealArmCell* cf = find_cell(d, a.name, "fuzzy", v.key);
      if (ci == nullptr || cf == nullptr || !ci->skipped.empty() || !cf->skipped.empty()) continue;
      const ClaimsColumn col = judge_claims(v.key, ci->metrics, cf->metrics,
                                            a.fuzzy.controller.fuzzy, dist.start);
      md += fmt::format("| `{}` | {} |", a.name, contact_title(v));
      for (std::size_t i = 0; i < col.cells.size(); ++i) {
        md += fmt::format(" {} |", col.cells[i].holds ? "holds" : "does not hold");
        holds[i] += col.cells[i].holds ? 1 : 0;
      }
      md += "\n";
      ++columns;
    }
  }
  md += "\nClaims: ";
  for (std::size_t i = 0; i < names.size(); ++i) {
    md += fmt::format("({}) {}{}", i + 1, names[i], i + 1 < names.size() ? "; " : ".");
  }
  md += " Of the " + std::to_string(columns) + " arm-environment pairs, the claims hold in ";
  for (std::size_t i = 0; i < names.size(); ++i) {
    md += fmt::format("{} ({}){}", holds[i], i + 1, i + 1 < names.size() ? ", " : ".\n\n");
  }

  // margins
  md += "### Contact-retention margins on each arm (N)\n\n| scenario |";
  for (const ContactVariant& v : d.variants) md += fmt::format(" {}: impedance / fuzzy |", contact_title(v));
  md += " rigid closed form | rigid unilateral: bisection / closed form |\n|---|";
  for (std::size_t i = 0; i <= d.variants.size() + 1; ++i) md += "---|";
  md += "\n";
  double worst_ctrl = 0.0;
  std::string worst_ctrl_at;
  // bisection / closed form on rigid unilateral contact (impedance), per arm
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  std::string lo_at, hi_at;
  std::vector<std::string> ratio_cells;
  for (const RealArm& a : d.arms) {
    md += fmt::format("| `{}` |", a.name);
    std::string ratio = "-";
    for (const ContactVariant& v : d.variants) {
      const RealArmCell* ci = find_cell(d, a.name, "impedance", v.key);
      const RealArmCell* cf = find_cell(d, a.name, "fuzzy", v.key);
      const auto cell = [](const RealArmCell* c) {
        return c == nullptr || !c->skipped.empty() ? std::string("-") : format_margin(c->margin);
      };
      md += fmt::format(" {} / {} |", cell(ci), cell(cf));
      if (ci == nullptr || cf == nullptr || !ci->skipped.empty() || !cf->skipped.empty()) continue;
      const bool usable_i = ci->margin.bracketed && !ci->margin.opens_without_disturbance;
      const bool usable_f = cf->margin.bracketed && !cf->margin.opens_without_disturbance;
      if (v.spec.model == ContactModelType::kRigidUnilateral && usable_i) {
        const double r = ci->margin.margin / a.closed_form_margin;
        ratio = fmt::format("{:.3f}", r);
        if (r < lo) lo = r, lo_at = a.name;
        if (r > hi) hi = r, hi_at = a.name;
      }
      if (usable_i && usable_f && ci->margin.margin > 0.0) {
        const double dev = std::abs(cf->margin.margin / ci->margin.margin - 1.0);
        if (dev > worst_ctrl) {
          worst_ctrl = dev;
          worst_ctrl_at = fmt::format("`{}`, {}", a.name, contact_title(v));
        }
      }
    }
    md += fmt::format(" {:.4g} | {} |\n", a.closed_form_margin, ratio);
  }
  // where the tool lags its reference most (the closed form's neglected terms)
  double lag = 0.0;
  std::string lag_at;
  for (const RealArm& a : d.arms) {
    const RealArmCell* c = find_cell(d, a.name, "impedance", figure_variant_of(d, a).key);
    if (c != nullptr && c->metrics.max_tangential_error_m > lag) {
      lag = c->metrics.max_tangential_error_m;
      lag_at = a.name;
    }
  }
  const MarginOptions mo{};
  std::vector<std::string> skipped;
  for (const RealArmCell& c : d.cells) {
    if (c.controller == "impedance" && !c.skipped.empty()) {
      skipped.push_back(fmt::format("`{}` under {}: {}", c.arm, c.variant, c.skipped));
    }
  }
  if (!skipped.empty()) {
    md += "\nNot simulated (\"-\", both controllers): " + fmt::format("{}", fmt::join(skipped, "; ")) +
          ".\n";
  }
  md += fmt::format("\nBisection to {} % as above.", 100.0 * mo.rel_tol);
  if (hi > 0.0) {
    md += fmt::format(
        " On rigid unilateral contact the bisected impedance margin is {:.3f} to {:.3f} times the "
        "closed form f_dm m_app / m_m (`{}` and `{}`). The closed form is first order: it leaves "
        "out n^T (d_m e_dot + k_m e) and m_m n^T (r_ddot_d - r_ddot), small on the paper's circle "
        "where the tool stays on its reference, and not small where the tool lags it: the largest "
        "tangential error in the scenarios' own environments is {:.3g} mm (`{}`, fixed "
        "impedance).",
        lo, hi, lo_at, hi_at, 1e3 * lag, lag_at);
  }
  md += fmt::format(
      " The fuzzy margin is within {:.1f} % of the impedance one on every arm and environment "
      "(largest gap: {}): on real arms as on the paper's, the fuzzy tuning of d_m and k_m does not "
      "move the margin; the arm's apparent mass along the normal and m_m do.\n\n",
      100.0 * worst_ctrl, worst_ctrl_at.empty() ? "-" : worst_ctrl_at);

  // metrics of the shipped environment
  md +=
      "### Metrics in each scenario's own environment (printed pulse)\n\n| scenario | controller | "
      "separations | min f_n after the pulse (N) | RMS force error (N) | max tangential error "
      "(mm) | max orientation error (deg) | friction work (J) | peak torque (N m) |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (const RealArm& a : d.arms) {
    const ContactVariant& v = figure_variant_of(d, a);
    for (const char* ctrl : {"impedance", "fuzzy"}) {
      const RealArmCell* c = find_cell(d, a.name, ctrl, v.key);
      if (c == nullptr || !c->skipped.empty()) continue;
      const Metrics& m = c->metrics;
      md += fmt::format("| `{}` ({}) | {} | {} | {:.4g} | {:.4g} | {:.3g} | {} | {:.3g} | {:.4g} |\n",
                        a.name, contact_title(v), ctrl, m.separations,
                        m.min_normal_force_after_disturbance_N, m.rms_force_error_N,
                        1e3 * m.max_tangential_error_m,
                        a.task == "pose" ? fmt::format("{:.3g}", m.max_orientation_error_rad *
                                                                     180.0 / M_PI)
                                         : std::string("-"),
                        m.friction_work_J, m.max_abs_torque_Nm);
      if (!m.ok) md += fmt::format("|  | failed: {} | | | | | | | |\n", m.failure);
    }
  }
  md += "\n";
  for (const std::string& f : d.figures) {
    md += fmt::format("### {}\n\n![{}]({}.png)\n\n", f.substr(5), f, f);
  }
  return md;
}

}  // namespace fuzzyforce
