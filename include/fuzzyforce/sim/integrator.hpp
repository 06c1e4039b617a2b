#pragma once
/// \file integrator.hpp
/// Fixed-step integrators of the arm's second-order dynamics over the state (q, dq). The
/// acceleration comes from a callable `f(t, q, dq) -> Status` (the simulator's evaluation of one
/// stage: kinematics, contact, control, eq. 1) that leaves it in `qdd`, a vector of the
/// evaluator's workspace; so an integrator knows nothing of contact or control. noexcept, no
/// heap.

#include "fuzzyforce/core/fixed_size.hpp"
#include "fuzzyforce/core/types.hpp"
#include "fuzzyforce/sim/spec.hpp"

namespace fuzzyforce {

/// Advance (q, dq) by h from time t, where qdd0 is the acceleration already evaluated at the
/// start (t, q, dq).
///  - kSemiImplicitEuler: dq += h qdd0, q += h dq (symplectic for a separable system);
///  - kRk4: classical Runge-Kutta 4 on (q, dq), three more evaluations of f.
/// On a failing evaluation the status is returned and (q, dq) are left unchanged.
/// N: the number of joints when known at compile time (the fixed-size path of the planar arm,
/// core/fixed_size.hpp; q.size() must then be N), else kAnySize; the same arithmetic either way.
template <int N = kAnySize, class Accel>
Status integrate(IntegratorType type, double t, double h, const VectorQ& qdd0, Accel&& f,
                 const VectorQ& qdd, VectorQ& q, VectorQ& dq) noexcept {
  if (type == IntegratorType::kSemiImplicitEuler) {
    sized<N>(dq) += h * sized<N>(qdd0);
    sized<N>(q) += h * sized<N>(dq);
    return Status::kOk;
  }
  using Vec = SizedVector<N, kMaxDof>;
  const Vec q0 = sized<N>(q), dq0 = sized<N>(dq);
  Vec sum_v = dq0, sum_a = sized<N>(qdd0);
  // the stage's arguments (what f reads)
  VectorQ qs(q.size()), vs(q.size());
  // k2 at the midpoint along k1
  sized<N>(vs) = dq0 + 0.5 * h * sized<N>(qdd0);
  sized<N>(qs) = q0 + 0.5 * h * dq0;
  Status st = f(t + 0.5 * h, qs, vs);
  if (st != Status::kOk) return st;
  const Vec v2 = sized<N>(vs);
  sum_v += 2.0 * v2;
  sum_a += 2.0 * sized<N>(qdd);
  // k3 at the midpoint along k2
  sized<N>(vs) = dq0 + 0.5 * h * sized<N>(qdd);
  sized<N>(qs) = q0 + 0.5 * h * v2;
  st = f(t + 0.5 * h, qs, vs);
  if (st != Status::kOk) return st;
  const Vec v3 = sized<N>(vs);
  sum_v += 2.0 * v3;
  sum_a += 2.0 * sized<N>(qdd);
  // k4 at the end along k3
  sized<N>(vs) = dq0 + h * sized<N>(qdd);
  sized<N>(qs) = q0 + h * v3;
  st = f(t + h, qs, vs);
  if (st != Status::kOk) return st;
  sum_v += sized<N>(vs);
  sum_a += sized<N>(qdd);
  sized<N>(q) = q0 + (h / 6.0) * sum_v;
  sized<N>(dq) = dq0 + (h / 6.0) * sum_a;
  return Status::kOk;
}

}  // namespace fuzzyforce
