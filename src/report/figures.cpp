#include "fuzzyforce/report/figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "fuzzyforce/io/process.hpp"
#include "fuzzyforce/report/study.hpp"
#include "fuzzyforce/sim/timeseries.hpp"

namespace fuzzyforce {

namespace {

// the 1-based gnuplot column of a timeseries.csv column of the paper's arm (2 joints, a planar
// task), looked up by name in the recorder's own column list
int column(std::string_view name) {
  static const std::vector<std::string> cols = timeseries_columns(2, 2, {});
  const auto it = std::find(cols.begin(), cols.end(), name);
  if (it == cols.end()) throw std::logic_error("figures: no timeseries column " + std::string(name));
  return static_cast<int>(it - cols.begin()) + 1;
}
const int kT = column("t"), kX = column("x"), kY = column("y"), kXd = column("xd"),
          kYd = column("yd"), kFn = column("fn"), kTau1 = column("tau1"), kTau2 = column("tau2"),
          kDm = column("dm");

struct Figure {
  std::string name;
  std::string body;  // gnuplot commands after the terminal and output are set
};

std::string csv(const std::string& run) { return fmt::format("'runs/{}/timeseries.csv'", run); }

}  // namespace

std::string figure_caption(const std::string& name) {
  if (name == "fig4_position_impedance") return "Fig. 4: position response, fixed impedance";
  if (name == "fig5_force_impedance") return "Fig. 5: force along the normal, fixed impedance";
  if (name == "fig6_torque_impedance") return "Fig. 6: joint torques, fixed impedance";
  if (name == "fig7_position_fuzzy") return "Fig. 7: position response, fuzzy";
  if (name == "fig8_force_fuzzy") return "Fig. 8: force along the normal, fuzzy";
  if (name == "fig9_torque_fuzzy") return "Fig. 9: joint torques, fuzzy";
  if (name == "fig10_dm_fuzzy") return "Fig. 10: impedance parameter d_m, fuzzy";
  if (name == "path") return "End-effector path over the circle, both controllers";
  if (name == "force_all_impedance") return "Normal force under every environment, impedance";
  if (name == "force_all_fuzzy") return "Normal force under every environment, fuzzy";
  return name;
}

std::vector<std::string> make_figures(const ReportData& rd) {
  namespace st = huang2003;
  const double f_dm = rd.fuzzy.force.desired, f_max = rd.fuzzy.force.max;
  const double T = rd.fuzzy.simulation.duration;
  // every figure shows the shipped scenarios' environment under the main disturbance direction
  const ContactVariant& fv = figure_variant(rd);
  const std::string env = contact_title(fv);
  const std::string dir = st::main_direction().key;
  const auto run_of = [&](const std::string& ctrl) { return st::run_name(ctrl, fv.key, dir); };
  std::vector<Figure> figs;
  const std::string common_t = fmt::format("set xrange [0:{}]\nset xlabel 't (s)'\n", T);
  for (const char* ctrl : {"impedance", "fuzzy"}) {
    const std::string run = run_of(ctrl);
    const auto& ic = rd.impedance.controller;
    const std::string title = std::string(ctrl) == "impedance"
                                  ? fmt::format("fixed impedance (m_m = {}, d_m = {}, k_m = {})",
                                                ic.inertia, ic.damping, ic.stiffness)
                                  : "fuzzy unidirectional (Rule Set 2)";
    const bool imp = std::string(ctrl) == "impedance";
    figs.push_back(
        {fmt::format("fig{}_position_{}", imp ? 4 : 7, ctrl),
         fmt::format("set title 'Position response, {}, {}'\n{}"
                     "set ylabel 'position (m)'\n"
                     "plot {} u {}:{} w l lw 2 t 'x', '' u {}:{} w l lw 2 t 'y', "
                     "'' u {}:{} w l dt 2 lw 2 t 'x_d', '' u {}:{} w l dt 2 lw 2 t 'y_d'\n",
                     title, env, common_t, csv(run), kT, kX, kT, kY, kT, kXd, kT, kYd)});
    figs.push_back({fmt::format("fig{}_force_{}", imp ? 5 : 8, ctrl),
                    fmt::format("set title 'Force along the outward normal, {}, {}'\n{}"
                                "set ylabel 'f_n (N)'\n"
                                "plot {} u {}:{} w l lw 2 t 'f_n', {} w l dt 2 lw 2 t 'f_dm', "
                                "{} w l dt 3 lw 2 t 'f_max', 0 w l lc 'black' t '0'\n",
                                title, env, common_t, csv(run), kT, kFn, f_dm, f_max)});
    figs.push_back({fmt::format("fig{}_torque_{}", imp ? 6 : 9, ctrl),
                    fmt::format("set title 'Joint torques, {}, {}'\n{}"
                                "set ylabel 'torque (N m)'\n"
                                "plot {} u {}:{} w l lw 2 t 'tau_1', '' u {}:{} w l lw 2 "
                                "t 'tau_2'\n",
                                title, env, common_t, csv(run), kT, kTau1, kT, kTau2)});
    std::string all = fmt::format(
        "set title 'Force along the outward normal under every environment, {}'\n{}"
        "set ylabel 'f_n (N)'\nplot ",
        title, common_t);
    for (std::size_t i = 0; i < rd.variants.size(); ++i) {
      const auto& v = rd.variants[i];
      all += fmt::format("{} u {}:{} w l lw 1.5 t '{}', ", csv(st::run_name(ctrl, v.key, dir)), kT,
                         kFn, v.label);
    }
    all += fmt::format("{} w l dt 2 lc 'gray' t 'f_dm', 0 w l lc 'black' t '0'\n", f_dm);
    figs.push_back({fmt::format("force_all_{}", ctrl), all});
  }
  // d_m under the shipped slopes and each slope of the grid (eq. 13-14)
  const auto& z = rd.fuzzy.controller.fuzzy;
  std::string dm = fmt::format(
      "set title 'Impedance parameter d_m, fuzzy unidirectional, {}'\n{}set ylabel 'd_m (N s/m)'\n"
      "plot {} u {}:{} w l lw 2 t 'd_m (k_p = k_n = {})'",
      env, common_t, csv(run_of("fuzzy")), kT, kDm,
      z.k_p == z.k_n ? fmt::format("{}", z.k_p) : fmt::format("{} / {}", z.k_p, z.k_n));
  for (double k : st::kSlopes) {
    dm += fmt::format(", {} u {}:{} w l lw 1.5 t 'd_m (k_p = k_n = {})'",
                      csv(st::slope_run_name(k, fv.key)), kT, kDm, k);
  }
  figs.push_back({"fig10_dm_fuzzy", dm + "\n"});
  const auto& s = rd.fuzzy.surface;
  figs.push_back(
      {"path", fmt::format("set title 'End-effector path, {}, {} pulse'\n"
                           "set size ratio -1\nset xlabel 'x (m)'\nset ylabel 'y (m)'\n"
                           "set parametric\nset trange [0:2*pi]\n"
                           "plot {}+{}*cos(t),{}+{}*sin(t) w l lc 'black' lw 1 t 'surface', "
                           "{} u {}:{} w l lw 2 t 'impedance', {} u {}:{} w l lw 2 dt 2 t "
                           "'fuzzy'\nunset parametric\n",
                           env, dir, s.center[0], s.radius, s.center[1], s.radius,
                           csv(run_of("impedance")), kX, kY, csv(run_of("fuzzy")), kX, kY)});

  std::string script =
      "# written by fuzzyforce reproduce huang2003; rerun with: gnuplot figures.gp\n"
      "set datafile separator ','\nset grid\nset key top right\n";
  for (const auto& f : figs) {
    for (const char* term : {"png", "svg"}) {
      const bool png = std::string(term) == "png";
      script += fmt::format(
          "reset\nset datafile separator ','\nset grid\nset key top right box opaque\n"
          "{}set output '{}.{}'\n{}unset output\n",
          gnuplot_terminal(png ? "pngcairo" : "svg",
                           png ? "size 1000,560 font ',11'" : "size 1000,560 dynamic font ',11'"),
          f.name, term, f.body);
    }
  }
  const GnuplotRun run = run_gnuplot(rd.out_dir, "figures.gp", script, "figures.log");
  if (!run.ok) throw std::runtime_error(run.message);
  std::vector<std::string> names;
  for (const auto& f : figs) names.push_back(f.name);
  return names;
}

}  // namespace fuzzyforce
