#include "fuzzyforce/sim/run.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "fuzzyforce/io/recorder.hpp"
#include "fuzzyforce/sim/simulator.hpp"
#include "fuzzyforce/sim/timeseries.hpp"

namespace fuzzyforce {

void add_supervisor_outcome(const Simulator& sim, Metrics& m) {
  // the supervisor ended the task: safety_stop or no_contact, never a silent ok
  const Supervisor* sup = sim.supervisor();
  if (sup == nullptr || sup->state().outcome == TaskOutcome::kOk) return;
  m.ok = false;
  m.status = std::string(sup->status());
  if (sup->state().outcome == TaskOutcome::kSafetyStop) {
    m.safety_stop_reason = sup->reason();
  } else {
    m.failure = sup->reason();
    m.warnings.push_back(m.failure);
  }
}

Metrics run_scenario(const Scenario& sc, const RunOptions& opt) {
  return run_scenario(sc, opt, nullptr);
}

Metrics run_scenario(const Scenario& sc, const RunOptions& opt,
                     std::unique_ptr<Controller> controller) {
  const auto t_start = std::chrono::steady_clock::now();
  Simulator sim(sc, std::move(controller));
  double t_dist = std::numeric_limits<double>::infinity();
  for (const auto& d : sc.disturbances) t_dist = std::min(t_dist, d.start);
  MetricsAccumulator acc(sc.metrics.from, sc.force.desired, sc.force.max, t_dist);
  acc.set_joint_speed_limits(sim.plant());
  acc.set_links(sim.plant(), sim.surface());

  const bool phase = sc.phases.enabled;  // the phase column only when phases are on
  std::unique_ptr<TimeseriesRecorder> rec;
  const long every = std::max(1L, std::lround(sc.output.sample_period / sc.simulation.dt));
  if (!opt.out_dir.empty()) {
    rec = std::make_unique<TimeseriesRecorder>(opt.out_dir + "/timeseries.csv", sim.plant().dof(),
                                               sim.plant().task_dim(),
                                               sim.controller().strength_names(), 4096, phase);
    rec->push(sim.sample());
  }
  // the in-memory rows: the recorder's, sized for every sample of the whole run
  const bool spatial = sim.plant().task_dim() != 2;
  const std::size_t n_strengths = sim.controller().strength_names().size();
  const auto keep = [&] {
    const std::size_t at = opt.table->values.size();
    opt.table->values.resize(at + opt.table->columns.size());
    timeseries_row(sim.sample(), n_strengths, spatial, opt.table->values.data() + at, phase);
  };
  if (opt.table) {
    opt.table->columns = timeseries_columns(sim.plant().dof(), sim.plant().task_dim(),
                                            sim.controller().strength_names(), phase);
    opt.table->values.clear();
    opt.table->values.reserve(opt.table->columns.size() *
                              static_cast<std::size_t>(sim.total_steps() / every + 2));
    keep();
  }
  acc.add(sim.sample(), 0.0);

  const Status st = step_until(sim, sim.total_steps(), &acc, [&](const Simulator& s) {
    if (opt.stop_on_separation && acc.separations() > 0) return false;
    if (rec && s.step_index() % every == 0) {
      if (rec->full()) rec->flush();
      rec->push(s.sample());
    }
    if (opt.table && s.step_index() % every == 0) keep();
    return true;
  });
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  Metrics m = acc.finish(sim.step_index(), wall);
  m.warnings.insert(m.warnings.begin(), sim.warnings().begin(), sim.warnings().end());
  m.plant_engine = to_string(sim.scenario().plant_engine);
  if (st != Status::kOk) {
    m.ok = false;
    m.status = "failed";
    m.failure = sim.failure();
  } else {
    add_supervisor_outcome(sim, m);
  }
  if (rec) {
    rec->close();
    write_file_atomic(opt.out_dir + "/metrics.json", m.to_json());
  }
  return m;
}

}  // namespace fuzzyforce
