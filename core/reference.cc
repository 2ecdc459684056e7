#include "core/reference.h"

#include <cmath>
#include <stdexcept>

namespace augtask {

namespace {

void Check(bool ok, const std::string& problem) {
  if (!ok) throw std::invalid_argument(problem);
}

bool Finite(double v) { return std::isfinite(v); }

}  // namespace

void ValidateTrajectorySpec(const TrajectorySpec& s) {
  Check(Finite(s.start) && Finite(s.velocity) && Finite(s.amplitude) && Finite(s.phase) &&
            Finite(s.offset),
        "every number of a reference must be finite");
  if (s.type == TrajectoryType::kTriangle || s.type == TrajectoryType::kSine) {
    Check(Finite(s.period) && s.period > 0.0, "period must be > 0 s");
  }
  if (s.type == TrajectoryType::kWaypoints) {
    Check(!s.times.empty(), "waypoints need at least one time");
    Check(s.times.size() == s.values.size(), "waypoints need as many values (" +
                                                 std::to_string(s.values.size()) + ") as times (" +
                                                 std::to_string(s.times.size()) + ")");
    Check(static_cast<int>(s.times.size()) <= kMaxWaypoints,
          "at most " + std::to_string(kMaxWaypoints) + " waypoints");
    double last = 0.0;
    for (std::size_t k = 0; k < s.times.size(); ++k) {
      Check(Finite(s.times[k]) && Finite(s.values[k]),
            "waypoint " + std::to_string(k) + ": times and values must be finite");
      Check(s.times[k] > last, "waypoint " + std::to_string(k) + ": time " +
                                   std::to_string(s.times[k]) +
                                   " s must be > 0 and later than the one before");
      last = s.times[k];
    }
  }
}

Reference::Reference(std::vector<TrajectorySpec> specs) : specs_(std::move(specs)) {
  start_.setZero(num_rows());
  for (int i = 0; i < num_rows(); ++i) {
    try {
      ValidateTrajectorySpec(specs_[i]);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("reference of row " + std::to_string(i) + ": " + e.what());
    }
    start_[i] = specs_[i].start;
    int steps = 0;
    while ((1u << steps) < specs_[i].times.size() + 1) ++steps;
    search_steps_.push_back(steps);
  }
}

void Reference::SetInitialValues(const Eigen::Ref<const VectorX>& x0) noexcept {
  for (int i = 0; i < num_rows(); ++i) {
    start_[i] = specs_[i].start_at_initial ? x0[i] : specs_[i].start;
  }
}

void Reference::SampleWaypoints(const TrajectorySpec& s, int steps, double t, double* value,
                                double* rate) noexcept {
  // Knots (0, 0), (times[k], values[k]); find the last knot at or before t, in `steps` steps.
  const int count = static_cast<int>(s.times.size());
  auto time_of = [&](int k) { return k == 0 ? 0.0 : s.times[k - 1]; };
  auto value_of = [&](int k) { return k == 0 ? 0.0 : s.values[k - 1]; };
  int lo = 0, hi = count;
  for (int i = 0; i < steps; ++i) {
    const int mid = (lo + hi + 1) / 2;
    if (time_of(mid) <= t) {
      lo = mid;
    } else {
      hi = mid - 1;
    }
  }
  if (lo >= count || t < 0.0) {  // after the last waypoint (or before the start): at rest
    *value = t < 0.0 ? 0.0 : value_of(count);
    *rate = 0.0;
    return;
  }
  // Minimum-jerk segment: s(τ) = 10τ³ − 15τ⁴ + 6τ⁵, at rest (ṡ = s̈ = 0) at both ends.
  const double t0 = time_of(lo), duration = time_of(lo + 1) - t0;
  const double v0 = value_of(lo), dv = value_of(lo + 1) - v0;
  const double tau = (t - t0) / duration;
  const double tau2 = tau * tau;
  *value = v0 + dv * tau2 * tau * (10.0 - 15.0 * tau + 6.0 * tau2);
  *rate = dv / duration * 30.0 * tau2 * (1.0 - 2.0 * tau + tau2);
}

void Reference::Sample(double t, ReferenceSample* out) const noexcept {
  out->value.resize(num_rows());
  out->rate.resize(num_rows());
  for (int i = 0; i < num_rows(); ++i) {
    const TrajectorySpec& s = specs_[i];
    double value = 0.0;
    double rate = 0.0;
    switch (s.type) {
      case TrajectoryType::kConstant:
        break;
      case TrajectoryType::kLine:
        value = s.velocity * t;
        rate = s.velocity;
        break;
      case TrajectoryType::kTriangle: {
        // Phase in [0, 1): rise 0→1 in the first quarter, fall 1→−1, rise −1→0.
        const double phase = t / s.period - std::floor(t / s.period);
        const double slope = 4.0 * s.amplitude / s.period;
        if (phase < 0.25) {
          value = 4.0 * phase;
          rate = slope;
        } else if (phase < 0.75) {
          value = 2.0 - 4.0 * phase;
          rate = -slope;
        } else {
          value = 4.0 * phase - 4.0;
          rate = slope;
        }
        value *= s.amplitude;
        break;
      }
      case TrajectoryType::kSine: {
        const double omega = 2.0 * M_PI / s.period;
        value = s.offset + s.amplitude * std::sin(omega * t + s.phase);
        rate = s.amplitude * omega * std::cos(omega * t + s.phase);
        break;
      }
      case TrajectoryType::kWaypoints:
        SampleWaypoints(s, search_steps_[i], t, &value, &rate);
        break;
    }
    out->value[i] = start_[i] + value;
    out->rate[i] = rate;
  }
}

}  // namespace augtask
