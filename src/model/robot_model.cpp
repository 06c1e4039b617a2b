#include "fuzzyforce/model/robot_model.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "fuzzyforce/core/fixed_size.hpp"
#include "fuzzyforce/core/small_cholesky.hpp"

namespace fuzzyforce {

RobotData make_data(const RobotModel& model) {
  const int n = model.dof();
  const int m = model.task_dim();
  RobotData d;
  d.M = MatrixQ::Zero(n, n);
  d.c = VectorQ::Zero(n);
  d.g = VectorQ::Zero(n);
  d.x = VectorX::Zero(m);
  d.xdot = VectorX::Zero(m);
  d.J = MatrixXQ::Zero(m, n);
  d.Jdot_dq = VectorX::Zero(m);
  return d;
}

TaskSpaceData make_task_space_data(const RobotModel& model) {
  const int m = model.task_dim();
  TaskSpaceData ts;
  ts.Jinv = MatrixX::Zero(m, m);
  ts.Jbar = MatrixQX::Zero(model.dof(), m);
  ts.Mr = MatrixX::Zero(m, m);
  ts.Cr_rdot = VectorX::Zero(m);
  ts.Gr = VectorX::Zero(m);
  return ts;
}

double apparent_mass(const RobotData& d, const VectorX& n) noexcept {
  const Eigen::LLT<MatrixQ> llt(d.M);
  const VectorQ u = llt.solve(VectorQ(d.J.transpose() * n));
  return 1.0 / n.dot(d.J * u);
}

namespace {

// inverse of a small square matrix without heap: closed forms for 2x2 and 3x3
template <class Mat>
bool small_inverse(const Mat& A, MatrixX& inv, double& det, double min_det) noexcept {
  const auto n = A.rows();
  if (n == 2) {
    det = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0);
    if (!(std::abs(det) > min_det)) return false;
    inv.resize(2, 2);
    inv << A(1, 1) / det, -A(0, 1) / det, -A(1, 0) / det, A(0, 0) / det;
    return true;
  }
  if (n == 3) {
    const Eigen::Matrix3d B = A.topLeftCorner(3, 3);
    det = B.determinant();
    if (!(std::abs(det) > min_det)) return false;
    inv = B.inverse();
    return true;
  }
  det = 0.0;
  return false;
}

// eq. 4 (below) with fixed-size N x N products, for a task of N rows
template <int N>
Status task_space_fixed(const RobotData& d, TaskSpaceData& ts) noexcept {
  using Mat = Eigen::Matrix<double, N, N>;
  using Vec = Eigen::Matrix<double, N, 1>;
  const Mat Ji = ts.Jinv;
  const Mat M = d.M;
  const Mat Mr = Ji.transpose() * M * Ji;
  const Vec Cr = Ji.transpose() * Vec(d.c) - Mr * Vec(d.Jdot_dq);
  const Vec Gr = Ji.transpose() * Vec(d.g);
  ts.Mr = Mr;
  ts.Cr_rdot = Cr;
  ts.Gr = Gr;
  if (!Mr.allFinite() || !Cr.allFinite() || !Gr.allFinite()) return Status::kNonFinite;
  return Status::kOk;
}

// Khatib's operational-space form for a task that is not a small square one, for N joints and
// T task rows known at compile time (kAnySize: the general path; core/fixed_size.hpp). With
// M = L L^T and Y = L^-1 J^T: Lambda^-1 = J M^-1 J^T = Y^T Y and M^-1 J^T = L^-T Y
// (core/small_cholesky.hpp: plain loops, no blocked kernels for these few rows).
template <int N, int T>
Status operational_space_sized(const RobotData& d, TaskSpaceData& ts, double w_min,
                               double mu_max, const MatrixQ* mass_factor) noexcept {
  using MatN = SizedMatrix<N, N, kMaxDof, kMaxDof>;
  using MatNT = SizedMatrix<N, T, kMaxDof, kMaxTask>;
  using MatT = SizedMatrix<T, T, kMaxTask, kMaxTask>;
  const auto J = sized<T, N>(d.J);
  MatN L;
  if (mass_factor != nullptr) {
    L = sized<N, N>(*mass_factor);
  } else {
    L = sized<N, N>(d.M);
    if (!cholesky_in_place(L)) return Status::kSingular;
  }
  MatNT MinvJt = J.transpose();  // J^T; then L^-1 J^T; then M^-1 J^T
  const Eigen::Index m = MinvJt.cols();
  // J J^T and Lambda^-1 = (L^-1 J^T)^T (L^-1 J^T) are symmetric: their lower triangles (all
  // that the factorisations below read) from dot products of columns
  const auto lower_gram = [m](const MatNT& Y, MatT& G) {
    G.resize(m, m);
    for (Eigen::Index j = 0; j < m; ++j)
      for (Eigen::Index i = j; i < m; ++i) G(i, j) = Y.col(i).dot(Y.col(j));
  };
  MatT JJt, Linv;
  lower_gram(MinvJt, JJt);
  lower_solve_in_place(L, MinvJt);
  lower_gram(MinvJt, Linv);
  lower_transpose_solve_in_place(L, MinvJt);
  const double tr_JJt = JJt.diagonal().sum();  // tr(J J^T)
  // the manipulability sqrt(det(J J^T)); 0 when J J^T is singular to working precision
  double w = 0.0;
  if (cholesky_in_place(JJt)) {
    w = 1.0;
    for (Eigen::Index i = 0; i < m; ++i) w *= JJt(i, i);
  }
  bool damped = false;
  if (w < w_min && mu_max > 0.0) {
    const double r = w / w_min;
    const double mu2 = (1.0 - r * r) * mu_max * mu_max;
    Linv.diagonal().array() += mu2 * Linv.diagonal().sum() / tr_JJt;
    damped = true;
  } else if (!(w > 1e-12)) {
    return Status::kSingular;
  }
  if (!cholesky_in_place(Linv)) return Status::kSingular;
  MatT Lambda = MatT::Identity(m, m);
  lower_solve_in_place(Linv, Lambda);
  lower_transpose_solve_in_place(Linv, Lambda);
  const MatNT Jbar = MinvJt * Lambda;
  ts.Mr = Lambda;
  ts.Jbar = Jbar;
  ts.Cr_rdot.noalias() = Jbar.transpose() * sized<N>(d.c);
  ts.Cr_rdot.noalias() -= Lambda * sized<T>(d.Jdot_dq);
  ts.Gr.noalias() = Jbar.transpose() * sized<N>(d.g);
  ts.det_J = w;
  ts.damped = damped;
  ts.operational = true;
  if (!ts.Mr.allFinite() || !ts.Cr_rdot.allFinite() || !ts.Gr.allFinite()) return Status::kNonFinite;
  return Status::kOk;
}

// the shipped arms' sizes (7 and 6 joints; pose and position tasks) at compile time
Status operational_space(const RobotData& d, TaskSpaceData& ts, double w_min, double mu_max,
                         const MatrixQ* L) noexcept {
  const auto n = d.M.rows();
  const auto m = d.J.rows();
  if (n == 7 && m == 6) return operational_space_sized<7, 6>(d, ts, w_min, mu_max, L);
  if (n == 6 && m == 6) return operational_space_sized<6, 6>(d, ts, w_min, mu_max, L);
  if (n == 7 && m == 3) return operational_space_sized<7, 3>(d, ts, w_min, mu_max, L);
  if (n == 6 && m == 3) return operational_space_sized<6, 3>(d, ts, w_min, mu_max, L);
  return operational_space_sized<kAnySize, kAnySize>(d, ts, w_min, mu_max, L);
}

}  // namespace

