#pragma once

/// @file
/// augtask::core, the one header to include: the augmented-task solver of Chiaverini, Egeland,
/// Sagli and Siciliano, "User-Defined Accuracy in the Augmented Task Space Approach for
/// Redundant Manipulators" (weighted damped least-squares, eq. 12, with damping and weight
/// scheduled from an incremental estimate of the smallest singular value, eqs. 19-20).
///
/// Two ways in:
///   - the whole tick from a URDF chain: KinematicChain::FromUrdfFile, AugmentedTask,
///     AugmentedTaskSolver::Reset / Tick (core/augmented_task_solver.h);
///   - your own Jacobian: SigmaEstimator (σ̂), CalcSchedule (λ, w) and WdlsSolver::Solve
///     (eq. 12) on any rows×n J (core/sigma_estimator.h, core/schedule.h,
///     core/wdls.h).
/// The solver's parameters as plain data (SolverParams, SolverSetup for MakeSolver) are in
/// core/solver_params.h.
/// Every call on the real-time path is noexcept and allocates nothing; construction allocates.
/// Frames, units and the 6-vector order are in core/notation.h.

#include "core/augmented_task_solver.h"
#include "core/kinematic_chain.h"
#include "core/notation.h"
#include "core/reference.h"
#include "core/schedule.h"
#include "core/sigma_estimator.h"
#include "core/solver_params.h"
#include "core/task.h"
#include "core/wdls.h"
