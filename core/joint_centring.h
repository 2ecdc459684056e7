#pragma once

#include "kinematic_chain.h"
#include "notation.h"

namespace augtask {

/// The optional low-priority objective (SolverParams::joint_centring, docs/design.md "Joint
/// centring"): each joint pulled towards the middle of its URDF range at the rate k (1/s),
///   z_i = −k δt (q_i − (lower_i + upper_i)/2),
/// 0 for a joint without a finite range (continuous). WdlsSolver takes z as the target of its
/// damping term, minimising ‖W(δx − J δq)‖² + λ²‖δq − z‖² (the damped least-squares form of
/// a null-space objective): along J's null space the step is z itself, along its range z
/// enters with the weight λ²/(σ² + λ²), and at λ = 0 the step is eq. (12)'s exactly.
/// Fixed work, allocation-free after construction.
class JointCentring {
 public:
  /// @param gain k (1/s), 0 ≤ k δt < 1 (CheckSolverParams); 0: off.
  JointCentring(const KinematicChain& chain, double gain, double period);

  bool on() const { return on_; }
  /// z at q (size n).
  void Calc(const Eigen::Ref<const VectorQ>& q, VectorQ* z) const noexcept;
  const VectorQ& middle() const { return middle_; }

 private:
  bool on_;
  VectorQ middle_;  // (lower + upper)/2, 0 where the range is not finite
  VectorQ rate_;    // k δt, 0 where the range is not finite
};

}  // namespace augtask
