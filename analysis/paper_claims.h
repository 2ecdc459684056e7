#pragma once

#include <string>
#include <vector>

#include "analysis/run_record.h"
#include "config/scenario.h"

namespace augtask {

/// One claim of the paper's §4 checked against a run: the claim in one line, the number the
/// run measured, the bound it must meet, and whether it does.
struct ClaimResult {
  std::string claim;     ///< one line, e.g. "EE tracks x_E after the arm stretches"
  std::string over;      ///< what is measured over which interval, e.g. "max ‖e_p‖, whole run"
  std::string measured;  ///< e.g. "3.1e-4 m at t = 2.1 s"
  std::string bound;     ///< e.g. "<= 1e-3 m"
  bool pass = false;
  /// false: a measured finding shown beside the claims (e.g. "no crossing of σ6 and σ7"),
  /// not a pass/fail check; `pass` is then meaningless.
  bool checked = true;
};

/// Checks the claims that the scenario's `claims` key names against the records of a run:
///   planar_line            §4.1, Figs. 2–3
///   artificial_singularity §4.2 first case, Figs. 5–6
///   kinematic_singularity  §4.2 second case, Figs. 7–8
/// Every set also checks the σ̂ estimator against the exact σ_n at every tick. An empty
/// `claims` key gives only that check. The same function serves the tests and the demo report.
/// `dls`: a run of the same scenario with SolverVariant::kDls (w = 1); the claims that concern
/// the weighting compare against it, and fail with "no DLS run given" when it is null.
std::vector<ClaimResult> CheckPaperClaims(const Scenario& scenario,
                                          const std::vector<RunRecord>& records,
                                          const std::vector<RunRecord>* dls);

/// Reads a run CSV written by WriteRunCsv for this scenario.
/// @throws std::runtime_error naming the file and the first column or line that does not fit.
std::vector<RunRecord> ReadRunCsv(const Scenario& scenario, const std::string& path);

}  // namespace augtask
