#pragma once

#include <vector>

#include "analysis/paper_claims.h"
#include "analysis/run_record.h"
#include "config/scenario.h"

namespace augtask {

/// Checks the scenario's generic `bounds` (docs/scenario.md "Bounds") against the records of a
/// run, one result per bound set: max ‖e_pos‖ (m), max ‖e_rot‖ (rad) and max |e_c| over the
/// records with t ≥ bounds.after, and the largest joint speed max_i |q_k+1,i − q_k,i| / δt
/// (rad/s or m/s) over the whole run. Empty when the scenario sets no bound.
std::vector<ClaimResult> CheckScenarioBounds(const Scenario& scenario,
                                             const std::vector<RunRecord>& records);

/// The exit code of a run by its bounds, as augtask-report gives it: 4 when a bound is exceeded
/// (each such bound printed to stderr as "WHO: bound exceeded: KEY: MEASURED (bound BOUND)"),
/// else 0. augtask-offline and augtask-controller end with it.
int BoundsExitCode(const char* who, const Scenario& scenario,
                   const std::vector<RunRecord>& records);

}  // namespace augtask
