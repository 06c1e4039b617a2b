#pragma once
// The paper's arm as an Orocos KDL chain, shared by tests/model/kdl_check.cpp (which proves it
// equal to Planar2Link) and the KDL rows of the benchmarks (bench/kdl_bench.cpp): two RotZ
// joints, each segment ending at the next joint, the link's inertia given about its centre of
// mass (lc - l along x from the segment's tip frame; only Izz enters a motion about z).

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>
#include <string>

#include "fuzzyforce/model/planar_2link.hpp"

namespace fuzzyforce::testing {

inline KDL::Chain kdl_chain(const Planar2LinkParams& p) {
  KDL::Chain c;
  for (int i = 0; i < 2; ++i) {
    const KDL::RotationalInertia about_com(0.0, 0.0, p.I[i]);
    const KDL::RigidBodyInertia in_tip_frame(p.m[i], KDL::Vector(p.lc[i] - p.l[i], 0.0, 0.0),
                                             about_com);
    c.addSegment(KDL::Segment("link" + std::to_string(i + 1), KDL::Joint(KDL::Joint::RotZ),
                              KDL::Frame(KDL::Vector(p.l[i], 0.0, 0.0)), in_tip_frame));
  }
  return c;
}

}  // namespace fuzzyforce::testing
