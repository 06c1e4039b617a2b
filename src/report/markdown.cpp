#include "fuzzyforce/report/markdown.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <filesystem>
#include <iterator>
#include <limits>

#include "fuzzyforce/contact/contact_model.hpp"
#include "fuzzyforce/report/figures.hpp"
#include "fuzzyforce/report/study.hpp"
#include "fuzzyforce/sim/build.hpp"
#include "fuzzyforce/trajectory/trajectory.hpp"

namespace fuzzyforce {

namespace st = huang2003;
namespace fs = std::filesystem;

namespace {

const MarginResult* find_margin(const ReportData& rd, const std::string& ctrl,
                                const std::string& variant, const std::string& study,
                                double value) {
  const auto it = rd.margins.find(st::margin_key(ctrl, variant, study, value));
  return it == rd.margins.end() ? nullptr : &it->second;
}

std::string margin_cell(const ReportData& rd, const std::string& ctrl, const std::string& variant,
                        const std::string& study, double value) {
  const MarginResult* r = find_margin(rd, ctrl, variant, study, value);
  return r ? format_margin(*r) : "-";
}

bool usable(const MarginResult* r) {
  return r && r->bracketed && std::isfinite(r->margin) && !r->opens_without_disturbance;
}

std::string verdict(bool holds) { return holds ? "**holds**" : "**does not hold**"; }

const Metrics& metrics_of(const ReportData& rd, const std::string& run) {
  static const Metrics empty;
  const auto it = rd.metrics.find(run);
  return it == rd.metrics.end() ? empty : it->second;
}

// the m_m of each controller's main margins: the shipped value, first of the inertia grid
double main_mm(const ReportData& rd, const std::string& ctrl) {
  return ctrl == "impedance" ? rd.impedance.controller.inertia : rd.fuzzy.controller.inertia;
}

// "a, b and c"
std::string and_list(const std::vector<std::string>& items) {
  if (items.empty()) return "";
  if (items.size() == 1) return items[0];
  std::vector<std::string> head(items.begin(), items.end() - 1);
  return fmt::format("{} and {}", fmt::join(head, ", "), items.back());
}

std::string count_word(std::size_t n) {
  static const char* const words[] = {"no",  "one",   "two",   "three", "four", "five",
                                      "six", "seven", "eight", "nine",  "ten"};
  return n < std::size(words) ? words[n] : fmt::format("{}", n);
}

// "no separation", "1 separation", "2 separations"
std::string separations(long n) {
  if (n == 0) return "no separation";
  return fmt::format("{} separation{}", n, n == 1 ? "" : "s");
}

std::string joined(const std::vector<double>& v) { return fmt::format("{}", fmt::join(v, ", ")); }

// "0.6 m, 0.6 m": one value per link
std::string per_link(const std::vector<double>& v, const char* unit) {
  std::vector<std::string> p;
  for (double x : v) p.push_back(fmt::format("{} {}", x, unit));
  return fmt::format("{}", fmt::join(p, ", "));
}

bool all_equal(const std::vector<double>& v) {
  return std::adjacent_find(v.begin(), v.end(), std::not_equal_to<>()) == v.end();
}

// k_p = k_n as one number when they are equal, else "k_p / k_n"
std::string slopes(double k_p, double k_n) {
  return k_p == k_n ? fmt::format("{}", k_p) : fmt::format("{} / {}", k_p, k_n);
}

// the fuzzy runs of the membership-slope study: (label, run folder, margin study, margin value);
// the shipped slopes first, then the grid
struct SlopeCase {
  std::string label;
  std::string run;
  std::string study;
  double value;
};

std::vector<SlopeCase> slope_cases(const ReportData& rd, const std::string& variant) {
  const auto& z = rd.fuzzy.controller.fuzzy;
  std::vector<SlopeCase> out;
  out.push_back({slopes(z.k_p, z.k_n), st::run_name("fuzzy", variant, st::main_direction().key),
                 "m_m", main_mm(rd, "fuzzy")});
  for (double k : st::kSlopes) {
    out.push_back({fmt::format("{}", k), st::slope_run_name(k, variant), "k_p", k});
  }
  return out;
}

std::vector<std::string> slope_labels(const ReportData& rd) {
  std::vector<std::string> out;
  for (const auto& c : slope_cases(rd, "")) out.push_back(c.label);
  return out;
}

const char* integrator_name(IntegratorType t) {
  return t == IntegratorType::kRk4 ? "RK4" : "semi-implicit Euler";
}

const char* solid_name(Solid s) { return s == Solid::kInside ? "inside" : "outside"; }

// the "here" and "why" cells of the surface row
std::pair<std::string, std::string> surface_cells(const SurfaceSpec& s) {
  std::string here;
  if (s.type == "circle") {
    here = fmt::format("circle, centre ({}), radius {} m", joined(s.center), s.radius);
  } else if (s.type == "ellipse") {
    here = fmt::format("ellipse, centre ({}), semi-axes {} m and {} m, angle {} rad",
                       joined(s.center), s.semi_axes[0], s.semi_axes[1], s.angle);
  } else if (s.type == "sphere") {
    here = fmt::format("sphere, centre ({}), radius {} m", joined(s.center), s.radius);
  } else if (s.type == "cylinder") {
    here = fmt::format("cylinder, axis through ({}) along ({}), radius {} m", joined(s.point),
                       joined(s.axis), s.radius);
  } else if (s.type == "heightfield") {
    here = fmt::format("heightfield {}, node (0, 0) at ({}), spacing ({}) m",
                       fs::path(s.file).filename().string(), joined(s.origin), joined(s.spacing));
  } else if (s.type == "mesh") {
    here = fmt::format("mesh {}, scale {}, offset ({}) m", fs::path(s.file).filename().string(),
                       s.scale, joined(s.origin));
  } else {
    here = fmt::format("{} through ({}), outward normal ({})", s.type, joined(s.point),
                       joined(s.normal));
  }
  here += fmt::format(", solid {}", solid_name(s.solid));
  std::string why = "printed; ";
  if (s.type == "circle") {
    why += s.solid == Solid::kInside
               ? "the workpiece is the disc, the tool presses on it from outside"
               : "the workpiece surrounds the circle, the tool presses on it from inside";
  } else {
    why += fmt::format(
        "the workpiece is the solid side ({}), the tool presses on it from the "
        "other",
        solid_name(s.solid));
  }
  return {here, why};
}

std::string reference_cell(const TrajectorySpec& t, const SurfaceSpec& s) {
  switch (t.type) {
    case TrajectoryType::kCircle: {
      std::string out = fmt::format("circle, w = {} rad/s", t.angular_velocity);
      if (t.phase != 0.0) out += fmt::format(", phase {} rad", t.phase);
      // eq. 21-22 put the reference on the surface; say so only when it is not
      if (s.type != "circle" || t.center != s.center || t.radius != s.radius) {
        out += fmt::format(", centre ({}), radius {} m", joined(t.center), t.radius);
      }
      return out;
    }
    case TrajectoryType::kLine:
      return fmt::format("line from ({}) m at ({}) m/s", joined(t.start), joined(t.velocity));
    case TrajectoryType::kHold:
      return fmt::format("hold at ({}) m", joined(t.point));
    case TrajectoryType::kRaster:
      return fmt::format("raster from ({}) m, {} x {} m, lanes {} m apart at {} m/s",
                         joined(t.origin), t.length, t.width, t.lane_spacing, t.speed);
    case TrajectoryType::kWaypoints:
      return fmt::format("{} waypoints ({})", t.points.size(),
                         t.time_law == TimeLaw::kQuintic ? "quintic" : "trapezoidal");
  }
  return "-";
}

// the "here" and "why" cells of the initial-state row: the start pose the loader builds from
// initial and trajectory, and where it lies against the surface
std::pair<std::string, std::string> initial_cells(const Scenario& sc) {
  // the paper's planar task: two axes
  Reference ref = make_reference(2);
  const auto surface = make_surface(sc.surface);
  Trajectory(sc.trajectory, 2, surface.get()).evaluate(0.0, ref);
  const std::string elbow = fmt::format("elbow q2 {} 0", sc.initial.elbow_positive ? ">" : "<");
  std::string here;
  if (sc.initial.at_reference) {
    // {:.6g}: -0.4 + 0.3 cos 0 is -0.10000000000000003 in doubles
    here = fmt::format("at rest at x_d(0) = ({:.6g}, {:.6g}) m, {}", ref.x[0], ref.x[1], elbow);
  } else {
    const bool rest =
        std::all_of(sc.initial.dq.begin(), sc.initial.dq.end(), [](double v) { return v == 0.0; });
    here = fmt::format(
        "q = ({}) rad, {}", joined(sc.initial.q),
        rest ? std::string("at rest") : fmt::format("dq = ({}) rad/s", joined(sc.initial.dq)));
  }
  SurfaceQuery q;
  make_surface(sc.surface)->query(ref.x, q);
  std::string why;
  if (std::abs(q.distance) < 1e-9) {
    why = "the reference starts on the surface";
  } else {
    why = fmt::format("the reference starts {:.3g} m {} the surface", std::abs(q.distance),
                      q.distance > 0.0 ? "inside" : "off");
  }
  return {here, why + "; the force builds up from 0"};
}

// "rigid bilateral, rigid unilateral (e = 0), Kelvin-Voigt 1e3, 1e4, 1e5 N/m": consecutive
// Kelvin-Voigt variants share one "Kelvin-Voigt ... N/m"
std::string environments_cell(const std::vector<ContactVariant>& variants) {
  std::vector<std::string> parts;
  std::vector<std::string> kv;
  const auto flush = [&] {
    if (!kv.empty()) parts.push_back(fmt::format("Kelvin-Voigt {} N/m", fmt::join(kv, ", ")));
    kv.clear();
  };
  for (const auto& v : variants) {
    if (v.spec.model == ContactModelType::kKelvinVoigt) {
      kv.push_back(st::format_stiffness(v.spec.stiffness));
    } else {
      flush();
      parts.push_back(v.label);
    }
  }
  flush();
  return fmt::format("{}", fmt::join(parts, ", "));
}

std::vector<const ContactVariant*> kelvin_voigt_variants(const ReportData& rd) {
  std::vector<const ContactVariant*> out;
  for (const auto& v : rd.variants) {
    if (v.spec.model == ContactModelType::kKelvinVoigt) out.push_back(&v);
  }
  return out;
}

std::string setup_table(const ReportData& rd) {
  const Scenario& s = rd.impedance;
  const Scenario& f = rd.fuzzy;
  std::string t = "| quantity | paper (Section 4) | here | why |\n|---|---|---|---|\n";
  t += fmt::format("| link lengths l_i | 0.6 m | {} | printed |\n",
                   per_link(s.robot.link_lengths, "m"));
  t += fmt::format("| link masses m_i | 0.1 kg | {} | printed |\n", per_link(s.robot.masses, "kg"));
  t += fmt::format("| centre of mass | middle of each link | {} from the joint | printed |\n",
                   per_link(s.robot.com, "m"));
  t += fmt::format(
      "| link inertia I_i | 0.3 kg m^2 (reference point not stated) | {} | the usual "
      "convention, and the one MuJoCo and KDL use in our cross-checks |\n",
      all_equal(s.robot.inertias)
          ? fmt::format("{} kg m^2 about each centre of mass",
                        s.robot.inertias.empty() ? 0.0 : s.robot.inertias[0])
          : per_link(s.robot.inertias, "kg m^2") + " about the centres of mass");
  const bool vertical = std::any_of(s.robot.gravity.begin(), s.robot.gravity.end(),
                                    [](double g) { return g != 0.0; });
  t += fmt::format(
      "| gravity | not stated | ({}) m/s^2 | {} |\n", joined(s.robot.gravity),
      vertical ? fmt::format("a vertical plane is the harder case; with {} links gravity torques "
                             "stay below {:.3g} N m along the reference, and eq. 7 cancels them "
                             "exactly",
                             all_equal(s.robot.masses) && !s.robot.masses.empty()
                                 ? fmt::format("{} kg", s.robot.masses[0])
                                 : per_link(s.robot.masses, "kg"),
                             rd.max_gravity_torque_Nm)
               : std::string("a horizontal plane: no gravity torques"));
  const auto [surface_here, surface_why] = surface_cells(s.surface);
  t += fmt::format("| surface | (x - 0.8)^2 + (y + 0.4)^2 = 0.09 | {} | {} |\n", surface_here,
                   surface_why);
  t += fmt::format(
      "| reference | x_d = 0.8 - 0.3 sin t, y_d = -0.4 + 0.3 cos t (eq. 21-22) | {} | printed |\n",
      reference_cell(s.trajectory, s.surface));
  t += fmt::format("| forces f_dm, f_max, f_min | 10, 12, 1 N | {}, {}, {} N | printed |\n",
                   s.force.desired, s.force.max, s.force.min);
  std::vector<std::string> pulses;
  for (const auto& d : s.disturbances) {
    pulses.push_back(fmt::format("{} N at t = {} s for {} s", d.magnitude, d.start, d.duration));
  }
  t += fmt::format(
      "| disturbance | 2 N at t = 2 s for 0.06 s | {} | printed |\n",
      pulses.empty() ? std::string("none") : fmt::format("{}", fmt::join(pulses, "; ")));
  std::vector<std::string> other_dirs;
  for (std::size_t i = 1; i < st::kDirections.size(); ++i) {
    other_dirs.push_back(st::kDirections[i].label);
  }
  t += fmt::format(
      "| disturbance direction | not stated | {} (main){} | the outward normal pulls the tool off "
      "the surface: the direction the claims are about |\n",
      st::main_direction().label,
      other_dirs.empty() ? std::string() : ", also " + and_list(other_dirs));
  t += fmt::format(
      "| fixed impedance | m_m = 1.2, d_m = 15, k_m = 60 | m_m = {}, d_m = {}, k_m = {} | "
      "printed |\n",
      s.controller.inertia, s.controller.damping, s.controller.stiffness);
  const auto& z = f.controller.fuzzy;
  t += fmt::format(
      "| fuzzy controller | m_m = 1.2, d_s = 5, d_med = 15, d_b = 25, lambda = 5, k_p = k_n = 1 | "
      "m_m = {}, d_s = {}, d_med = {}, d_b = {}, lambda = {}, k_p = {}, k_n = {} | printed; Rule "
      "Set 2 with eq. 20, k_m = lambda d_m (eq. 19) |\n",
      f.controller.inertia, z.d_small, z.d_medium, z.d_big, z.lambda, z.k_p, z.k_n);
  t += fmt::format(
      "| gaussian widths k_s, k_med, k_b | not stated | {} | a centre-average defuzzifier does "
      "not depend on them |\n",
      z.k_small == z.k_medium && z.k_medium == z.k_big
          ? fmt::format("{}", z.k_small)
          : fmt::format("{}, {}, {}", z.k_small, z.k_medium, z.k_big));
  t += fmt::format(
      "| environment | not stated | {} | the paper's \"negative force along the normal\" is a "
      "bilateral notion; a real workpiece is unilateral and compliant: all are run |\n",
      environments_cell(rd.variants));
  const auto kv = kelvin_voigt_variants(rd);
  if (!kv.empty()) {
    const double c_e = kv.front()->spec.damping;
    t += fmt::format("| Kelvin-Voigt damping | not stated | {} N s/m | {} |\n", c_e,
                     c_e == 0.0 ? "no dissipation in the workpiece: the controller alone must "
                                  "damp the contact"
                                : "the workpiece dissipates too");
  }
  const auto [initial_here, initial_why] = initial_cells(s);
  t += fmt::format("| initial state | not stated | {} | {} |\n", initial_here, initial_why);
  double k_max = 0.0;
  for (const auto* v : kv) k_max = std::max(k_max, v->spec.stiffness);
  const double cp = s.simulation.control_period;
  t += fmt::format("| integration | not stated | {} at dt = {} s, {} | {} |\n",
                   integrator_name(s.simulation.integrator), s.simulation.dt,
                   cp > 0.0 ? fmt::format("control sampled every {} s with zero-order hold", cp)
                            : std::string("continuous control"),
                   kv.empty() ? std::string("no compliant contact to resolve")
                              : fmt::format("{} resolves the stiffest contact ({} N/m) with margin",
                                            integrator_name(s.simulation.integrator),
                                            st::format_stiffness(k_max)));
  t += fmt::format(
      "| metrics window | - | t >= {} s | excludes the start-up transient in which the force "
      "rises from 0 |\n",
      s.metrics.from);
  return t;
}

std::string claims_table(const ReportData& rd, const std::string& dir) {
  const auto& cols = rd.claims.at(dir);
  std::string t = "| claim |";
  std::string sep = "|---|";
  for (const auto& c : cols) {
    t += " " + c.variant + " |";
    sep += "---|";
  }
  t += "\n" + sep + "\n";
  for (std::size_t i = 0; i < claim_names().size(); ++i) {
    t += "| " + claim_names()[i] + " |";
    for (const auto& c : cols) {
      t += fmt::format(" {}: {} |", verdict(c.cells[i].holds), c.cells[i].evidence);
    }
    t += "\n";
  }
  return t;
}

std::string summary_sentences(const ReportData& rd) {
  std::string out;
  const auto& cols = rd.claims.at(st::main_direction().key);
  for (std::size_t i = 0; i < claim_names().size(); ++i) {
    std::vector<std::string> yes, no;
    for (const auto& c : cols) (c.cells[i].holds ? yes : no).push_back(c.variant);
    out += fmt::format("- Claim {}: ", claim_names()[i]);
    if (no.empty()) {
      out += "holds under every environment.\n";
    } else if (yes.empty()) {
      out += "does **not** hold under any environment with the printed parameters.\n";
    } else {
      out += fmt::format("holds under {}; does **not** hold under {}.\n", fmt::join(yes, ", "),
                         fmt::join(no, ", "));
    }
  }
  return out;
}

std::string metrics_table(const ReportData& rd, const std::string& variant) {
  const std::string dir = st::main_direction().key;
  const Metrics& mi = metrics_of(rd, st::run_name("impedance", variant, dir));
  const Metrics& mf = metrics_of(rd, st::run_name("fuzzy", variant, dir));
  std::string t = "| metric | fixed impedance | fuzzy |\n|---|---|---|\n";
  const auto a = mi.numeric(), b = mf.numeric();
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].first == "wall_time_s") continue;
    t += fmt::format("| `{}` | {:.6g} | {:.6g} |\n", a[i].first, a[i].second, b[i].second);
  }
  t += fmt::format("| `status` | {} | {} |\n", mi.status, mf.status);
  return t;
}

