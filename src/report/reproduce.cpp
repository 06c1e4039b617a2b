#include "fuzzyforce/report/reproduce.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <numbers>
#include <stdexcept>

#include "fuzzyforce/contact/contact_model.hpp"
#include "fuzzyforce/core/parallel.hpp"
#include "fuzzyforce/io/process.hpp"
#include "fuzzyforce/io/recorder.hpp"
#include "fuzzyforce/report/figures.hpp"
#include "fuzzyforce/report/report_html.hpp"
#include "fuzzyforce/view/run_view.hpp"
#include "fuzzyforce/report/markdown.hpp"
#include "fuzzyforce/report/real_arms.hpp"
#include "fuzzyforce/report/study.hpp"
#include "fuzzyforce/scenario/loader.hpp"
#include "fuzzyforce/sim/build.hpp"
#include "fuzzyforce/sim/run.hpp"
#include "fuzzyforce/trajectory/trajectory.hpp"

namespace fs = std::filesystem;

namespace fuzzyforce {

std::vector<ContactVariant> huang2003_contact_variants(const ContactSpec& base) {
  std::vector<ContactVariant> v;
  ContactSpec rb = base;
  rb.model = ContactModelType::kRigidBilateral;
  v.push_back({"rigid_bilateral", "rigid bilateral", rb});
  ContactSpec ru = base;
  ru.model = ContactModelType::kRigidUnilateral;
  ru.restitution = huang2003::kUnilateralRestitution;
  v.push_back({"rigid_unilateral", fmt::format("rigid unilateral (e = {})", ru.restitution), ru});
  for (double k : huang2003::kKelvinVoigtStiffnesses) {
    ContactSpec kv = base;
    kv.model = ContactModelType::kKelvinVoigt;
    kv.stiffness = k;
    const std::string ks = huang2003::format_stiffness(k);
    v.push_back({fmt::format("kv{}", ks), fmt::format("Kelvin-Voigt k_e = {} N/m", ks), kv});
  }
  return v;
}

std::string contact_title(const ContactVariant& v) {
  if (v.spec.model == ContactModelType::kKelvinVoigt) {
    return fmt::format("Kelvin-Voigt {} N/m", huang2003::format_stiffness(v.spec.stiffness));
  }
  return v.label;
}

const ContactVariant* shipped_variant(const std::vector<ContactVariant>& variants,
                                      const ContactSpec& shipped) {
  for (const auto& v : variants) {
    if (v.spec.model != shipped.model) continue;
    const bool compliant = shipped.model == ContactModelType::kKelvinVoigt ||
                           shipped.model == ContactModelType::kHuntCrossley;
    if (compliant && (v.spec.stiffness != shipped.stiffness || v.spec.damping != shipped.damping ||
                      (shipped.model == ContactModelType::kHuntCrossley &&
                       v.spec.exponent != shipped.exponent))) {
      continue;
    }
    if (shipped.model == ContactModelType::kRigidUnilateral &&
        v.spec.restitution != shipped.restitution) {
      continue;
    }
    return &v;
  }
  return nullptr;
}

CompliantNormalMode compliant_normal_mode(double m_m, double d_m, double k_m,
                                          const ContactSpec& contact, double a, double f_dm,
                                          double duration) {
  CompliantNormalMode r;
  const double k_e = contact.stiffness, c_e = contact.damping;
  const double k = k_e + k_m, c = d_m + c_e;
  if (!(m_m > 0.0 && k > 0.0 && a > 0.0 && duration > 0.0)) return r;
  r.w_n = std::sqrt(k / m_m);
  r.zeta = c / (2.0 * std::sqrt(m_m * k));
  r.rest_force = f_dm * k_e / k;
  r.static_drop = k_e * m_m * a / k;
  if (r.zeta < 1.0) r.peak_time = std::numbers::pi / (r.w_n * std::sqrt(1.0 - r.zeta * r.zeta));
  // m_m x'' + c x' + k x = -m_m a F for t < duration, 0 after; F = 1 N, x = the change of the
  // penetration, the drop of f_n is -(k_e x + c_e x'). RK4 at a step well inside both the pulse
  // and the mode's period.
  const double h = std::min(duration, 1.0 / r.w_n) / 2000.0;
  auto accel = [&](double t, double x, double v) {
    return ((t < duration ? -m_m * a : 0.0) - c * v - k * x) / m_m;
  };
  double t = 0.0, x = 0.0, v = 0.0;
  const double t_max = duration + 1e3 / r.w_n;  // a guard only; the energy bound ends first
  while (t < t_max) {
    // a pulse edge falls on a step boundary, so RK4 never straddles the discontinuity
    const double step = (t < duration && t + h > duration) ? duration - t : h;
    const double k1x = v, k1v = accel(t, x, v);
    const double k2x = v + 0.5 * step * k1v, k2v = accel(t, x + 0.5 * step * k1x, k2x);
    const double k3x = v + 0.5 * step * k2v, k3v = accel(t, x + 0.5 * step * k2x, k3x);
    const double k4x = v + step * k3v, k4v = accel(t, x + step * k3x, k4x);
    x += step / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    v += step / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    t += step;
    r.peak_drop = std::max(r.peak_drop, -(k_e * x + c_e * v));
    if (t >= duration) {
      // free and dissipative after the pulse: E = m_m v^2 / 2 + k x^2 / 2 never grows, so
      // |k_e x + c_e v| <= k_e sqrt(2E / k) + c_e sqrt(2E / m_m) bounds every later drop
      const double e2 = m_m * v * v + k * x * x;
      // (with a relative 1e-9: an undamped mode's bound equals its peak up to rounding)
      if (k_e * std::sqrt(e2 / k) + c_e * std::sqrt(e2 / m_m) <= r.peak_drop * (1.0 + 1e-9)) {
        break;
      }
    }
  }
  return r;
}

double max_gravity_torque_on_reference(const Scenario& sc) {
  const auto arm = make_robot(sc.robot);
  const auto surface = make_surface(sc.surface);
  const Trajectory traj(sc.trajectory, arm->task_dim(), surface.get());
  Reference ref = make_reference(arm->task_dim());
  auto d = make_data(*arm);
  VectorQ q = VectorQ::Zero(arm->dof());
  double g_max = 0.0;
  const double dt = sc.output.sample_period > 0.0 ? sc.output.sample_period : sc.simulation.dt;
  const long n = std::lround(sc.simulation.duration / dt);
  for (long i = 0; i <= n; ++i) {
    traj.evaluate(static_cast<double>(i) * dt, ref);
    if (!arm->inverse_kinematics(ref.x, sc.initial.elbow_positive, q)) continue;
    arm->compute(q, VectorQ::Zero(arm->dof()), d);
    g_max = std::max(g_max, d.g.cwiseAbs().maxCoeff());
  }
  return g_max;
}

ReferenceStart reference_start(const Scenario& sc) {
  // the paper's planar task: two axes
  Reference ref = make_reference(2);
  const auto surface = make_surface(sc.surface);
  Trajectory(sc.trajectory, 2, surface.get()).evaluate(0.0, ref);
  SurfaceQuery q;
  surface->query(ref.x, q);
  return {ref.x[0], ref.x[1], q.distance};
}

const std::vector<std::string>& claim_names() {
  static const std::vector<std::string> names = {
      "1. impedance controller loses contact after the disturbance",
      "2. fuzzy controller keeps contact (force stays positive)",
      "3. fuzzy position and force responses are better",
      "4. torques stay in reasonable ranges",
      "5. d_m adapts over the run (Fig. 10)",
  };
  return names;
}

ClaimsColumn judge_claims(const std::string& variant, const Metrics& imp, const Metrics& fz,
                          const FuzzySpec& f) {
  return judge_claims(variant, imp, fz, f, std::numeric_limits<double>::quiet_NaN());
}

ClaimsColumn judge_claims(const std::string& variant, const Metrics& imp, const Metrics& fz,
                          const FuzzySpec& f, double disturbance_start) {
  const std::string after = std::isnan(disturbance_start) ? std::string("the disturbance")
                                                          : fmt::format("{} s", disturbance_start);
  ClaimsColumn col;
  col.variant = variant;
  {
    ClaimCell c;
    c.holds = imp.ok && imp.min_normal_force_after_disturbance_N <= 0.0;
    c.evidence =
        fmt::format("min fn after {} {:.3g} N; lost {:.3g} s; {} separations", after,
                    imp.min_normal_force_after_disturbance_N, imp.contact_lost_s, imp.separations);
    col.cells.push_back(c);
  }
  {
    ClaimCell c;
    c.holds = fz.ok && fz.contact_lost_s == 0.0 && fz.min_normal_force_N > 0.0;
    c.evidence = fmt::format("min fn {:.3g} N; lost {:.3g} s; {} separations",
                             fz.min_normal_force_N, fz.contact_lost_s, fz.separations);
    col.cells.push_back(c);
  }
  {
    ClaimCell c;
    c.holds = fz.rms_force_error_N < imp.rms_force_error_N &&
              fz.rms_position_error_m < imp.rms_position_error_m;
    c.evidence = fmt::format(
        "RMS force error {:.3g} vs {:.3g} N; RMS position error {:.3g} vs "
        "{:.3g} mm (fuzzy vs impedance)",
        fz.rms_force_error_N, imp.rms_force_error_N, 1e3 * fz.rms_position_error_m,
        1e3 * imp.rms_position_error_m);
    col.cells.push_back(c);
  }
  {
    ClaimCell c;
    c.holds = std::isfinite(fz.max_abs_torque_Nm) && std::isfinite(imp.max_abs_torque_Nm) &&
              fz.max_abs_torque_Nm <= 2.0 * imp.max_abs_torque_Nm;
    c.evidence = fmt::format("peak |tau| {:.3g} vs {:.3g} N m (fuzzy vs impedance)",
                             fz.max_abs_torque_Nm, imp.max_abs_torque_Nm);
    col.cells.push_back(c);
  }
  {
    ClaimCell c;
    const double range = fz.dm_max - fz.dm_min;
    c.holds = range >= 0.1 * (f.d_big - f.d_small);
    c.evidence = fmt::format("d_m in [{:.4g}, {:.4g}] N s/m, range {:.3g} ({:.2g} % of d_b - d_s)",
                             fz.dm_min, fz.dm_max, range, 100.0 * range / (f.d_big - f.d_small));
    col.cells.push_back(c);
  }
  return col;
}

namespace {

struct Job {
  std::string name;  // folder under runs/
  Scenario sc;
  Metrics m;
  std::string variant;     // ContactVariant::key
  bool impedance = false;  // the fixed impedance controller (else fuzzy)
};

struct MarginJob {
  std::string controller;
  std::string variant;
  std::string study;   // "main", "k_p", "m_m"
  double value = 0.0;  // the swept parameter
  Scenario sc;
  MarginResult r;
};

// n^T M_r^-1 n at the reference pose at the start of the first pulse
double n_Mrinv_n_at_pulse(const Scenario& sc) {
  if (sc.disturbances.empty()) return 0.0;
  const auto arm = make_robot(sc.robot);
  const auto surface = make_surface(sc.surface);
  const Trajectory traj(sc.trajectory, arm->task_dim(), surface.get());
  Reference ref = make_reference(arm->task_dim());
  traj.evaluate(sc.disturbances[0].start, ref);
  VectorQ q;
  if (!arm->inverse_kinematics(ref.x, sc.initial.elbow_positive, q)) return 0.0;
  auto d = make_data(*arm);
  auto ts = make_task_space_data(*arm);
  arm->compute(q, VectorQ::Zero(arm->dof()), d);
  if (compute_task_space(d, ts) != Status::kOk) return 0.0;
  SurfaceQuery sq;
  surface->query(ref.x, sq);
  const MatrixX Mr = ts.Mr;
  const VectorX u = Mr.llt().solve(sq.normal);
  return sq.normal.dot(u);
}

std::string check_out_dir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "runs", ec);
  if (ec) throw std::runtime_error(fmt::format("{}: cannot create folder ({})", dir, ec.message()));
  return dir;
}

}  // namespace

