#pragma once

#include <functional>
#include <string>
#include <vector>

#include "analysis/run_record.h"
#include "config/scenario.h"

namespace augtask {

/// The ideal kinematic run of a scenario, in-process, without plant or network: starting at the
/// scenario's initial q, every tick k computes δq_k from q_k and integrates q_{k+1} = q_k + δq_k,
/// for round(duration / period) ticks. Each tick's record also carries the exact σ_n of J(q_k)
/// (diagnostics only). This is how the math is checked before any process exists, and the
/// reference that the lockstep plant + controller pair must reproduce.
/// @param progress  called once per simulated second with the sim time (may be empty).
/// @throws std::runtime_error as MakeSolver.
std::vector<RunRecord> RunIdeal(const Scenario& scenario,
                                const std::function<void(double)>& progress = {});

}  // namespace augtask