std::string all_variants_table(const ReportData& rd) {
  const double t0 = rd.impedance.disturbances.empty() ? rd.impedance.metrics.from
                                                      : rd.impedance.disturbances[0].start;
  std::string t = fmt::format(
      "| environment | controller | min fn after {} s (N) | contact lost (s) | separations | RMS "
      "force error (N) | RMS position error (mm) | peak torque (N m) | d_m range (N s/m) |\n"
      "|---|---|---|---|---|---|---|---|---|\n",
      t0);
  for (const auto& v : rd.variants) {
    for (const char* c : {"impedance", "fuzzy"}) {
      const Metrics& m = metrics_of(rd, st::run_name(c, v.key, st::main_direction().key));
      t += fmt::format(
          "| {} | {} | {:.4g} | {:.4g} | {} | {:.4g} | {:.4g} | {:.4g} | {:.4g} - {:.4g} |\n",
          v.key, c, m.min_normal_force_after_disturbance_N, m.contact_lost_s, m.separations,
          m.rms_force_error_N, 1e3 * m.rms_position_error_m, m.max_abs_torque_Nm, m.dm_min,
          m.dm_max);
    }
  }
  return t;
}

std::string margins_table(const ReportData& rd) {
  std::string t =
      "| environment | fixed impedance (N) | fuzzy (N) | fuzzy / impedance |\n"
      "|---|---|---|---|\n";
  for (const auto& v : rd.variants) {
    const MarginResult* a = find_margin(rd, "impedance", v.key, "m_m", main_mm(rd, "impedance"));
    const MarginResult* b = find_margin(rd, "fuzzy", v.key, "m_m", main_mm(rd, "fuzzy"));
    std::string ratio = "-";
    if (a && b && a->bracketed && b->bracketed && a->margin > 0 && std::isfinite(a->margin) &&
        std::isfinite(b->margin)) {
      ratio = fmt::format("{:.3f}", b->margin / a->margin);
    }
    t += fmt::format("| {} | {} | {} | {} |\n", v.key, a ? format_margin(*a) : "-",
                     b ? format_margin(*b) : "-", ratio);
  }
  return t;
}

