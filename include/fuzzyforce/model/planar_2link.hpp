#pragma once
/// \file planar_2link.hpp
/// The paper's arm (Section 4, Fig. 3): two revolute joints in a plane, q1 measured from the x
/// axis, q2 relative to link 1, base at the origin. Closed-form M, C, G, phi, J, dJ/dt dq.

#include <array>

#include "fuzzyforce/model/robot_model.hpp"
#include "fuzzyforce/model/spec.hpp"

namespace fuzzyforce {

/// Physical parameters, SI units. Link i has length l, mass m, centre of mass at distance lc
/// from its joint along the link, and inertia I about its centre of mass (axis normal to the
/// plane).
struct Planar2LinkParams {
  std::array<double, 2> l{0.6, 0.6};
  std::array<double, 2> m{0.1, 0.1};
  std::array<double, 2> lc{0.3, 0.3};
  std::array<double, 2> I{0.3, 0.3};
  std::array<double, 2> gravity{0.0, -9.81};
};

/// The parameters of a planar_2link robot spec (two values per list, gravity in the plane).
/// Throws std::invalid_argument naming the key for a list of another length.
Planar2LinkParams planar_2link_params(const RobotSpec& spec);

class Planar2Link final : public RobotModel {
 public:
  /// Throws std::invalid_argument for non-physical parameters (expected/got in the message).
  explicit Planar2Link(const Planar2LinkParams& p);

  int dof() const noexcept override { return 2; }
  int task_dim() const noexcept override { return 2; }
  void compute(const VectorQ& q, const VectorQ& dq, RobotData& data) const noexcept override;
  void coriolis_matrix(const VectorQ& q, const VectorQ& dq, MatrixQ& C) const noexcept override;
  void forward_kinematics(const VectorQ& q, VectorX& x) const noexcept override;
  bool inverse_kinematics(const VectorX& x, bool elbow_positive, VectorQ& q) const noexcept override;
  void tool_frame(const VectorQ& q, Eigen::Vector3d& p, Eigen::Matrix3d& R) const noexcept override;
  /// The base, joint 1 (at the base), the elbow and the tool point, z = 0.
  int link_points(const VectorQ& q, LinkPoints& out) const noexcept override;
  double kinetic_energy(const VectorQ& q, const VectorQ& dq) const noexcept override;
  double potential_energy(const VectorQ& q) const noexcept override;
  const char* type_name() const noexcept override { return "planar_2link"; }

  const Planar2LinkParams& params() const noexcept { return p_; }
  /// Largest and smallest reachable distance from the base, m.
  double max_reach() const noexcept { return p_.l[0] + p_.l[1]; }
  double min_reach() const noexcept;

 private:
  Planar2LinkParams p_;
};

}  // namespace fuzzyforce
