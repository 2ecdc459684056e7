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

  /// Right after a Solve with the same J, is_constraint, δx and λ: the step of eq. (12) with the
  /// constraint rows' weight w_released instead of that Solve's w, from that Solve's
  /// factorisation instead of a second one. With γ = w_released² − w² the released normal
  /// equations are A₁ = A + γ J_Cᵀ J_C, b₁ = b + γ J_Cᵀ δx_C, so (Woodbury, m constraint rows)
  ///   δq1 = y − γ U (I + γ J_C U)⁻¹ J_C y,   U = A⁻¹ J_Cᵀ,   y = δq0 + γ U δx_C:
  /// m solves with the factor and an m×m Cholesky instead of an n×n product and factorisation.
  /// Same work for every input; δq1 = δq0 when the task has no constraint row.
  /// @param dq0  the Solve's result (size n)
  /// @return false if that Solve failed, A₁ is not positive definite or the result is not
  ///   finite; then dq1 is set to zero.
  bool SolveReleased(const Eigen::Ref<const MatrixJ>& J,
                     const Eigen::Ref<const VectorX>& is_constraint,
                     const Eigen::Ref<const VectorX>& dx, double w, double w_released,
                     const VectorQ& dq0, VectorQ* dq1) noexcept;

  /// Right after a Solve: the inverse G = A⁻¹ (n×n, symmetric: its LOWER triangle only; the
  /// upper one is not set) of that Solve's normal matrix, from its factor (L⁻¹, then
  /// L⁻ᵀ L⁻¹), for StepLimits' saturation in the null space. The same work for every input.
  /// @return false if that Solve failed; then G is the identity.
  bool Inverse(MatrixQ* G) noexcept;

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

  /// SolveReleased on the factor L of one size class (L Lᵀ = A).
  template <class MatL>
  bool ReleasedOn(const MatL& L, const Eigen::Ref<const MatrixJ>& J,
                  const Eigen::Ref<const VectorX>& is_constraint,
                  const Eigen::Ref<const VectorX>& dx, double gamma, const VectorQ& dq0,
                  VectorQ* dq1) noexcept;

  /// Inverse on the factor L of one size class.
  template <class MatL>
  void InverseOn(const MatL& L, MatrixQ* G) noexcept;

  int cols_;
  bool fixed7_;
  bool solved_ = false;  // the last Solve succeeded (its factor is valid)
  // SolveReleased's buffers: J_Cᵀ then U (n×m), δx_C, the m×m matrix I + γ J_C U, work vectors.
  using MatrixQX = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints,
                                 kMaxTaskRows>;
  using MatrixXX = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxTaskRows,
                                 kMaxTaskRows>;
  MatrixQX U_;
  VectorX dx_c_, t_;
  MatrixXX S_;
  Eigen::LLT<MatrixXX> llt_s_;
  VectorQ inv_diag_;
  Buffers<MatrixJ, VectorX, MatrixQ, VectorQ> dyn_;
  Buffers<Eigen::Matrix<double, 7, 7>, Eigen::Matrix<double, 7, 1>, Eigen::Matrix<double, 7, 7>,
          Eigen::Matrix<double, 7, 1>> fixed7_buf_;
};

}  // namespace augtask
