#pragma once

#include <string>
#include <vector>

#include "analysis/run_record.h"
#include "config/scenario.h"

namespace augtask {

/// What one tick of a run did, recomputed offline from the run's joint columns with the core
/// library (never on the real-time path): all singular values of J(q_k), and the damping error
/// of eq. (17) split into its end-effector and constraint components, predicted and realised.
struct TickAnalysis {
  double t = 0.0;             ///< s
  std::vector<double> sigma;  ///< σ_1 ≥ … ≥ σ_p of the unweighted J(q_k), p = min(rows, n)
  /// The σ_i of J whose left singular vector u_i lies most along the constraint rows (largest
  /// ‖u_i,C‖): "the singular value associated with the constraint variable" of Fig. 8's text.
  double sigma_constraint = 0.0;
  /// Eq. (17), predicted from J̃ = W J (exact SVD), the tick's λ and w and its δx:
  ///   e = W⁻¹ (δx̃ − Σ_i σ_i²/(σ_i² + λ²) u_i u_iᵀ δx̃),  δx̃ = W δx,
  /// the error the damping leaves in the unweighted task coordinates (in the square case this
  /// is eq. 17's Σ λ²/(σ_i² + λ²) u_i u_iᵀ δx̃, un-weighted). Norms over the end-effector rows
  /// (m and rad together, as the augmented task vector holds them) and the constraint rows.
  double predicted_e_E = 0.0;
  double predicted_e_C = 0.0;
  /// The realised δx − J(q_k) δq_k with δq_k = q_{k+1} − q_k (the next record's joints), split
  /// the same way; 0 for the last record.
  double realised_e_E = 0.0;
  double realised_e_C = 0.0;
  double joint_speed = 0.0;  ///< max_i |δq_k,i| / δt (rad/s or m/s); 0 for the last record
  bool damped = false;       ///< λ_k > 0
};

/// Analyses every record of a run (records of consecutive ticks from the scenario's start).
/// δx_k = δt (ẋ_d(t_k) + K e_k) is rebuilt from the scenario's reference and the record's error.
/// @throws std::runtime_error as MakeSolver.
std::vector<TickAnalysis> AnalyzeRun(const Scenario& scenario,
                                     const std::vector<RunRecord>& records);

/// The damping error's split over the ticks where λ > 0: the constraint rows' share of the
/// summed squared error, Σ‖e_C‖² / Σ(‖e_E‖² + ‖e_C‖²) (1 = all of it along x_C, eq. 18), and
/// the largest end-effector component.
struct DampingErrorSplit {
  long damped_ticks = 0;
  double predicted_share_C = 0.0;
  double realised_share_C = 0.0;
  double max_predicted_e_E = 0.0;
  double max_realised_e_E = 0.0;
};
DampingErrorSplit CalcDampingErrorSplit(const std::vector<TickAnalysis>& analysis);

/// Writes t, sigma1..sigmap, sigma_constraint, predicted_e_E, predicted_e_C, realised_e_E,
/// realised_e_C, joint_speed, damped as CSV ("%.15g").
/// @throws std::runtime_error naming the path if it cannot be written.
void WriteAnalysisCsv(const std::vector<TickAnalysis>& analysis, const std::string& path);

}  // namespace augtask
