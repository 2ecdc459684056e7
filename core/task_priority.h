#pragma once

#include <Eigen/Cholesky>

#include "notation.h"

namespace augtask {

/// The task-priority solution of eq. (6) of the paper, with damped pseudo-inverses (an ablation
/// against WDLS, eq. 12):
///
///   δq = J_E^# δx_E + (J_C P)^# (δx_C − J_C J_E^# δx_E),   P = I − J_E^# J_E,
///
/// where X^# = Xᵀ (X Xᵀ + λ² I)⁻¹ is the damped least-squares pseudo-inverse (X⁺ at λ = 0), with
/// the same λ (eq. 19) in both. §2 of the paper: J_C P loses rank exactly at an artificial
/// singularity, so at λ = 0 the second term blows up there; J_E^# needs the damping at a
/// kinematic singularity. The two small Gram matrices (m×m and c×c) are factorised by
/// Cholesky, never inverted. All buffers are allocated at construction; Solve() allocates
/// nothing and does the same work for any input.
class TaskPrioritySolver {
 public:
  /// @param is_constraint  per task row: 1 constraint row (x_C), 0 end-effector row (x_E)
  /// @param cols           joints n (1..kMaxJoints)
  /// @throws std::invalid_argument if there is no end-effector row or no constraint row, or on
  ///   sizes out of range.
  TaskPrioritySolver(const Eigen::Ref<const VectorX>& is_constraint, int cols);

  /// Solves eq. (6) with damped pseudo-inverses.
  /// @param J       rows×n augmented Jacobian [J_E; J_C] (rows in task order, any interleaving)
  /// @param dx      task increment δx (size rows)
  /// @param lambda  damping factor λ ≥ 0 (both pseudo-inverses)
  /// @param dq      output joint increment (size n)
  /// @return false if a Gram matrix is not positive definite (λ = 0 at a rank loss) or the
  ///   result is not finite; then dq is set to zero.
  bool Solve(const Eigen::Ref<const MatrixJ>& J, const Eigen::Ref<const VectorX>& dx, double lambda,
             VectorQ* dq) noexcept;

 private:
  int cols_;
  int m_;  // end-effector rows
  int c_;  // constraint rows
  Eigen::Matrix<int, Eigen::Dynamic, 1, 0, kMaxTaskRows, 1> e_rows_, c_rows_;
  MatrixJ JE_, JC_, G_E_, G_C_, GinvJE_, JEp_, JCP_;
  MatrixQ P_;
  VectorX dxE_, rC_;
  VectorQ dq1_;
  Eigen::LLT<MatrixJ> llt_E_, llt_C_;
};

}  // namespace augtask