std::string kp_table(const ReportData& rd) {
  std::string t =
      "| environment | k_p = k_n | d_m range over the run (N s/m) | margin (N) |\n"
      "|---|---|---|---|\n";
  for (const auto& v : rd.variants) {
    for (const auto& c : slope_cases(rd, v.key)) {
      const Metrics& m = metrics_of(rd, c.run);
      t += fmt::format("| {} | {} | {:.5g} - {:.5g} | {} |\n", v.key, c.label, m.dm_min, m.dm_max,
                       margin_cell(rd, "fuzzy", v.key, c.study, c.value));
    }
  }
  return t;
}

std::string mm_table(const ReportData& rd) {
  std::string t =
      "| environment | m_m | fixed impedance margin (N) | fuzzy margin (N) |\n"
      "|---|---|---|---|\n";
  const auto gi = st::inertia_grid(main_mm(rd, "impedance"));
  const auto gf = st::inertia_grid(main_mm(rd, "fuzzy"));
  for (const auto& v : rd.variants) {
    for (std::size_t i = 0; i < gi.size(); ++i) {
      const std::string mm =
          gi[i] == gf[i] ? fmt::format("{}", gi[i]) : fmt::format("{} / {}", gi[i], gf[i]);
      t += fmt::format("| {} | {} | {} | {} |\n", v.key, mm,
                       margin_cell(rd, "impedance", v.key, "m_m", gi[i]),
                       margin_cell(rd, "fuzzy", v.key, "m_m", gf[i]));
    }
  }
  return t;
}

