#pragma once

#include "notation.h"
#include "schedule.h"

#include <Eigen/Cholesky>

namespace augtask {

/// Weighted damped least-squares solve of the augmented task, eq. (12):
///
///   δq = (J_Eᵀ J_E + w² J_Cᵀ J_C + λ² I)⁻¹ (J_Eᵀ δx_E + w² J_Cᵀ δx_C),
///
/// which minimises ‖δx_E − J_E δq‖² + w²‖δx_C − J_C δq‖² + λ²‖δq‖² (eq. 11). Computed as
/// J̃ = W J with W = diag(1 for end-effector rows, w for constraint rows) (eqs. 9–10), the n×n
/// normal matrix A = J̃ᵀ J̃ + λ² I, the right-hand side J̃ᵀ W δx, and a Cholesky (LLT)
/// factorisation of A; never an explicit inverse. All work buffers are allocated at
/// construction; Solve() allocates nothing and does the same work for any input. A 7×7 task
/// (seven joints, seven rows) runs on compile-time-sized storage chosen at construction.
class WdlsSolver {
 public:
  /// @param rows  rows of the augmented task (1..kMaxTaskRows)
  /// @param cols  joints n (1..kMaxJoints)
  /// @throws std::invalid_argument on sizes out of range.
  WdlsSolver(int rows, int cols);

  /// Solves eq. (12).
  /// @param J              rows×n augmented Jacobian [J_E; J_C] (rows in task order)
  /// @param is_constraint  per row: 1 for a constraint row, 0 for an end-effector row (size rows)
  /// @param dx             task increment δx (size rows)
  /// @param lambda, w      damping and weight (see CalcSchedule)
  /// @param dq             output joint increment (size n)
  /// @return false if A is not positive definite (λ = 0 at a singular J) or the result is not
  ///   finite; then dq is set to zero.
  bool Solve(const Eigen::Ref<const MatrixJ>& J, const Eigen::Ref<const VectorX>& is_constraint,
             const Eigen::Ref<const VectorX>& dx, double lambda, double w,
             VectorQ* dq) noexcept;

  /// The same with a target z (size n) for the damping term: minimises
  /// ‖W(δx − J δq)‖² + λ²‖δq − z‖², i.e. b += λ² z (JointCentring). z = 0 is eq. (12).
  bool Solve(const Eigen::Ref<const MatrixJ>& J, const Eigen::Ref<const VectorX>& is_constraint,
             const Eigen::Ref<const VectorX>& dx, double lambda, double w, const VectorQ& z,
             VectorQ* dq) noexcept;

  /// True if this size runs on the compile-time 7×7 storage.
  bool fixed_size() const { return fixed7_; }

 private:
  /// Work buffers of one size class: bounded dynamic (any n) or compile-time R×C.
  template <class MatJ, class VecX, class MatQ, class VecQ>
  struct Buffers {
    MatJ Jw;   // J̃ = W J
    VecX dxw;  // W δx
    MatQ A;    // J̃ᵀ J̃ + λ² I
    VecQ b;    // J̃ᵀ W δx
    Eigen::LLT<MatQ> llt;
  };
  /// Eq. (12) on one size class's buffers; the result goes straight into dq (size n).
  template <class Buf, class OutQ>
  static bool SolveOn(const Eigen::Ref<const MatrixJ>& J,
                      const Eigen::Ref<const VectorX>& is_constraint,
                      const Eigen::Ref<const VectorX>& dx, double lambda, double w,
                      const VectorQ* z, Buf* buf, OutQ& dq) noexcept;
  bool SolveWith(const Eigen::Ref<const MatrixJ>& J, const Eigen::Ref<const VectorX>& is_constraint,
                 const Eigen::Ref<const VectorX>& dx, double lambda, double w, const VectorQ* z,
                 VectorQ* dq) noexcept;

  int cols_;
  bool fixed7_;
  Buffers<MatrixJ, VectorX, MatrixQ, VectorQ> dyn_;
  Buffers<Eigen::Matrix<double, 7, 7>, Eigen::Matrix<double, 7, 1>, Eigen::Matrix<double, 7, 7>,
          Eigen::Matrix<double, 7, 1>> fixed7_buf_;
};

}  // namespace augtask
