#pragma once
/// \file serial_chain.hpp
/// Any serial arm (a URDF chain, model/urdf.hpp): n revolute or prismatic joints, rigid bodies
/// with full spatial inertias, a tool centre point, a planar, position or pose task.
///
/// The algorithms are Featherstone's (Rigid Body Dynamics Algorithms, 2008), written in base
/// (world) coordinates with spatial vectors [angular; linear] at the base origin:
///  - a forward pass for the body poses, joint motion subspaces S_i, velocities
///    v_i = v_{i-1} + S_i dq_i and velocity-product accelerations a_i = a_{i-1} + (v_i x S_i) dq_i;
///  - one backward pass from the tip for RNEA (eq. 5.9-5.11 of the book), C(q, dq) dq =
///    sum_j S_j^T sum_{i>=j} f_i with f_i = I_i a_i + v_i x* I_i v_i, and CRBA (Sect. 6.2),
///    M_ij = S_j^T Ic_i S_i over the composite inertias Ic_i, which also give the gravity torques
///    G(q) from each subtree's mass and first moment;
///  - the tool point's Jacobian columns from S_j and dJ/dt dq from the tool body's acceleration.
/// A spatial inertia is kept as (m, h = m c, I_O), mass, first moment and rotational inertia
/// about the base origin, so that sums of bodies are sums of numbers. The constructor turns
/// every joint frame about its origin so that the joint axis is its z axis: a joint's motion is
/// then a rotation about z, two columns of the frame mixed by cos q and sin q, and its axis in
/// base coordinates is the frame's third column. compute() allocates nothing and never throws;
/// every buffer is on the stack (kMaxDof bodies).

#include <Eigen/Core>
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "fuzzyforce/model/robot_model.hpp"

namespace fuzzyforce {

/// Which coordinates of the tool the task uses.
enum class TaskKind {
  kPlanar,    ///< (x, y) of the tool point in the base frame (2 rows)
  kPosition,  ///< the tool point (3 rows)
  kPose,      ///< the tool point and the tool's orientation: J = [linear; angular] (6 rows)
};

/// Number of task rows of a task kind.
constexpr int task_rows(TaskKind k) noexcept {
  return k == TaskKind::kPlanar ? 2 : k == TaskKind::kPosition ? 3 : 6;
}

/// A rigid transform: a point p in the child frame is R p + t in the parent frame.
struct Transform {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Transform operator*(const Transform& o) const { return {R * o.R, R * o.t + t}; }
};

/// A rigid body's inertia in its own frame: mass, centre of mass, inertia about the centre.
struct BodyInertia {
  double mass = 0.0;                                   ///< kg, >= 0
  Eigen::Vector3d com = Eigen::Vector3d::Zero();       ///< m
  Eigen::Matrix3d I_com = Eigen::Matrix3d::Zero();     ///< kg m^2, symmetric positive semidefinite
  /// The same inertia expressed in a parent frame where this frame sits at `X`.
  BodyInertia transformed(const Transform& X) const;
  /// The sum of two inertias given in the same frame (parallel-axis theorem).
  BodyInertia operator+(const BodyInertia& o) const;
};

/// One moving joint and the body it moves.
struct ChainJoint {
  std::string name;
  bool prismatic = false;
  Transform X_tree;                               ///< the joint frame in the previous body's frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit, in the joint frame
  BodyInertia body;                               ///< in the joint frame (fixed links merged)
  JointLimits limits;
  double damping = 0.0;   ///< URDF `dynamics damping`, N m s/rad (N s/m), >= 0
  double friction = 0.0;  ///< URDF `dynamics friction` (Coulomb), N m (N), >= 0
};

/// The speed below which a joint's Coulomb friction is regularized: F tanh(dq / kJointFrictionSpeed),
/// rad/s (m/s for a prismatic joint).
inline constexpr double kJointFrictionSpeed = 1e-2;

/// Everything that defines a chain (what model/urdf.hpp reads).
struct ChainDescription {
  std::vector<ChainJoint> joints;               ///< base to tip, 1..kMaxDof
  Transform tool;                               ///< the tool centre point in the last body's frame
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};     ///< m/s^2, base frame
  TaskKind task = TaskKind::kPosition;
  std::string name = "serial_chain";
  /// The joints' damping and friction act (plant.joint_dynamics: urdf): RobotData::c then holds
  /// C(q, dq) dq + D dq + F tanh(dq / kJointFrictionSpeed), the torques that oppose the motion,
  /// with D and F the diagonal of the joints' `damping` and `friction`. Off by default (a
  /// controller's nominal model never has them).
  bool joint_dynamics = false;
  /// The radius of each link as link_points numbers them (dof() + 1 entries: the base's, then the
  /// body of every moving joint with the fixed links after it), from the largest collision
  /// primitive of its URDF links (else visual; sphere and cylinder: the radius, box: half its
  /// middle side), m; NaN where there is none. Empty: none known.
  std::vector<double> link_radii;
};

