#pragma once

#include <vector>

#include "controller/notation.h"

namespace augtask {

/// Shape of the reference of one task row.
enum class TrajectoryType {
  kConstant,  ///< x_d(t) = start
  kLine,      ///< x_d(t) = start + velocity · t (straight line at constant speed, §4.1)
  kTriangle,  ///< x_d(t) = start + amplitude · tri(t / period): 0 → +1 → 0 → −1 → 0 per period
              ///< (the paper's "saw-tooth" in y₀, §4.2; a true saw-tooth jump is untrackable)
};

/// The reference of one task row (SI units of the row: m, rad, or joint units).
struct TrajectorySpec {
  TrajectoryType type = TrajectoryType::kConstant;
  bool start_at_initial = true;  ///< start = the row's value at the initial configuration
  double start = 0.0;            ///< used when !start_at_initial
  double velocity = 0.0;         ///< kLine: units/s
  double amplitude = 0.0;        ///< kTriangle: units
  double period = 1.0;           ///< kTriangle: s, > 0
};

/// One sample of the reference of every row: desired value and its rate.
struct ReferenceSample {
  VectorX value;  ///< x_d per row
  VectorX rate;   ///< ẋ_d per row (per second)
};

/// The references of all rows of an augmented task.
class Reference {
 public:
  explicit Reference(std::vector<TrajectorySpec> specs);

  int num_rows() const { return static_cast<int>(specs_.size()); }
  const std::vector<TrajectorySpec>& specs() const { return specs_; }

  /// Fixes the start of rows with start_at_initial from the task values at the initial q.
  void SetInitialValues(const Eigen::Ref<const VectorX>& x0) noexcept;

  /// Desired value and rate of every row at time t (s). Allocates nothing if `out` is sized.
  void Sample(double t, ReferenceSample* out) const noexcept;

 private:
  std::vector<TrajectorySpec> specs_;
  VectorX start_;
};

}  // namespace augtask
