#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "schedule.h"
#include "task.h"

// The solver's configuration as plain data: what a scenario (config/) holds and checks without
// including the solver itself (core/augmented_task_solver.h).

namespace augtask {

/// The joint limits the solver holds every commanded step to (SolverParams::limits).
struct StepLimitParams {
  /// rad or m kept clear of each URDF position limit (MoveIt Servo's default 0.1 rad).
  double position_margin = 0.1;
  /// Per joint, rad/s (m/s); empty: the URDF's velocity (+infinity where it gives none).
  std::vector<double> velocity;
  /// Per joint, rad/s² (m/s²); empty: none (+infinity).
  std::vector<double> acceleration;
  /// false: no limits at all, the step goes out as solved (no released step, no box). For
  /// tick_bench's limits on/off pair only: no scenario key sets it, every run keeps the limits.
  bool enabled = true;
};

/// Which solution the tick computes. kWdls is the paper's scheme; the others are ablations
/// (docs/claims.md): each keeps the same σ̂, the same schedules of eqs. (19)–(20) and the same
/// closed-loop δx, and changes only the step.
enum class SolverVariant : int8_t {
  kWdls = 0,          ///< eq. (12): weighted damped least squares, λ and w from eqs. (19)–(20)
  kDls = 1,           ///< eq. (12) with w = 1: plain damped least squares, same λ schedule
  kTaskPriority = 2,  ///< eq. (6) with damped pseudo-inverses, same λ (TaskPrioritySolver)
  kPinv = 3,          ///< eq. (4): the undamped inverse J⁻¹ = J⁺ (λ = 0, w = 1)
};

/// Which matrix σ̂ estimates.
enum class SigmaOf : int8_t {
  kJ = 0,          ///< the unweighted J (the default; see AugmentedTaskSolver)
  kWeightedJ = 1,  ///< J̃ = W J as §3 of the paper says, W from the previous tick's w
};

/// Parameters of the solver. Its δt is not one of them: the loop's period belongs to the loop
/// (the scenario's timing.period; a driver may impose its own), and the solver is given it at
/// construction (AugmentedTaskSolver, SolverSetup::period).
struct SolverParams {
  ScheduleParams schedule;  ///< ε, λ_max, w_min
  /// K (1/s) of the closed-loop increment δx = ẋ_d δt + K e δt, one entry per task row
  /// (a diagonal gain: a constraint whose reference leaves the reachable set, as in §4.1, wants
  /// a lower K than the end-effector rows, since K e δt / λ is the step a large error forces
  /// through the damped directions). Each entry ≥ 0 with K δt < 1.
  std::vector<double> gain;
  int estimator_sweeps = 1;  ///< Jacobi sweeps per tick in the σ̂ estimator (fixed work)
  SolverVariant variant = SolverVariant::kWdls;  ///< the step: eq. (12) or an ablation
  SigmaOf sigma_of = SigmaOf::kJ;                ///< σ̂ of J (default) or of J̃ = W J
  /// The joint limits every step keeps (position margin, velocity, acceleration): see
  /// StepLimits. A scenario fills the velocity and acceleration from its driver limits
  /// (plant.velocity_limit, plant.acceleration_limit; Scenario::solver_setup()).
  StepLimitParams limits;
  /// k (1/s) of the optional joint-centring objective (JointCentring; docs/design.md "Joint
  /// centring"), 0 ≤ k δt < 1; 0 (the default): off, the paper's step bit for bit. Acts in the
  /// WDLS, DLS and pinv steps (at λ = 0 it has nothing to act on), not in task_priority.
  double joint_centring = 0.0;
};

/// Scenario spellings: "wdls", "dls", "task_priority", "pinv"; "J", "WJ".
const char* ToString(SolverVariant variant);
const char* ToString(SigmaOf sigma_of);
/// @return false if `text` names no variant (then *out is unchanged).
bool ParseSolverVariant(const std::string& text, SolverVariant* out);
bool ParseSigmaOf(const std::string& text, SigmaOf* out);

/// Checks parameters and the tick period δt (s) against a task exactly as the
/// AugmentedTaskSolver constructor does (ε > 0, λ_max ≥ 0, w_min in (0, 1], period > 0, one gain
/// per row with 0 ≤ K·period < 1, limits: position_margin ≥ 0 and each velocity and acceleration
/// > 0, none or one per joint, 0 ≤ joint_centring·period < 1, and for kTaskPriority at least one end-effector and one
/// constraint row), without building it.
/// @throws std::invalid_argument naming the parameter.
void CheckSolverParams(const SolverParams& params, double period, const AugmentedTask& task);

/// What a solver is built from: the chain (a URDF and the links it runs between), the task rows,
/// the parameters and the loop's period. `source` names where they were read from (a scenario
/// file) in errors.
struct SolverSetup {
  /// The chain, parsed already (LoadScenario parses the URDF once per process); when null,
  /// MakeSolver parses urdf_path from base_link to tip_link.
  std::shared_ptr<const KinematicChain> chain;
  std::string urdf_path;
  std::string base_link;
  std::string tip_link;
  /// The tool frame: the end effector's pose in the tip link's frame (KinematicChain::SetTool).
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  std::vector<TaskRow> rows;
  SolverParams params;
  double period = 0.0;  ///< δt (s): the loop's period (Scenario::timing.period)
  std::string source;
};

}  // namespace augtask
