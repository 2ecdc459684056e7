#include "controller/reference.h"

#include <cmath>

namespace augtask {

Reference::Reference(std::vector<TrajectorySpec> specs) : specs_(std::move(specs)) {
  start_.setZero(num_rows());
  for (int i = 0; i < num_rows(); ++i) start_[i] = specs_[i].start;
}

void Reference::SetInitialValues(const Eigen::Ref<const VectorX>& x0) noexcept {
  for (int i = 0; i < num_rows(); ++i) {
    start_[i] = specs_[i].start_at_initial ? x0[i] : specs_[i].start;
  }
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
    }
    out->value[i] = start_[i] + value;
    out->rate[i] = rate;
  }
}

}  // namespace augtask