// why a 1/m_m check on a compliant contact kept contact: the contact's own normal mode
// (compliant_normal_mode), with the margins it predicts beside the bisection's
std::string compliant_check_text(const ReportData& rd, const CompliantCheck& c) {
  const auto v = std::find_if(rd.variants.begin(), rd.variants.end(),
                              [&](const ContactVariant& x) { return x.key == c.variant; });
  if (v == rd.variants.end() || rd.impedance.disturbances.empty()) return "";
  const Scenario& s = rd.impedance;
  const auto& pulse = s.disturbances[0];
  const double mm0 = main_mm(rd, "impedance");
  const auto mode = [&](double m_m) {
    return compliant_normal_mode(m_m, s.controller.damping, s.controller.stiffness, v->spec,
                                 rd.n_Mrinv_n, s.force.desired, pulse.duration);
  };
  const MarginResult* r0 = find_margin(rd, "impedance", c.variant, "m_m", mm0);
  if (!usable(r0)) return "";
  const Metrics& m = metrics_of(rd, c.run);
  const auto here = mode(c.m_m), there = mode(mm0);
  std::string out = fmt::format(
      "  - {}: the check at m_m = {:.3g} kept contact (min fn {:.4g} N, {}), where "
      "the 1/m_m scaling predicted a margin of {:.4g} N; the bisection at that m_m finds {} N. "
      "The 1/m_m scaling is the rigid closed form. On a Kelvin-Voigt contact the penetration "
      "delta has a mode of its own: with f_n = k_e delta + c_e delta_dot the normal row of eq. 7 "
      "reads m_m delta_ddot + (d_m + c_e) delta_dot + (k_m + k_e) delta = f_dm - m_m (n^T M_r^-1 "
      "n) F (tangential coupling and curvature left out), a mass-spring-damper with w_n = "
      "sqrt((k_e + k_m) / m_m) and zeta = (d_m + c_e) / (2 sqrt(m_m (k_e + k_m))), at rest at "
      "f_n = f_dm k_e / (k_e + k_m) = {:.4g} N. A pulse held for ever lowers f_n by k_e m_m (n^T "
      "M_r^-1 n) / (k_e + k_m) per N, in proportion to m_m; a pulse much shorter than 1 / w_n "
      "hands over only its impulse, and the drop then grows as sqrt(m_m). The peak drop of this "
      "equation under the printed {} s pulse (k_e = {} N/m, c_e = {} N s/m, d_m = {}, k_m = {}, "
      "n^T M_r^-1 n = {:.4g} 1/kg), and the margin f_n at rest / peak drop per N:\n\n",
      c.variant, c.m_m, m.min_normal_force_after_disturbance_N, separations(m.separations),
      r0->margin * mm0 / c.m_m, format_margin(c.margin), here.rest_force, pulse.duration,
      st::format_stiffness(v->spec.stiffness), v->spec.damping, s.controller.damping,
      s.controller.stiffness, rd.n_Mrinv_n);
  out +=
      "    | m_m | w_n (rad/s) | w_n T (rad) | zeta | peak / held drop | margin, this model (N) "
      "| margin, bisection (N) |\n"
      "    |---|---|---|---|---|---|---|\n";
  const auto row = [&](double m_m, const std::string& bisection) {
    const auto md = mode(m_m);
    out += fmt::format("    | {:.3g} | {:.4g} | {:.3g} | {:.3g} | {:.3g} | {:.4g} | {} |\n", m_m,
                       md.w_n, md.w_n * pulse.duration, md.zeta, md.peak_drop / md.static_drop,
                       md.margin(), bisection);
  };
  for (double mm : st::inertia_grid(mm0)) {
    row(mm, margin_cell(rd, "impedance", c.variant, "m_m", mm));
  }
  row(c.m_m, format_margin(c.margin));
  const double d0 = there.peak_drop / there.static_drop, d1 = here.peak_drop / here.static_drop;
  out += fmt::format(
      "\n    At m_m = {} the {} s pulse spans w_n T = {:.3g} rad of the mode and the peak drop is "
      "{:.3g} x the held one; at m_m = {:.3g} it spans {:.3g} rad and the mode passes on {:.3g} "
      "x. So m_m grows {:.3g} x but the drop per N only {:.3g} x{}. Under the printed pulse this "
      "equation gives a minimum f_n of {:.4g} N; the run gave {:.4g} N.",
      mm0, pulse.duration, there.w_n * pulse.duration, d0, c.m_m, here.w_n * pulse.duration, d1,
      c.m_m / mm0, here.peak_drop / there.peak_drop,
      usable(&c.margin) && c.margin.margin > pulse.magnitude
          ? fmt::format(", and the margin stays above the {} N pulse", pulse.magnitude)
          : std::string(),
      here.rest_force - pulse.magnitude * here.peak_drop, m.min_normal_force_after_disturbance_N);
  if (!c.long_run.empty()) {
    const Metrics& l = metrics_of(rd, c.long_run);
    const bool opens = l.separations > 0;
    out += fmt::format(
        " The same {} N pulse held until the mode's first peak, pi / w_d = {:.3g} s, {} the "
        "contact at m_m = {:.3g} (`{}`: min fn {:.4g} N, contact lost {:.4g} s, {}){}.",
        pulse.magnitude, c.long_duration, opens ? "opens" : "does not open", c.m_m, c.long_run,
        l.min_normal_force_after_disturbance_N, l.contact_lost_s, separations(l.separations),
        opens ? ": the pulse was too short for the mode, not too weak for the controller" : "");
  }
  return out + "\n";
}

