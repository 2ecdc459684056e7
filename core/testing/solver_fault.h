#pragma once

/// @file
/// Deliberate faults in the tick, for the tests that show that each claim of the paper can fail
/// (tests/analysis/paper_claims_mutation_test.cc). Not part of the installed API: the fault
/// branches exist only in a core compiled with AUGTASK_SOLVER_FAULTS (the mutation test's own
/// copy, tests/CMakeLists.txt); the library that users and the processes link has none.

#include <cstdint>

namespace augtask {

enum class SolverFault : int8_t {
  kNone = 0,
  kNoWeighting = 1,    ///< w = 1 always
  kNoDamping = 2,      ///< λ = 0 always
  kEq20WrongSign = 3,  ///< the other root of eq. (20): w = 1 + √(1 − s²)(1 − w_min) > 1
  kFrozenSigma = 4,    ///< σ̂ never updated after Reset
  kNoFeedback = 5,     ///< δx = ẋ_d δt (K = 0 on every row: open loop)
  /// λ = 0 and the step sent as solved, no joint limit applied: the undamped step through the
  /// singularity that the paper contrasts with damping (the limits would tame it).
  kNoDampingNoLimits = 6,
};

/// The fault every tick of this (test) process applies; kNone unless a ScopedSolverFault is
/// alive. One test thread sets it; the ticks only read it.
SolverFault ActiveSolverFault() noexcept;

/// Sets the active fault for its lifetime, then restores the one before.
class ScopedSolverFault {
 public:
  explicit ScopedSolverFault(SolverFault fault);
  ~ScopedSolverFault();
  ScopedSolverFault(const ScopedSolverFault&) = delete;
  ScopedSolverFault& operator=(const ScopedSolverFault&) = delete;

 private:
  SolverFault previous_;
};

}  // namespace augtask

#ifdef AUGTASK_SOLVER_FAULTS
/// True in a tick of the mutation tests' core while `fault` (a SolverFault enumerator) is active.
#define AUGTASK_SOLVER_FAULT(fault) \
  (::augtask::ActiveSolverFault() == ::augtask::SolverFault::fault)
#else
/// The installed core: no fault, the branches compile away.
#define AUGTASK_SOLVER_FAULT(fault) false
#endif
