// the task supervisor's sections: phases and safety
#include "fuzzyforce/scenario/detail/phases.hpp"

#include <fmt/format.h>

namespace fuzzyforce::detail {

using schema::between;
using schema::Field;
using schema::non_negative;
using schema::positive;
using schema::Reader;
using schema::show;

namespace {

// a sub-map of phases: absent is fine (the defaults), else a map with these keys
bool section(const Reader& r, const Field& f, std::string_view what,
             const std::vector<std::string_view>& keys) {
  if (!f.node) return false;
  r.require_map(f, what);
  r.check_keys(f, keys);
  return true;
}

}  // namespace

PhasesSpec read_phases(const Reader& r, const Field& f, const SimulationSpec& sim) {
  r.require_map(f, "a map with any of approach, ramp, on_loss, retract");
  r.check_keys(f, {"approach", "ramp", "on_loss", "retract"});
  PhasesSpec p;
  p.enabled = true;
  const Field a = r.child(f, "approach");
  if (section(r, a, "a map with speed, detect_force, timeout, slow_distance, slow_speed",
              {"speed", "detect_force", "timeout", "slow_distance", "slow_speed"})) {
    auto& s = p.approach;
    s.speed = r.number_or(r.child(a, "speed"), positive("m/s"), s.speed);
    s.detect_force = r.number_or(r.child(a, "detect_force"), positive("N"), s.detect_force);
    s.timeout = r.number_or(r.child(a, "timeout"), positive("s"), s.timeout);
    const Field sd = r.child(a, "slow_distance");
    const Field ss = r.child(a, "slow_speed");
    s.slow_distance = r.number_or(sd, non_negative("m"), s.slow_distance);
    if (s.slow_distance > 0.0) {
      if (!ss.node) r.expected(ss, "slow_speed (m/s, > 0) together with slow_distance");
      s.slow_speed = r.number(ss, between(0.0, true, s.speed, false, "m/s",
                                          fmt::format("> 0 and <= phases.approach.speed = {}",
                                                      show(s.speed))));
    } else if (ss.node) {
      r.expected(ss, "slow_speed only together with a slow_distance > 0",
                 "slow_speed without slow_distance");
    }
  }
  const Field ramp = r.child(f, "ramp");
  if (section(r, ramp, "a map with rate", {"rate"})) {
    p.ramp.rate = r.number_or(r.child(ramp, "rate"), positive("N/s"), p.ramp.rate);
  }
  const Field loss = r.child(f, "on_loss");
  if (section(r, loss, "a map with detect_below, hold, reapproach",
              {"detect_below", "hold", "reapproach"})) {
    auto& l = p.on_loss;
    l.detect_below = r.number_or(r.child(loss, "detect_below"), positive("N"), l.detect_below);
    l.hold = r.number_or(r.child(loss, "hold"), non_negative("s"), l.hold);
    const Field re = r.child(loss, "reapproach");
    if (re.node) l.reapproach = r.choice(re, {"false", "true"}) == 1;
  }
  if (p.on_loss.detect_below >= p.approach.detect_force) {
    r.expected(r.child(loss, "detect_below"),
               fmt::format("< phases.approach.detect_force = {} N (a loss below the contact "
                           "threshold)",
                           show(p.approach.detect_force)),
               show(p.on_loss.detect_below));
  }
  const Field ret = r.child(f, "retract");
  if (section(r, ret, "a map with at, speed, distance", {"at", "speed", "distance"})) {
    auto& t = p.retract;
    t.enabled = true;
    t.at = r.number(r.child(ret, "at"),
                    between(0.0, true, sim.duration, true, "s",
                            fmt::format("in (0, simulation.duration) = (0, {})",
                                        show(sim.duration))));
    t.speed = r.number_or(r.child(ret, "speed"), positive("m/s"), t.speed);
    t.distance = r.number_or(r.child(ret, "distance"), positive("m"), t.distance);
  }
  return p;
}

SafetySpec read_safety(const Reader& r, const Field& f) {
  r.require_map(f, "a map with any of max_force, max_tool_speed, max_force_rate");
  r.check_keys(f, {"max_force", "max_tool_speed", "max_force_rate"});
  SafetySpec s;
  s.max_force = r.number_or(r.child(f, "max_force"), positive("N"), s.max_force);
  s.max_tool_speed = r.number_or(r.child(f, "max_tool_speed"), positive("m/s"), s.max_tool_speed);
  s.max_force_rate = r.number_or(r.child(f, "max_force_rate"), positive("N/s"), s.max_force_rate);
  return s;
}

}  // namespace fuzzyforce::detail