// generated from the margin studies: which change (if any) gives each printed claim
std::string what_would_hold(const ReportData& rd) {
  std::string out;
  const double pulse = rd.fuzzy.disturbances.at(0).magnitude;
  const double mm0 = main_mm(rd, "impedance");
  const auto grid_i = st::inertia_grid(mm0);
  // claim 1: the impedance margin at the printed m_m against the printed pulse
  out += fmt::format("- Claim 1 needs the fixed impedance margin below the printed {} N pulse. ",
                     pulse);
  std::vector<std::string> needed;
  bool any_below = false;
  for (const auto& v : rd.variants) {
    const MarginResult* r = find_margin(rd, "impedance", v.key, "m_m", mm0);
    if (!r || !r->bracketed || r->opens_without_disturbance) continue;
    if (r->margin <= pulse) any_below = true;
    // margin x m_m is constant on a rigid contact (closed form above); report the m_m that brings
    // the margin down to the pulse under that scaling, with the measured products as evidence
    std::vector<std::string> products;
    for (double mm : grid_i) {
      const MarginResult* q = find_margin(rd, "impedance", v.key, "m_m", mm);
      if (q && q->bracketed && std::isfinite(q->margin)) {
        products.push_back(fmt::format("{:.3g}", q->margin * mm));
      }
    }
    needed.push_back(fmt::format(
        "{}: margin {:.4g} N, margin x m_m = {} N kg over m_m = {}, so "
        "m_m >= {:.3g}",
        v.key, r->margin, fmt::join(products, ", "), joined(grid_i), mm0 * r->margin / pulse));
  }
  out += any_below ? "It is below the pulse in at least one environment.\n"
                   : fmt::format(
                         "With m_m = {} it is above the pulse in every environment, so "
                         "the contact cannot open. On a rigid contact the margin scales "
                         "as 1 / m_m (the closed form above); if it did everywhere, a "
                         "target inertia large enough would open it at {} N:\n",
                         mm0, pulse);
  for (const auto& n : needed) out += "  - " + n + "\n";
  if (!rd.mm_checks.empty()) {
    out += fmt::format(
        "  Checked with real runs at {} x that m_m, printed pulse along the {}:\n\n"
        "  | run | m_m | min fn after the pulse (N) | contact lost (s) | separations |\n"
        "  |---|---|---|---|---|\n",
        st::kInertiaCheckFactor, st::main_direction().label);
    for (const auto& [name, mm] : rd.mm_checks) {
      const Metrics& m = metrics_of(rd, name);
      out += fmt::format("  | {} | {:.3g} | {:.4g} | {:.4g} | {} |\n", name, mm,
                         m.min_normal_force_after_disturbance_N, m.contact_lost_s, m.separations);
    }
    out += "\n";
    if (!rd.compliant_checks.empty()) {
      out += "  Where a check kept contact under the fixed impedance, the scaling did not hold:\n";
      for (const auto& c : rd.compliant_checks) out += compliant_check_text(rd, c);
      out += "\n";
    }
  }
  // claims 1 and 2 together: the fuzzy margin must exceed the impedance one
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  const auto grid_f = st::inertia_grid(main_mm(rd, "fuzzy"));
  const auto ratio = [&](const MarginResult* a, const MarginResult* b) {
    if (a && b && a->bracketed && b->bracketed && a->margin > 0 && std::isfinite(a->margin) &&
        std::isfinite(b->margin)) {
      lo = std::min(lo, b->margin / a->margin);
      hi = std::max(hi, b->margin / a->margin);
    }
  };
  for (const auto& v : rd.variants) {
    for (std::size_t i = 0; i < grid_i.size(); ++i) {
      ratio(find_margin(rd, "impedance", v.key, "m_m", grid_i[i]),
            find_margin(rd, "fuzzy", v.key, "m_m", grid_f[i]));
    }
    for (double k : st::kSlopes) {
      ratio(find_margin(rd, "impedance", v.key, "m_m", mm0),
            find_margin(rd, "fuzzy", v.key, "k_p", k));
    }
  }
  if (hi > 0.0) {
    out += fmt::format(
        "- Claims 1 and 2 together need a setting in which the pulse opens the contact under the "
        "fixed impedance and not under the fuzzy controller, i.e. a fuzzy margin above the "
        "impedance margin. Over every tested setting ({} environments; m_m = {}; k_p = k_n = {}) "
        "the ratio fuzzy / impedance margin lies in [{:.3f}, {:.3f}]{}.\n",
        count_word(rd.variants.size()), joined(grid_i), fmt::join(slope_labels(rd), ", "), lo, hi,
        hi < 1.05 ? ": no tested change separates the two controllers, because d_m and k_m "
                    "hardly enter the force response to a short pulse (see the closed form above)"
                  : "");
  }
  // claim 5: where d_m covers at least 10 % of [d_s, d_b]
  const auto& z = rd.fuzzy.controller.fuzzy;
  std::vector<std::string> adapts;
  for (const auto& v : rd.variants) {
    for (const auto& c : slope_cases(rd, v.key)) {
      const Metrics& m = metrics_of(rd, c.run);
      if (m.dm_max - m.dm_min >= 0.1 * (z.d_big - z.d_small)) {
        adapts.push_back(fmt::format("{} with k_p = k_n = {} (d_m {:.4g} - {:.4g})", v.key, c.label,
                                     m.dm_min, m.dm_max));
      }
    }
  }
  out += "- Claim 5 (d_m visibly adapts) holds in: " +
         (adapts.empty() ? std::string("no tested setting")
                         : fmt::format("{}", fmt::join(adapts, "; "))) +
         ".\n";
  return out;
}

}  // namespace