void tracked_parallel_for(std::size_t n, int jobs, const StudyProgress& progress,
                          const std::string& phase, const std::function<void(std::size_t)>& fn) {
  if (!progress) {
    parallel_for(n, jobs, fn);
    return;
  }
  std::mutex m;
  std::size_t done = 0;
  progress(phase, 0, n);
  parallel_for(n, jobs, [&](std::size_t i) {
    fn(i);
    const std::lock_guard<std::mutex> lock(m);
    progress(phase, ++done, n);
  });
}

std::string reproduce_huang2003(const ReproduceOptions& opt) {
  namespace st = huang2003;
  if (opt.figures) require_gnuplot("--no-figures");
  const Scenario imp = load_scenario(opt.scenario_dir + "/huang2003-impedance.yaml");
  const Scenario fz = load_scenario(opt.scenario_dir + "/huang2003-fuzzy.yaml");
  check_out_dir(opt.out_dir);
  const auto variants = huang2003_contact_variants(imp.contact);
  const auto& main_dir = st::main_direction();
  const auto set_direction = [](Scenario& sc, DisturbanceDirection d) {
    for (auto& dist : sc.disturbances) dist.direction = d;
  };
  const auto run_all = [&](std::vector<Job>& js, const char* phase) {
    tracked_parallel_for(js.size(), opt.jobs, opt.progress, phase, [&](std::size_t i) {
      const std::string dir = (fs::path(opt.out_dir) / "runs" / js[i].name).string();
      fs::create_directories(dir);
      RunOptions ro;
      ro.out_dir = dir;
      js[i].m = run_scenario(js[i].sc, ro);
    });
  };

  // the runs of the claims table: 2 controllers x every environment x every direction
  std::vector<Job> jobs;
  for (const auto* base : {&imp, &fz}) {
    const std::string ctrl = base == &imp ? "impedance" : "fuzzy";
    for (const auto& v : variants) {
      for (const auto& d : st::kDirections) {
        Job j;
        j.name = st::run_name(ctrl, v.key, d.key);
        j.sc = *base;
        j.sc.contact = v.spec;
        set_direction(j.sc, d.dir);
        jobs.push_back(std::move(j));
      }
    }
  }
  // sensitivity runs: fuzzy d_m range for each k_p = k_n of the slope grid (main direction,
  // every environment)
  for (double k : st::kSlopes) {
    for (const auto& v : variants) {
      Job j;
      j.name = st::slope_run_name(k, v.key);
      j.sc = fz;
      j.sc.contact = v.spec;
      j.sc.controller.fuzzy.k_p = j.sc.controller.fuzzy.k_n = k;
      set_direction(j.sc, main_dir.dir);
      jobs.push_back(std::move(j));
    }
  }
  run_all(jobs, "runs");
  std::map<std::string, const Job*> by_name;
  for (const auto& j : jobs) by_name[j.name] = &j;

  // margins: both controllers, every environment, the target-inertia grid (its first entry is
  // the shipped m_m: the main margins), and the membership slopes for the fuzzy controller
  std::vector<MarginJob> mjobs;
  for (const auto* base : {&imp, &fz}) {
    const std::string ctrl = base == &imp ? "impedance" : "fuzzy";
    for (const auto& v : variants) {
      for (double mm : st::inertia_grid(base->controller.inertia)) {
        MarginJob mj{ctrl, v.key, "m_m", mm, *base, {}};
        mj.sc.contact = v.spec;
        mj.sc.controller.inertia = mm;
        set_direction(mj.sc, main_dir.dir);
        mjobs.push_back(std::move(mj));
      }
      if (base == &fz) {
        for (double k : st::kSlopes) {
          MarginJob mj{ctrl, v.key, "k_p", k, *base, {}};
          mj.sc.contact = v.spec;
          mj.sc.controller.fuzzy.k_p = mj.sc.controller.fuzzy.k_n = k;
          set_direction(mj.sc, main_dir.dir);
          mjobs.push_back(std::move(mj));
        }
      }
    }
  }
  tracked_parallel_for(mjobs.size(), opt.jobs, opt.progress, "margins",
                       [&](std::size_t i) { mjobs[i].r = contact_margin(mjobs[i].sc); });

  // check the 1/m_m extrapolation with real runs: at kInertiaCheckFactor x the m_m predicted to
  // bring the impedance margin down to the printed pulse, does the pulse open the contact, and
  // does the fuzzy controller keep it?
  std::vector<Job> checks;
  for (const auto& v : variants) {
    for (const auto& mj : mjobs) {
      if (mj.controller != "impedance" || mj.variant != v.key || mj.study != "m_m" ||
          mj.value != imp.controller.inertia || !mj.r.bracketed || !std::isfinite(mj.r.margin) ||
          mj.r.opens_without_disturbance || imp.disturbances.empty()) {
        continue;
      }
      const double mm = st::kInertiaCheckFactor * imp.controller.inertia * mj.r.margin /
                        imp.disturbances[0].magnitude;
      for (const auto* base : {&imp, &fz}) {
        Job j;
        j.name = st::check_run_name(base == &imp ? "impedance" : "fuzzy", mm, v.key);
        j.variant = v.key;
        j.impedance = base == &imp;
        j.sc = *base;
        j.sc.contact = v.spec;
        j.sc.controller.inertia = mm;
        set_direction(j.sc, main_dir.dir);
        checks.push_back(std::move(j));
      }
    }
  }
  run_all(checks, "m_m checks");

  // a check on a Kelvin-Voigt contact that kept contact under the fixed impedance: the 1/m_m
  // scaling is the rigid closed form, and the compliant contact's own mode filters the short
  // pulse (compliant_normal_mode). Measure the margin at that m_m, and hold the printed pulse
  // until the mode's first peak to see whether the filtering is what kept the contact.
  std::vector<CompliantCheck> compliant;
  std::vector<Scenario> compliant_scenarios;
  std::vector<Job> long_runs;
  const double a = n_Mrinv_n_at_pulse(fz);
  for (const auto& j : checks) {
    const auto v = std::find_if(variants.begin(), variants.end(),
                                [&](const ContactVariant& c) { return c.key == j.variant; });
    if (!j.impedance || v == variants.end() || v->spec.model != ContactModelType::kKelvinVoigt ||
        !j.m.ok || j.m.separations != 0) {
      continue;
    }
    CompliantCheck c;
    c.variant = v->key;
    c.run = j.name;
    c.m_m = j.sc.controller.inertia;
    const auto mode = [&](double m_m) {
      return compliant_normal_mode(m_m, imp.controller.damping, imp.controller.stiffness, v->spec,
                                   a, imp.force.desired, imp.disturbances[0].duration);
    };
    c.mode = mode(c.m_m);
    const double mm0 = imp.controller.inertia;
    for (double mm : st::inertia_grid(mm0)) c.grid_modes.emplace_back(mm, mode(mm));
    // the margin at the shipped m_m this check was scaled from
    for (const auto& mj : mjobs) {
      if (mj.controller == "impedance" && mj.variant == v->key && mj.study == "m_m" &&
          mj.value == mm0) {
        c.predicted_margin = mj.r.margin * mm0 / c.m_m;
      }
    }
    c.predicted_min_force =
        c.mode.rest_force - imp.disturbances[0].magnitude * c.mode.peak_drop;
    if (std::isfinite(c.mode.peak_time)) {
      c.long_duration = c.mode.peak_time;
      c.long_run = st::long_pulse_run_name("impedance", c.m_m, c.long_duration, v->key);
      Job lj;
      lj.name = c.long_run;
      lj.sc = j.sc;
      lj.sc.disturbances[0].duration = c.long_duration;
      long_runs.push_back(std::move(lj));
    }
    compliant.push_back(std::move(c));
    compliant_scenarios.push_back(j.sc);
  }
  run_all(long_runs, "long pulses");
  tracked_parallel_for(compliant.size(), opt.jobs, opt.progress, "compliant margins",
                       [&](std::size_t i) {
    compliant[i].margin = contact_margin(compliant_scenarios[i]);
  });

  // assemble what the report needs
  ReportData rd;
  rd.impedance = imp;
  rd.fuzzy = fz;
  rd.variants = variants;
  for (const auto& d : st::kDirections) {
    std::vector<ClaimsColumn> cols;
    for (const auto& v : variants) {
      const auto& mi = by_name.at(st::run_name("impedance", v.key, d.key))->m;
      const auto& mf = by_name.at(st::run_name("fuzzy", v.key, d.key))->m;
      cols.push_back(judge_claims(v.key, mi, mf, fz.controller.fuzzy,
                                  imp.disturbances.empty()
                                      ? std::numeric_limits<double>::quiet_NaN()
                                      : imp.disturbances[0].start));
    }
    rd.claims[d.key] = cols;
  }
  for (const auto& j : jobs) rd.metrics[j.name] = j.m;
  for (const auto& j : checks) {
    rd.metrics[j.name] = j.m;
    rd.mm_checks.push_back({j.name, j.sc.controller.inertia});
  }
  for (const auto& j : long_runs) rd.metrics[j.name] = j.m;
  rd.compliant_checks = std::move(compliant);
  for (const auto& mj : mjobs) {
    rd.margins[st::margin_key(mj.controller, mj.variant, mj.study, mj.value)] = mj.r;
  }
  rd.out_dir = opt.out_dir;
  rd.n_Mrinv_n = a;
  rd.rigid_margin_closed_form = fz.force.desired / (fz.controller.inertia * rd.n_Mrinv_n);
  rd.max_gravity_torque_Nm = max_gravity_torque_on_reference(imp);
  rd.reference_start = reference_start(imp);
  rd.outlook = claims_outlook(rd);

  if (opt.real_arms) {
    RealArmsOptions ra;
    ra.out_dir = opt.out_dir;
    ra.scenario_dir = opt.scenario_dir;
    ra.jobs = opt.jobs;
    ra.figures = opt.figures;
    ra.progress = opt.progress;
    rd.real_arms = real_arms_markdown(real_arms_study(ra));
  }

  std::vector<std::string> figures;
  if (opt.figures) figures = make_figures(rd);
  rd.figures = figures;
  write_file_atomic((fs::path(opt.out_dir) / "report.md").string(), report_markdown(rd));
  const std::string summary = claims_text(rd);
  if (opt.html) {
    // the viewer page of every run of the main direction, then report.html linking them
    std::vector<ReportRun> runs;
    std::vector<const Job*> paged;
    for (const auto& j : jobs) {
      for (const auto& v : variants) {
        for (const auto& d : st::kDirections) {
          for (const char* ctrl : {"impedance", "fuzzy"}) {
            if (j.name != st::run_name(ctrl, v.key, d.key)) continue;
            const bool page = std::string(d.key) == main_dir.key;
            runs.push_back({j.name, ctrl, contact_title(v), d.label, page});
            if (page) paged.push_back(&j);
          }
        }
      }
    }
    tracked_parallel_for(paged.size(), opt.jobs, opt.progress, "viewer pages", [&](std::size_t i) {
      const Job& j = *paged[i];
      const fs::path dir = fs::path(opt.out_dir) / "runs" / j.name;
      view::write_run_view(
          j.sc,
          fmt::format("# built by fuzzyforce reproduce huang2003 from {}\n# with contact: {}, "
                      "disturbance direction as in the run's name ({})\n",
                      j.sc.source, to_string(j.sc.contact.model), j.name),
          dir.string(), (dir / "view.html").string(), j.name);
    });
    write_report_html(rd, summary, runs);
  }
  return summary;
}

}  // namespace fuzzyforce
