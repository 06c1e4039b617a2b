// the task supervisor's state machine (sim/supervisor.hpp)
#include "fuzzyforce/sim/supervisor.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace fuzzyforce {

Supervisor::Supervisor(const PhasesSpec& phases, const SafetySpec& safety,
                       double f_desired) noexcept
    : ph_(phases), safety_(safety), f_desired_(f_desired) {
  st_.phase = ph_.enabled ? Phase::kApproach : Phase::kTrack;
}

void Supervisor::enter(Phase p, double t, double rho, double rate) noexcept {
  st_.phase = p;
  st_.t_phase = t;
  st_.rho0 = rho;
  st_.t0 = t;
  st_.rate = rate;
}

void Supervisor::begin(const SupervisorObservation& o) noexcept {
  if (st_.phase == Phase::kApproach) enter(Phase::kApproach, o.t, o.offset, -ph_.approach.speed);
  st_.t_prev = -1.0;
}

void Supervisor::start_ramp(const SupervisorObservation& o) noexcept {
  // contact: f_d ramps from the detected force, the reference offset from the current one to 0
  const double f0 = std::min(o.fn, f_desired_);
  const double T = std::max(0.0, (f_desired_ - f0) / ph_.ramp.rate);
  enter(Phase::kRamp, o.t, o.offset, T > 0.0 ? -o.offset / T : 0.0);
  st_.f0 = f0;
  st_.t_ramp_end = o.t + T;
  st_.t_below = -1.0;
}

bool Supervisor::check_safety(const SupervisorObservation& o) noexcept {
  // the first limit exceeded, in the order of the keys
  const double dt = o.t - st_.t_prev;
  const double rate = st_.t_prev >= 0.0 && dt > 0.0 ? (o.fn - st_.fn_prev) / dt : 0.0;
  st_.fn_prev = o.fn;
  st_.t_prev = o.t;
  SafetyLimit hit = SafetyLimit::kNone;
  double value = 0.0, bound = 0.0;
  if (safety_.max_force > 0.0 && o.fn > safety_.max_force) {
    hit = SafetyLimit::kMaxForce, value = o.fn, bound = safety_.max_force;
  } else if (safety_.max_tool_speed > 0.0 && o.speed > safety_.max_tool_speed) {
    hit = SafetyLimit::kMaxToolSpeed, value = o.speed, bound = safety_.max_tool_speed;
  } else if (safety_.max_force_rate > 0.0 && std::abs(rate) > safety_.max_force_rate) {
    hit = SafetyLimit::kMaxForceRate, value = std::abs(rate), bound = safety_.max_force_rate;
  }
  if (hit == SafetyLimit::kNone) return false;
  st_.outcome = TaskOutcome::kSafetyStop;
  st_.limit = hit;
  st_.limit_value = value;
  st_.limit_bound = bound;
  st_.limit_t = o.t;
  enter(Phase::kStop, o.t, o.offset, 0.0);
  return true;
}

