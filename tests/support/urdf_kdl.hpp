#pragma once
// A URDF chain as Orocos KDL sees it, shared by tests/model/urdf_kdl_check.cpp (which proves it
// equal to SerialChain) and the 6- and 7-joint KDL rows of the benchmarks
// (bench/urdf_kdl_bench.cpp): kdl_parser reads the URDF text into a tree, tree.getChain(base,
// tip) takes the chain (fixed joints stay fixed segments; KDL ignores an inertia on the root
// link and keeps each segment's inertia in its own tip frame, kdl_parser does that conversion),
// and an optional tool is one more fixed segment carrying the payload's inertia in the tool
// frame.

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/joint.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <optional>
#include <string>

#include "fuzzyforce/model/serial_chain.hpp"

namespace fuzzyforce::testing {

inline KDL::Frame to_kdl(const Transform& X) {
  return KDL::Frame(KDL::Rotation(X.R(0, 0), X.R(0, 1), X.R(0, 2), X.R(1, 0), X.R(1, 1), X.R(1, 2),
                                  X.R(2, 0), X.R(2, 1), X.R(2, 2)),
                    KDL::Vector(X.t.x(), X.t.y(), X.t.z()));
}

inline KDL::RigidBodyInertia to_kdl(const BodyInertia& b) {
  const Eigen::Matrix3d& I = b.I_com;
  return KDL::RigidBodyInertia(
      b.mass, KDL::Vector(b.com.x(), b.com.y(), b.com.z()),
      KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
}

/// The chain from `base` to `tip` of the URDF text `xml` as kdl_parser reads it, with a fixed
/// segment "tool" at `tool` (in the tip link's frame) carrying `payload` (zero inertia without
/// one) when a tool is given. Returns false with `error` set when kdl_parser cannot read the
/// text or the links are not a chain.
inline bool kdl_urdf_chain(const std::string& xml, const std::string& base, const std::string& tip,
                           const std::optional<Transform>& tool,
                           const std::optional<BodyInertia>& payload, KDL::Chain& chain,
                           std::string& error) {
  KDL::Tree tree;
  if (!kdl_parser::treeFromString(xml, tree)) {
    error = "kdl_parser cannot read the URDF";
    return false;
  }
  chain = KDL::Chain();
  if (!tree.getChain(base, tip, chain)) {
    error = "KDL finds no chain " + base + " -> " + tip;
    return false;
  }
  if (tool) {
    chain.addSegment(KDL::Segment("tool", KDL::Joint(KDL::Joint::Fixed), to_kdl(*tool),
                                  payload ? to_kdl(*payload) : KDL::RigidBodyInertia::Zero()));
  }
  return true;
}

}  // namespace fuzzyforce::testing
