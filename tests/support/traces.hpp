#pragma once
// Two simulations stepped side by side: whether their normal forces part within a number of
// steps (a check that a changed parameter changes the run, so that an equality elsewhere is not
// an equality of two runs that ignore it).

#include <gtest/gtest.h>

#include "fuzzyforce/sim/simulator.hpp"

namespace fuzzyforce::testing {

/// True when the two runs' normal forces differ at some step of the first `steps`; every step
/// must succeed.
inline bool forces_part(Simulator& a, Simulator& b, int steps) {
  for (int k = 0; k < steps; ++k) {
    EXPECT_EQ(a.step(), Status::kOk) << a.failure();
    EXPECT_EQ(b.step(), Status::kOk) << b.failure();
    if (a.sample().fn != b.sample().fn) return true;
  }
  return false;
}

}  // namespace fuzzyforce::testing
