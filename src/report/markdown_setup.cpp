// report.md's set-up table: the paper's Section 4 parameters against the scenarios run, each
// cell from the scenarios and the study grid (report/study.hpp)
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "fuzzyforce/contact/contact_model.hpp"
#include "fuzzyforce/geometry/registry.hpp"
#include "fuzzyforce/report/markdown.hpp"
#include "fuzzyforce/report/study.hpp"
#include "markdown_detail.hpp"

namespace fuzzyforce::report_detail {

namespace fs = std::filesystem;

namespace {

// "0.6 m, 0.6 m": one value per link
std::string per_link(const std::vector<double>& v, const char* unit) {
  std::vector<std::string> p;
  for (double x : v) p.push_back(fmt::format("{} {}", x, unit));
  return fmt::format("{}", fmt::join(p, ", "));
}

bool all_equal(const std::vector<double>& v) {
  return std::adjacent_find(v.begin(), v.end(), std::not_equal_to<>()) == v.end();
}

const char* integrator_name(IntegratorType t) {
  return t == IntegratorType::kRk4 ? "RK4" : "semi-implicit Euler";
}

const char* solid_name(Solid s) { return s == Solid::kInside ? "inside" : "outside"; }

// the "here" and "why" cells of the surface row
std::pair<std::string, std::string> surface_cells(const SurfaceSpec& s) {
  // the workpiece in its row's words (geometry/registry.hpp)
  const SurfaceKind* kind = find_surface_kind(s.type);
  std::string here = kind != nullptr && kind->describe ? kind->describe(s) : s.type;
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
// initial and trajectory, and where it lies against the surface (reference_start)
std::pair<std::string, std::string> initial_cells(const Scenario& sc, const ReferenceStart& start) {
  const std::string elbow = fmt::format("elbow q2 {} 0", sc.initial.elbow_positive ? ">" : "<");
  std::string here;
  if (sc.initial.at_reference) {
    // {:.6g}: -0.4 + 0.3 cos 0 is -0.10000000000000003 in doubles
    here = fmt::format("at rest at x_d(0) = ({:.6g}, {:.6g}) m, {}", start.x, start.y, elbow);
  } else {
    const bool rest =
        std::all_of(sc.initial.dq.begin(), sc.initial.dq.end(), [](double v) { return v == 0.0; });
    here = fmt::format(
        "q = ({}) rad, {}", joined(sc.initial.q),
        rest ? std::string("at rest") : fmt::format("dq = ({}) rad/s", joined(sc.initial.dq)));
  }
  std::string why;
  if (std::abs(start.distance) < 1e-9) {
    why = "the reference starts on the surface";
  } else {
    why = fmt::format("the reference starts {:.3g} m {} the surface", std::abs(start.distance),
                      start.distance > 0.0 ? "inside" : "off");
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

}  // namespace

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
  const auto [initial_here, initial_why] = initial_cells(s, rd.reference_start);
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
  // the links against the workpiece (metrics' link_contact_s), in the shipped fuzzy run
  const std::string fuzzy_run =
      st::run_name("fuzzy", figure_variant(rd).key, st::main_direction().key);
  if (rd.metrics.count(fuzzy_run) > 0) {
    const Metrics& m = rd.metrics.at(fuzzy_run);
    t += fmt::format(
        "| links against the workpiece | not stated | not modelled (the contact acts on the tool "
        "only); checked as capsules: a link is inside the disc for {:.4g} s of the {:.4g} s fuzzy "
        "run (`link_contact_s`) | {} |\n",
        m.link_contact_s, s.simulation.duration,
        m.link_contact_s > 0.0
            ? "a fact of the paper's set-up (where the disc lies and the elbow the start takes), "
              "not of a controller: the forearm passes through the workpiece on its way to the tool"
            : "the arm stays clear of the workpiece");
  }
  return t;
}

}  // namespace fuzzyforce::report_detail