unsigned Supervisor::observe(const SupervisorObservation& o) noexcept {
  if (st_.phase == Phase::kStop) return 0u;
  const Phase before = st_.phase;
  unsigned events = 0u;
  if (check_safety(o)) return kPhaseChanged;
  const auto& a = ph_.approach;
  if (ph_.retract.enabled && !st_.retracted && o.t >= ph_.retract.at - 1e-12 &&
      st_.phase != Phase::kHold) {
    st_.retracted = true;
    enter(Phase::kRetract, o.t, o.offset, ph_.retract.speed);
    return kPhaseChanged;
  }
  switch (st_.phase) {
    case Phase::kApproach: {
      if (o.fn >= a.detect_force) {
        start_ramp(o);
      } else if (o.t - st_.t_phase > a.timeout) {
        st_.outcome = TaskOutcome::kNoContact;
        st_.timeout_t = o.t;
        enter(Phase::kHold, o.t, o.offset, 0.0);
      } else {
        // the guarded move's reference continues from where it is, at the speed of this zone
        const bool slow = a.slow_distance > 0.0 && o.gap < a.slow_distance;
        const double rho = st_.rho0 + st_.rate * (o.t - st_.t0);
        st_.rho0 = rho;
        st_.t0 = o.t;
        st_.rate = -(slow ? a.slow_speed : a.speed);
      }
      break;
    }
    case Phase::kRamp:
    case Phase::kTrack: {
      const bool reapproach = ph_.enabled && ph_.on_loss.reapproach;
      if (reapproach && o.fn < ph_.on_loss.detect_below) {
        if (st_.t_below < 0.0) {
          st_.t_below = o.t;
          events |= kSaveLaw;
        } else if (o.t - st_.t_below >= ph_.on_loss.hold - 1e-12) {
          // a loss: the law's state goes back to before it, the outward motion is braked
          enter(Phase::kBrake, o.t, o.offset, 0.0);
          st_.t_below = -1.0;
          events |= kRestoreLaw;
          break;
        }
      } else {
        st_.t_below = -1.0;
      }
      if (st_.phase == Phase::kRamp && o.t >= st_.t_ramp_end - 1e-12) {
        enter(Phase::kTrack, o.t, 0.0, 0.0);
      }
      break;
    }
    case Phase::kBrake:
      if (o.fn >= a.detect_force) {
        start_ramp(o);  // the contact came back while braking: ramp again from here
      } else if (o.vn <= a.speed) {
        ++st_.reapproaches;
        enter(Phase::kApproach, o.t, o.offset, -a.speed);
      }
      break;
    case Phase::kRetract:
      if (o.t - st_.t_phase >= ph_.retract.distance / ph_.retract.speed - 1e-12) {
        enter(Phase::kHold, o.t, st_.rho0 + ph_.retract.distance, 0.0);
      }
      break;
    case Phase::kHold:
    case Phase::kStop:
    case Phase::kNone:
      break;
  }
  if (st_.phase != before) events |= kPhaseChanged;
  return events;
}

SupervisorCommand Supervisor::command(double t) const noexcept {
  SupervisorCommand c;
  c.f_d = f_desired_;
  const double rho = st_.rho0 + st_.rate * (t - st_.t0);
  switch (st_.phase) {
    case Phase::kRamp:
      if (t < st_.t_ramp_end) {
        c.f_d = st_.f0 + ph_.ramp.rate * (t - st_.t_phase);
        c.offset = rho;
        c.offset_rate = st_.rate;
      }
      break;
    case Phase::kTrack:
    case Phase::kNone:
      break;
    case Phase::kApproach:
    case Phase::kBrake:
      c.law = false;
      c.offset = rho;
      c.offset_rate = st_.rate;
      break;
    case Phase::kRetract: {
      c.law = false;
      const double end = st_.t_phase + ph_.retract.distance / ph_.retract.speed;
      c.offset = t < end ? rho : st_.rho0 + ph_.retract.distance;
      c.offset_rate = t < end ? st_.rate : 0.0;
      break;
    }
    case Phase::kHold:
    case Phase::kStop:
      c.law = false;
      c.frozen = true;
      break;
  }
  return c;
}

std::string_view Supervisor::status() const noexcept {
  switch (st_.outcome) {
    case TaskOutcome::kSafetyStop:
      return "safety_stop";
    case TaskOutcome::kNoContact:
      return "no_contact";
    case TaskOutcome::kOk:
      break;
  }
  return "ok";
}

std::string Supervisor::reason() const {
  if (st_.outcome == TaskOutcome::kNoContact) {
    return fmt::format(
        "phases.approach.timeout: no contact (measured normal force >= {:.4g} N) within {:.4g} s "
        "of the approach, at t = {:.6g} s",
        ph_.approach.detect_force, ph_.approach.timeout, st_.timeout_t);
  }
  if (st_.outcome != TaskOutcome::kSafetyStop) return {};
  const char* name = "max_force";
  const char* unit = "N";
  if (st_.limit == SafetyLimit::kMaxToolSpeed) name = "max_tool_speed", unit = "m/s";
  if (st_.limit == SafetyLimit::kMaxForceRate) name = "max_force_rate", unit = "N/s";
  return fmt::format("{}: {:.6g} {} > {:.6g} {} at t = {:.6g} s", name, st_.limit_value, unit,
                     st_.limit_bound, unit, st_.limit_t);
}

}  // namespace fuzzyforce
