#pragma once

/// What the controller's once-per-second progress line reports: statistics of the ticks of
/// the last second, accumulated on the tick (no allocation).

#include <algorithm>
#include <cstdint>
#include <limits>

namespace augtask {

/// Min σ̂, the share of damped ticks (λ > 0) and the maximum error norms over a window of
/// ticks. Add() is real-time safe (a few compares); Reset() starts the next window.
struct ProgressWindow {
  int64_t ticks = 0;
  int64_t damped_ticks = 0;                                        ///< ticks with λ > 0
  int64_t limited_ticks = 0;   ///< ticks a joint limit bound (TickStatus::kLimited)
  int64_t failed_ticks = 0;    ///< failed ticks (a hold was commanded)
  int limit_joint = -1;        ///< the joint of the last limited tick (0-based)
  double min_alpha = 1.0;      ///< smallest end-effector scale α
  double min_sigma_hat = std::numeric_limits<double>::infinity();  ///< units of J
  double max_e_pos = 0.0;                                          ///< m
  double max_e_rot = 0.0;                                          ///< rad
  double max_e_c = 0.0;                                            ///< units of the constraint rows

  void Add(double sigma_hat, double lambda, double e_pos, double e_rot, double e_c) noexcept {
    ++ticks;
    if (lambda > 0.0) ++damped_ticks;
    min_sigma_hat = std::min(min_sigma_hat, sigma_hat);
    max_e_pos = std::max(max_e_pos, e_pos);
    max_e_rot = std::max(max_e_rot, e_rot);
    max_e_c = std::max(max_e_c, e_c);
  }
  /// The tick's limit outcome: status 2 limited, -1 failed (TickStatus as int).
  void AddLimit(int status, int joint, double alpha) noexcept {
    if (status == 2) {
      ++limited_ticks;
      limit_joint = joint;
      min_alpha = std::min(min_alpha, alpha);
    } else if (status < 0) {
      ++failed_ticks;
    }
  }
  /// Share of damped ticks in [0, 1] (0 for an empty window).
  double damped_fraction() const noexcept {
    return ticks > 0 ? static_cast<double>(damped_ticks) / static_cast<double>(ticks) : 0.0;
  }
  void Reset() noexcept { *this = ProgressWindow{}; }
};

}  // namespace augtask
