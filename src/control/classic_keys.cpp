// the keys of the classic force controllers (docs/controllers.md, docs/scenario.md)
#include "keys.hpp"

namespace fuzzyforce::detail {

namespace {

// a force PI: kp, ki, damping (when the type has one), integral_limit
void read_force_gains(const Reader& r, const Field& map, bool has_damping, const char* kp_unit,
                      const char* ki_unit, const char* damping_unit, const char* limit_unit,
                      ClassicSpec::ForceGains& g) {
  const Field f = r.child(map, "force_gains");
  if (!f.node) return;
  if (has_damping) {
    r.require_map(f, "a map with any of kp, ki, damping, integral_limit");
    r.check_keys(f, {"kp", "ki", "damping", "integral_limit"});
    g.damping = r.number_or(r.child(f, "damping"), non_negative(damping_unit), g.damping);
  } else {
    r.require_map(f, "a map with any of kp, ki, integral_limit");
    r.check_keys(f, {"kp", "ki", "integral_limit"});
  }
  g.kp = r.number_or(r.child(f, "kp"), non_negative(kp_unit), g.kp);
  g.ki = r.number_or(r.child(f, "ki"), non_negative(ki_unit), g.ki);
  g.integral_limit =
      r.number_or(r.child(f, "integral_limit"), positive(limit_unit), g.integral_limit);
}

// a PD: stiffness, damping
void read_pd(const Reader& r, const Field& map, std::string_view key, const char* k_unit,
             const char* d_unit, ClassicSpec::Pd& g) {
  const Field f = r.child(map, key);
  if (!f.node) return;
  r.require_map(f, "a map with stiffness and damping");
  r.check_keys(f, {"stiffness", "damping"});
  g.stiffness = r.number_or(r.child(f, "stiffness"), non_negative(k_unit), g.stiffness);
  g.damping = r.number_or(r.child(f, "damping"), non_negative(d_unit), g.damping);
}

// one direction of the admittance: mass, damping, stiffness
void read_admittance_direction(const Reader& r, const Field& map, std::string_view key,
                               ClassicSpec::Admittance& a) {
  const Field f = r.child(map, key);
  if (!f.node) return;
  r.require_map(f, "a map with mass, damping and stiffness");
  r.check_keys(f, {"mass", "damping", "stiffness"});
  a.mass = r.number_or(r.child(f, "mass"), positive("kg"), a.mass);
  a.damping = r.number_or(r.child(f, "damping"), non_negative("N s/m"), a.damping);
  a.stiffness = r.number_or(r.child(f, "stiffness"), non_negative("N/m"), a.stiffness);
}

}  // namespace

void read_force_pi_keys(const Reader& r, const Field& f, ControllerSpec& spec) {
  read_force_gains(r, f, true, "", "1/s", "N s/m", "N", spec.classic.force_pi);
  read_pd(r, f, "motion", "N/m", "N s/m", spec.classic.force_pi_motion);
}

void read_impedance_force_tracking_keys(const Reader& r, const Field& f, ControllerSpec& spec) {
  ClassicSpec& c = spec.classic;
  // eq. 7's parameters as for impedance; the adapted offset acts through k_m > 0
  spec.inertia = r.number(r.child(f, "inertia"), positive("kg"));
  spec.damping = r.number(r.child(f, "damping"), non_negative("N s/m"));
  spec.stiffness = r.number(r.child(f, "stiffness"), positive("N/m"));
  const Field a = r.child(f, "adaptation");
  if (a.node) {
    r.require_map(a, "a map with rate and max_offset");
    r.check_keys(a, {"rate", "max_offset"});
    c.adaptation_rate = r.number_or(r.child(a, "rate"), non_negative("m/(N s)"), c.adaptation_rate);
    c.adaptation_max_offset =
        r.number_or(r.child(a, "max_offset"), positive("m"), c.adaptation_max_offset);
  }
}

void read_admittance_keys(const Reader& r, const Field& f, ControllerSpec& spec) {
  ClassicSpec& c = spec.classic;
  const Field a = r.child(f, "admittance");
  if (a.node) {
    r.require_map(a, "a map with normal, tangent and max_offset");
    r.check_keys(a, {"normal", "tangent", "max_offset"});
    read_admittance_direction(r, a, "normal", c.admittance_normal);
    read_admittance_direction(r, a, "tangent", c.admittance_tangent);
    c.admittance_max_offset =
        r.number_or(r.child(a, "max_offset"), positive("m"), c.admittance_max_offset);
  }
  const Field inner = r.child(f, "inner_loop");
  if (inner.node) {
    r.require_map(inner, "a map with bandwidth and damping_ratio");
    r.check_keys(inner, {"bandwidth", "damping_ratio"});
    c.inner_bandwidth = r.number_or(r.child(inner, "bandwidth"), positive("Hz"), c.inner_bandwidth);
    c.inner_damping_ratio =
        r.number_or(r.child(inner, "damping_ratio"), positive(""), c.inner_damping_ratio);
  }
}

void read_hybrid_keys(const Reader& r, const Field& f, ControllerSpec& spec) {
  read_force_gains(r, f, true, "", "1/s", "1/s", "N", spec.classic.hybrid);
  read_pd(r, f, "position", "1/s^2", "1/s", spec.classic.hybrid_position);
}

void read_parallel_keys(const Reader& r, const Field& f, ControllerSpec& spec) {
  read_force_gains(r, f, false, "m/N", "m/(N s)", "", "m", spec.classic.parallel);
  read_pd(r, f, "position", "1/s^2", "1/s", spec.classic.parallel_position);
}

}  // namespace fuzzyforce::detail