/// How messages name the settings of a chain's robot. The defaults are the scenario's keys; a
/// front end with options of its own passes their names (`fuzzyforce dynamics`: --base, --tip,
/// and no name for the robot and its file, which its messages begin with anyway).
struct RobotKeys {
  std::string robot = "robot";       ///< the robot as a whole (its joints, their number)
  std::string file = "robot.file";   ///< the URDF file
  std::string base = "robot.base";   ///< the link the chain starts from
  std::string tip = "robot.tip";     ///< the link the tool is attached to
};

class SerialChain final : public RobotModel {
 public:
  /// Throws std::invalid_argument for an empty or too long chain, a zero axis, a negative mass
  /// or an inertia that is not symmetric positive semidefinite; `keys` name the robot in the
  /// message (`robot: joint j1: expected a nonzero axis, found a zero one`).
  explicit SerialChain(ChainDescription d, const RobotKeys& keys = {});

  int dof() const noexcept override { return static_cast<int>(d_.joints.size()); }
  int task_dim() const noexcept override { return task_rows(d_.task); }
  void compute(const VectorQ& q, const VectorQ& dq, RobotData& data) const noexcept override;
  void coriolis_matrix(const VectorQ& q, const VectorQ& dq, MatrixQ& C) const noexcept override;
  void forward_kinematics(const VectorQ& q, VectorX& x) const noexcept override;
  /// Damped least squares from the q given (a rest posture or the last solution), within the
  /// joint limits; for a redundant task the null space pulls toward the start. `elbow_positive`
  /// is not used.
  bool inverse_kinematics(const VectorX& x, bool elbow_positive, VectorQ& q) const noexcept override;
  /// inverse_kinematics, then for a redundant task a gradient projection toward `rest`: steps
  /// along the null space of J (N (rest - q), N = I - J^+ J), each put back on x by
  /// inverse_kinematics and accepted when it brings q nearer to rest, until no step does. At the
  /// end the null-space component of q - rest vanishes (a stationary point of |q - rest|^2 on the
  /// self-motion manifold) unless a joint limit stops it.
  bool inverse_kinematics_rest(const VectorX& x, bool elbow_positive, const VectorQ& rest,
                               VectorQ& q) const noexcept override;
  /// Position and orientation (a pose task): Levenberg-Marquardt on [p - x; log(R R_tool^T)],
  /// then for more than 6 joints the same pull toward `rest`.
  bool inverse_kinematics_pose(const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                               const VectorQ& rest, VectorQ& q) const noexcept override;
  void tool_frame(const VectorQ& q, Eigen::Vector3d& p, Eigen::Matrix3d& R) const noexcept override;
  int link_points(const VectorQ& q, LinkPoints& out) const noexcept override;
  double link_radius(int k) const noexcept override;
  double kinetic_energy(const VectorQ& q, const VectorQ& dq) const noexcept override;
  double potential_energy(const VectorQ& q) const noexcept override;
  JointLimits joint_limits(int i) const noexcept override {
    return d_.joints[static_cast<std::size_t>(i)].limits;
  }
  const char* type_name() const noexcept override { return "urdf"; }

  const ChainDescription& description() const noexcept { return d_; }
  /// The tool frame (base coordinates) at q.
  Transform tool_pose(const VectorQ& q) const noexcept;

 private:
  /// A moving joint as the algorithms use it, built once by the constructor: the joint frame
  /// turned about its origin so that the joint axis is its +z axis. The joint's motion is then a
  /// rotation about z (two columns of the frame mixed by cos q and sin q, no axis-angle matrix)
  /// or a translation along z, and the axis in base coordinates is the frame's third column.
  struct Link {
    Transform X_tree;  ///< the turned joint frame in the previous link's turned frame (or the base)
    bool prismatic = false;
    BodyInertia body;  ///< the body's inertia in the turned frame
  };
  /// What the forward pass finds at one state (defined in serial_chain.cpp).
  struct Pass;
  /// Forward pass over the links; velocities and accelerations only when dq is given.
  void forward(const VectorQ& q, const VectorQ* dq, Pass& p) const noexcept;

  ChainDescription d_;
  std::array<Link, kMaxDof> links_;  ///< the first dof() are the chain's
  Transform tool_;                    ///< the tool in the last link's turned frame
};

}  // namespace fuzzyforce
