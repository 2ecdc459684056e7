#pragma once

namespace augtask {

/// Parameters of the damping and weighting schedules, eqs. (19)–(20) of the paper.
struct ScheduleParams {
  double epsilon = 0.01;     ///< ε: size of the singular region (σ̂ < ε), > 0
  double lambda_max = 0.01;  ///< λ_max: largest damping factor, ≥ 0
  double w_min = 0.1;        ///< w_min: smallest constraint weight, in (0, 1]
};

/// Damping factor λ and constraint weight w for one tick.
struct Schedule {
  double lambda = 0.0;  ///< λ ≥ 0
  double w = 1.0;       ///< w in [w_min, 1]
};

/// Eqs. (19)–(20): with s = σ̂/ε,
///   λ² = (1 − s²) λ_max²,          (w − 1)² = (1 − s²)(w_min − 1)²   when σ̂ < ε,
///   λ = 0,                          w = 1                              otherwise,
/// taking the root w = 1 − √(1 − s²)(1 − w_min) ∈ [w_min, 1]. Both are continuous at σ̂ = ε.
Schedule CalcSchedule(double sigma_hat, const ScheduleParams& params) noexcept;

}  // namespace augtask
