#pragma once
/// \file robot_model.hpp
/// Joint-space dynamics of a rigid arm (paper eq. 1-3) and its task-space form (eq. 4).
///
///   M(q) qdd + C(q, dq) dq + G(q) = tau + J(q)^T f            (eq. 1)
///   r = phi(q),  r_dot = J(q) dq                              (eq. 2-3)
///
/// Model/data split as in Pinocchio: a RobotModel is immutable after construction; every buffer
/// lives in a RobotData sized once by make_data(). compute() fills the whole RobotData in one
/// call (one virtual call per integrator stage), allocates nothing and never throws.

#include <Eigen/Core>
#include <array>
#include <limits>
#include <memory>

#include "fuzzyforce/core/types.hpp"

namespace fuzzyforce {

/// Everything the controllers and the simulator need at one state (q, dq).
struct RobotData {
  MatrixQ M;        ///< inertia matrix M(q) (dof x dof), kg m^2
  /// Coriolis and centrifugal torques C(q, dq) dq (dof), N m; a plant with joint dynamics adds
  /// its joints' damping and friction torques (ChainDescription::joint_dynamics)
  VectorQ c;
  VectorQ g;        ///< gravity torques G(q) (dof), N m
  VectorX x;        ///< tool position phi(q), m: 2 rows for a planar task, else 3
  /// tool rotation in the base frame (a planar arm turns about the base z axis), the R of
  /// RobotModel::tool_frame at the same q
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  VectorX xdot;     ///< task velocity J dq (task_dim): m/s, and rad/s for a pose's angular rows
  MatrixXQ J;       ///< end-effector Jacobian (task_dim x dof)
  VectorX Jdot_dq;  ///< dJ/dt dq (task_dim), m/s^2
};

/// Limits of a joint (URDF `limit`); infinite where not given (a continuous joint has no
/// position limits, the planar arm none at all).
struct JointLimits {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double lower = -kInf, upper = kInf;  ///< rad or m
  double velocity = kInf;              ///< rad/s or m/s, > 0
  double effort = kInf;                ///< N m or N, > 0
};

/// The ends of an arm's links (RobotModel::link_points): at most the base, kMaxDof joint origins
/// and the tool centre point.
using LinkPoints = std::array<Eigen::Vector3d, kMaxDof + 2>;

/// An arm: n revolute or prismatic joints, an end-effector point in a 2-D or 3-D task space.
class RobotModel {
 public:
  virtual ~RobotModel() = default;
  /// Number of joints (<= kMaxDof).
  virtual int dof() const noexcept = 0;
  /// Task-space dimension (<= kMaxTask).
  virtual int task_dim() const noexcept = 0;
  /// Fill every field of `data` at (q, dq). \param[in] q joints (dim dof). \param[in] dq (dim dof).
  virtual void compute(const VectorQ& q, const VectorQ& dq, RobotData& data) const noexcept = 0;
  /// The Coriolis matrix C(q, dq) (dof x dof) whose product with dq is RobotData::c, chosen so
  /// that dM/dt - 2C is skew-symmetric (paper Property 2).
  virtual void coriolis_matrix(const VectorQ& q, const VectorQ& dq, MatrixQ& C) const noexcept = 0;
  /// End-effector position phi(q) (eq. 2).
  virtual void forward_kinematics(const VectorQ& q, VectorX& x) const noexcept = 0;
  /// Joint positions reaching x; `elbow_positive` picks the branch (sign of q2 for the 2-link arm).
  /// \param[in,out] q in: where an iterative solver starts (a rest posture or the last solution,
  /// dim dof; closed forms ignore it); out: the solution.
  /// \return false when x is out of reach (q is then not a solution).
  virtual bool inverse_kinematics(const VectorX& x, bool elbow_positive, VectorQ& q) const noexcept = 0;
  /// Inverse kinematics with a rest posture: for a redundant task (more joints than task
  /// rows), among the solutions reachable from q the one nearest to `rest` along the self-motion
  /// manifold (the null space of J pulls q toward rest, initial.q_rest of a scenario). For a
  /// non-redundant task this is inverse_kinematics (the default here).
  /// \param[in] rest the rest posture (dim dof).  \param[in,out] q as for inverse_kinematics.
  virtual bool inverse_kinematics_rest(const VectorX& x, bool elbow_positive, const VectorQ& rest,
                                       VectorQ& q) const noexcept {
    (void)rest;
    return inverse_kinematics(x, elbow_positive, q);
  }
  /// Inverse kinematics of a pose task: the tool at position p with rotation R (base frame),
  /// pulled toward `rest` for more joints than 6. Models without a pose task return false.
  virtual bool inverse_kinematics_pose(const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                                       const VectorQ& rest, VectorQ& q) const noexcept {
    (void)p, (void)R, (void)rest, (void)q;
    return false;
  }
  /// The tool frame at q in base coordinates: position p and rotation R (a planar arm turns
  /// about the base z axis and its tool lies at z = 0).
  virtual void tool_frame(const VectorQ& q, Eigen::Vector3d& p, Eigen::Matrix3d& R) const noexcept = 0;
  /// Kinetic energy 1/2 dq^T M dq, J.
  virtual double kinetic_energy(const VectorQ& q, const VectorQ& dq) const noexcept = 0;
  /// Potential energy in the gravity field (zero at the base), J.
  virtual double potential_energy(const VectorQ& q) const noexcept = 0;
  /// The limits of joint i (0 <= i < dof()); unlimited by default (the planar arm).
  virtual JointLimits joint_limits(int i) const noexcept {
    (void)i;
    return {};
  }
  /// The ends of the arm's links at q, base coordinates: the base frame's origin, the origin of
  /// every moving joint's frame from base to tip, then the tool centre point (a planar arm's at
  /// z = 0). Link k runs from out[k] to out[k + 1] (the capsules of the link-workpiece check,
  /// sim/metrics.hpp; two ends may coincide). Returns how many points it wrote (dof() + 2), or 0
  /// for a model that does not say (the default). noexcept, no heap.
  virtual int link_points(const VectorQ& q, LinkPoints& out) const noexcept {
    (void)q, (void)out;
    return 0;
  }
  /// The radius of link k (0 <= k <= dof(), as link_points numbers them) from the robot
  /// description's collision (else visual) primitives, m; NaN where it has none (the default).
  virtual double link_radius(int k) const noexcept {
    (void)k;
    return std::numeric_limits<double>::quiet_NaN();
  }
  /// Short name ("planar_2link").
  virtual const char* type_name() const noexcept = 0;
};

/// A RobotData sized for `model` (the only allocation-free-later step: call at configure).
RobotData make_data(const RobotModel& model);

/// The arm's apparent mass along a unit task direction n at a filled RobotData,
/// m_app = 1 / (n^T J M^-1 J^T n), kg: the mass a contact along n feels (docs/huang2003/report.md).
/// Returns +inf where n is outside the range of J (a singular direction). noexcept, no heap.
double apparent_mass(const RobotData& data, const VectorX& n) noexcept;

/// Task-space dynamics of eq. 4. For a square, invertible Jacobian of at most 3 rows (the
/// paper's planar arm, a 3-joint position task):
///   M_r r_ddot + C_r r_dot + G_r = J^-T tau + f
///   M_r = J^-T M J^-1,  C_r r_dot = J^-T C dq - M_r Jdot dq,  G_r = J^-T G.
/// For any other task (fewer rows than joints: a redundant arm; or a 6-row pose task) the
/// operational-space form of Khatib (1987), which reduces to the above for a square J:
///   Lambda = (J M^-1 J^T)^-1,  Jbar = M^-1 J^T Lambda (the dynamically consistent inverse),
///   mu = Jbar^T C dq - Lambda Jdot dq,  p = Jbar^T G,
/// stored in Mr, Cr_rdot and Gr; the torques that leave the task unaccelerated are N^T tau_0
/// with N^T = I - J^T Jbar^T.
struct TaskSpaceData {
  MatrixX Jinv;     ///< J^-1 (task_dim x task_dim), square path only
  MatrixQX Jbar;    ///< Jbar (dof x task_dim), operational-space path only
  MatrixX Mr;       ///< M_r = Lambda, kg (kg m^2 on a pose's angular rows)
  VectorX Cr_rdot;  ///< C_r r_dot = mu, N
  VectorX Gr;       ///< G_r = p, N
  /// square path: det J; operational-space path: the manipulability sqrt(det(J J^T))
  double det_J = 0.0;
  bool damped = false;       ///< the inverse is the damped one (near a singularity)
  bool operational = false;  ///< the operational-space path was used (Jbar is valid)
};

/// A TaskSpaceData sized for `model`.
TaskSpaceData make_task_space_data(const RobotModel& model);

/// Compute eq. 4 (or its operational-space form, above) from a filled RobotData.
/// Square path: with the manipulability w = |det J| below w_min and mu_max > 0, J^-1 is
/// replaced by the damped inverse J^T (J J^T + mu^2 I)^-1 with mu^2 = (1 - (w / w_min)^2)
/// mu_max^2 (continuous at w = w_min, bounded at w = 0) and ts.damped is set.
/// Operational-space path: the same schedule on w = sqrt(det(J J^T)) damps Lambda^-1:
/// Lambda = (J M^-1 J^T + mu^2 s I)^-1 with s = tr(J M^-1 J^T) / tr(J J^T) (1/kg, so that mu
/// keeps the unit of the square path's), which is the damped least-squares inverse of J in the
/// metric of M.
/// Returns Status::kSingular when no inverse is formed (w <= 1e-12 without damping, or M not
/// positive definite; the outputs are then left unchanged) and kNonFinite for a non-finite
/// result. `mass_factor`, when given, is the Cholesky factor L of data.M (lower triangle, as
/// cholesky_in_place of core/small_cholesky.hpp writes it), which the operational-space path
/// then uses instead of factorising M itself. noexcept, no heap.
Status compute_task_space(const RobotData& data, TaskSpaceData& ts, double w_min = 0.0,
                          double mu_max = 0.0, const MatrixQ* mass_factor = nullptr) noexcept;

/// The torque that leaves the task unaccelerated, N^T tau0 = tau0 - J^T Jbar^T tau0, after an
/// operational-space compute_task_space (for the square path it is zero). noexcept, no heap.
void null_space_torque(const RobotData& data, const TaskSpaceData& ts, const VectorQ& tau0,
                       VectorQ& out) noexcept;

}  // namespace fuzzyforce
