#pragma once

/// @file
/// augtask::core, the one header to include: the augmented-task solver of Chiaverini, Egeland,
/// Sagli and Siciliano, "User-Defined Accuracy in the Augmented Task Space Approach for
/// Redundant Manipulators" (weighted damped least-squares, eq. 12, with damping and weight
/// scheduled from an incremental estimate of the smallest singular value, eqs. 19-20).
///
/// Two ways in:
///   - the whole tick from a URDF chain: KinematicChain::FromUrdfFile, AugmentedTask,
///     AugmentedTaskSolver::Reset / Tick (controller/augmented_task_solver.h);
///   - your own Jacobian: SigmaEstimator (σ̂), CalcSchedule (λ, w) and WdlsSolver::Solve
///     (eq. 12) on any rows×n J (controller/sigma_estimator.h, controller/schedule.h,
///     controller/wdls.h).
/// The solver's parameters as plain data (SolverParams, SolverSetup for MakeSolver) are in
/// controller/solver_params.h.
/// Every call on the real-time path is noexcept and allocates nothing; construction allocates.
/// Frames, units and the 6-vector order are in controller/notation.h.

#include "controller/augmented_task_solver.h"
#include "controller/kinematic_chain.h"
#include "controller/notation.h"
#include "controller/reference.h"
#include "controller/schedule.h"
#include "controller/sigma_estimator.h"
#include "controller/solver_params.h"
#include "controller/task.h"
#include "controller/wdls.h"