const ContactVariant& figure_variant(const ReportData& rd) {
  if (const ContactVariant* v = shipped_variant(rd.variants, rd.impedance.contact)) return *v;
  return rd.variants.at(0);
}

std::string format_margin(const MarginResult& r) {
  if (r.opens_without_disturbance) return "0 (opens without disturbance)";
  if (!r.bracketed) return fmt::format("> {:.4g}", r.low);
  return fmt::format("{:.4g}{}", r.margin, r.failed ? " (a trial run failed)" : "");
}

std::string report_markdown(const ReportData& rd) {
  const auto& main_dir = st::main_direction();
  std::string md;
  md += "# Reproduction of Huang, Ge and Lee (2003), Section 4\n\n";
  md +=
      "Generated by `fuzzyforce reproduce huang2003 --out DIR`. Every number on this page comes "
      "from the runs that command made; it writes their `timeseries.csv` and `metrics.json` to "
      "`DIR/runs/`, and the figures as PNG and SVG beside `report.md` (the released copy in "
      "`docs/huang2003/` keeps only this page and the PNGs). Nothing is typed in. The paper's "
      "figures are not available as data, only its text claims, so each claim is judged "
      "against the criterion stated below it.\n\n";
  md += "## Set-up\n\n" + setup_table(rd) + "\n";

  md += fmt::format("## Claims of Section 4 (disturbance along the {})\n\n", main_dir.label);
  md += claims_table(rd, main_dir.key) + "\n";
  md +=
      "Criteria: (1) the fixed impedance controller's normal force reaches 0 or below after the "
      "disturbance starts; (2) the fuzzy controller's normal force stays above 0 over the whole "
      "metrics window; (3) both RMS errors (normal force against f_dm, position against r_d) "
      "are smaller under the fuzzy controller; (4) the fuzzy controller's peak torque is "
      "finite and within twice the fixed impedance controller's; (5) the fuzzy d_m covers at "
      "least 10 % of the interval [d_s, d_b] over the run.\n\n";
  md += "### Summary\n\n" + summary_sentences(rd) + "\n";
  for (std::size_t i = 1; i < st::kDirections.size(); ++i) {
    md += fmt::format("## The same claims with the disturbance along the {}\n\n",
                      st::kDirections[i].label) +
          claims_table(rd, st::kDirections[i].key) + "\n";
  }

  const MarginOptions mo{};
  md += "## Contact-retention margin\n\n";
  md += fmt::format(
      "The smallest magnitude of the same {} s pulse at t = {} s, along the {}, that makes the "
      "contact open (a separation: the normal force drops to 0 or below after t = {} s), found by "
      "doubling from {} N and bisection to {} %. Each trial run ends {} s after the pulse ends. "
      "This is the single number that says which controller keeps contact better.\n\n",
      rd.fuzzy.disturbances.at(0).duration, rd.fuzzy.disturbances.at(0).start, main_dir.label,
      rd.fuzzy.metrics.from, mo.first_guess, 100.0 * mo.rel_tol, mo.settle);
  md += margins_table(rd) + "\n";
  const auto rigid = std::find_if(
      rd.variants.begin(), rd.variants.end(),
      [](const ContactVariant& v) { return v.spec.model == ContactModelType::kRigidBilateral; });
  md += fmt::format(
      "A closed form explains the rigid rows. With the exact model, eq. 7 makes the task-space "
      "acceleration r_ddot = r_ddot_d + m_m^-1 (d_m e_dot + k_m e + f - f_d) + M_r^-1 f~, and the "
      "constraint fixes n^T r_ddot, so along the normal f_n = f_dm - m_m n^T M_r^-1 f~ - n^T "
      "(d_m e_dot + k_m e) - m_m n^T (r_ddot_d - r_ddot). On the surface the last two terms are "
      "second order in the tangential error, so an outward pulse F lowers the force by m_m (n^T "
      "M_r^-1 n) F, whatever d_m and k_m are. At the reference pose at t = {} s, n^T M_r^-1 n = "
      "{:.4g} 1/kg, which predicts a margin of f_dm / (m_m n^T M_r^-1 n) = {:.4g} N for m_m = {}; "
      "the bisection above found {}. This is why neither the fuzzy tuning of d_m and k_m nor "
      "the membership slopes move the rigid margin, and why it scales as 1 / m_m.\n\n",
      rd.fuzzy.disturbances.at(0).start, rd.n_Mrinv_n, rd.rigid_margin_closed_form,
      rd.fuzzy.controller.inertia,
      rigid == rd.variants.end()
          ? std::string("-")
          : margin_cell(rd, "impedance", rigid->key, "m_m", main_mm(rd, "impedance")));

  md += "## Sensitivity to the membership slopes\n\n";
  md +=
      "The paper's k_p = k_n = 1 act on s (m and m/s) and on the force errors (N) alike. Two "
      "effects keep d_m near d_med. Near the reference s is of the order of millimetres per "
      "second, where a slope of 1 leaves both sigmoids of s near 1/2; with k_p = k_n and "
      "d_med midway between d_s and d_b, the small and big weights of Rule Set 2 are then "
      "equal and d_m = d_med exactly at s = 0. And the steeper the slopes on the force errors, "
      "the more the in-band rule (rule 5, medium) dominates while f_min < f_m < f_max, so "
      "d_m moves only when the force nears a bound of the band.\n\n";
  md += kp_table(rd) + "\n";

  md += "## Sensitivity to the target inertia m_m\n\n" + mm_table(rd) + "\n";

  md += "## What would make the claims hold\n\n" + what_would_hold(rd) + "\n";
  const ContactVariant& fv = figure_variant(rd);
  const bool shipped = shipped_variant(rd.variants, rd.impedance.contact) != nullptr;
  md += fmt::format("## Metrics side by side ({}, {} pulse{})\n\n", contact_title(fv), main_dir.key,
                    shipped ? ": the shipped scenarios" : "");
  md += metrics_table(rd, fv.key) + "\n";
  md += fmt::format("## Every environment ({} pulse)\n\n", main_dir.key) + all_variants_table(rd) +
        "\n";

  md += rd.real_arms;

  if (!rd.figures.empty()) {
    md +=
        "## Figures\n\nThe command writes each figure as PNG and SVG beside `report.md`, with "
        "`figures.gp`, which redraws them from `DIR/runs/`; the released copy keeps only the "
        "PNGs.\n\n";
    for (const auto& f : rd.figures) {
      md += fmt::format("### {}\n\n![{}]({}.png)\n\n", figure_caption(f), figure_caption(f), f);
    }
  }
  return md;
}

std::string claims_text(const ReportData& rd) {
  const auto& cols = rd.claims.at(st::main_direction().key);
  std::string t = fmt::format("{:<62}", fmt::format("claim ({} pulse)", st::main_direction().key));
  for (const auto& c : cols) t += fmt::format(" {:>17}", c.variant);
  t += "\n";
  for (std::size_t i = 0; i < claim_names().size(); ++i) {
    t += fmt::format("{:<62}", claim_names()[i]);
    for (const auto& c : cols) t += fmt::format(" {:>17}", c.cells[i].holds ? "holds" : "no");
    t += "\n";
  }
  for (const char* ctrl : {"impedance", "fuzzy"}) {
    t += fmt::format("{:<62}", fmt::format("contact-retention margin, {} (N)", ctrl));
    for (const auto& v : rd.variants) {
      t += fmt::format(" {:>17}", margin_cell(rd, ctrl, v.key, "m_m", main_mm(rd, ctrl)));
    }
    t += "\n";
  }
  return t;
}

}  // namespace fuzzyforce
