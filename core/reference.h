#pragma once

#include <string>
#include <vector>

#include "notation.h"

namespace augtask {

/// Shape of the reference of one task row. Every shape is relative to the row's `start` (its
/// value at the initial configuration unless the scenario gives one): x_d(t) = start + f(t).
enum class TrajectoryType {
  kConstant,   ///< f(t) = 0
  kLine,       ///< f(t) = velocity · t (straight line at constant speed, §4.1)
  kTriangle,   ///< f(t) = amplitude · tri(t / period): 0 → +1 → 0 → −1 → 0 per period
               ///< (the paper's "saw-tooth" in y₀, §4.2; a true saw-tooth jump is untrackable)
  kSine,       ///< f(t) = offset + amplitude · sin(2π t / period + phase); two sine rows a
               ///< quarter period apart make a circle (the scenario's `circle`)
  kWaypoints,  ///< f(t) through (0, 0), (times[k], values[k]): minimum-jerk (quintic) segments,
               ///< at rest at every waypoint, so value, velocity and acceleration are
               ///< continuous; f(t) = values.back() after the last time
};

/// The reference of one task row (SI units of the row: m, rad, or joint units).
struct TrajectorySpec {
  TrajectoryType type = TrajectoryType::kConstant;
  bool start_at_initial = true;  ///< start = the row's value at the initial configuration
  double start = 0.0;            ///< used when !start_at_initial
  double velocity = 0.0;         ///< kLine: units/s
  double amplitude = 0.0;        ///< kTriangle, kSine: units
  double period = 1.0;           ///< kTriangle, kSine: s, > 0
  double phase = 0.0;            ///< kSine: rad
  double offset = 0.0;           ///< kSine: centre of the oscillation relative to start (units)
  std::vector<double> times;     ///< kWaypoints: s, > 0 and strictly increasing (≤ kMaxWaypoints)
  std::vector<double> values;    ///< kWaypoints: offsets from start at those times (units)
};

/// Most waypoints one row may have.
inline constexpr int kMaxWaypoints = 10000;

/// Checks a spec: every number finite, periods > 0, waypoint times > 0 and strictly increasing,
/// as many values as times, at most kMaxWaypoints.
/// @throws std::invalid_argument saying what is wrong (the caller adds file and key).
void ValidateTrajectorySpec(const TrajectorySpec& spec);

/// One sample of the reference of every row: desired value and its rate.
struct ReferenceSample {
  VectorX value;  ///< x_d per row
  VectorX rate;   ///< ẋ_d per row (per second)
};

/// The references of all rows of an augmented task. Sample() is noexcept, allocates nothing
/// (with a sized `out`) and does the same work at every t: a waypoint row's segment is found by
/// a binary search of a fixed number of steps (⌈log₂(waypoints + 1)⌉).
class Reference {
 public:
  /// @throws std::invalid_argument if a spec is invalid (ValidateTrajectorySpec), naming its row.
  explicit Reference(std::vector<TrajectorySpec> specs);

  int num_rows() const { return static_cast<int>(specs_.size()); }
  const std::vector<TrajectorySpec>& specs() const { return specs_; }

  /// Fixes the start of rows with start_at_initial from the task values at the initial q.
  void SetInitialValues(const Eigen::Ref<const VectorX>& x0) noexcept;

  /// Desired value and rate of every row at time t (s). Allocates nothing if `out` is sized.
  void Sample(double t, ReferenceSample* out) const noexcept;

 private:
  // f(t) and f'(t) of one waypoint row (see kWaypoints).
  static void SampleWaypoints(const TrajectorySpec& s, int steps, double t, double* value,
                              double* rate) noexcept;

  std::vector<TrajectorySpec> specs_;
  std::vector<int> search_steps_;  // per row: binary-search steps over its waypoints
  VectorX start_;
};

}  // namespace augtask