void null_space_torque(const RobotData& d, const TaskSpaceData& ts, const VectorQ& tau0,
                       VectorQ& out) noexcept {
  if (!ts.operational) {
    out.setZero(tau0.size());
    return;
  }
  const VectorX task = ts.Jbar.transpose() * tau0;
  out = tau0;
  out.noalias() -= d.J.transpose() * task;
}

Status compute_task_space(const RobotData& d, TaskSpaceData& ts, double w_min, double mu_max,
                          const MatrixQ* mass_factor) noexcept {
  if (d.J.rows() != d.J.cols() || d.J.rows() > 3) {
    return operational_space(d, ts, w_min, mu_max, mass_factor);
  }
  ts.operational = false;
  constexpr double kMinDet = 1e-12;
  double det = 0.0;
  const bool exact = small_inverse(d.J, ts.Jinv, det, kMinDet);
  const double w = std::abs(det);
  if (exact && w >= w_min) {
    ts.damped = false;
  } else if (mu_max > 0.0 && w_min > 0.0) {
    // damped least squares: J^T (J J^T + mu^2 I)^-1
    const double r = w / w_min;
    const double mu2 = (1.0 - r * r) * mu_max * mu_max;
    MatrixX A = d.J * d.J.transpose();
    A.diagonal().array() += mu2;
    MatrixX Ainv;
    double det_a = 0.0;
    if (!small_inverse(A, Ainv, det_a, 0.0)) return Status::kSingular;
    ts.Jinv.noalias() = d.J.transpose() * Ainv;
    ts.damped = true;
  } else {
    return Status::kSingular;
  }
  ts.det_J = det;
  // the planar case with fixed-size products (a third of the cost of the bounded-dynamic ones)
  if (d.J.rows() == 2) return task_space_fixed<2>(d, ts);
  // M_r = J^-T M J^-1 (eq. 4)
  ts.Mr.noalias() = ts.Jinv.transpose() * d.M * ts.Jinv;
  // C_r r_dot = J^-T C dq - M_r Jdot dq, because d(J^-1)/dt r_dot = -J^-1 Jdot dq
  ts.Cr_rdot.noalias() = ts.Jinv.transpose() * d.c;
  ts.Cr_rdot.noalias() -= ts.Mr * d.Jdot_dq;
  ts.Gr.noalias() = ts.Jinv.transpose() * d.g;
  if (!ts.Mr.allFinite() || !ts.Cr_rdot.allFinite() || !ts.Gr.allFinite()) return Status::kNonFinite;
  return Status::kOk;
}

}  // namespace fuzzyforce
