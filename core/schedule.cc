#include "core/schedule.h"

#include <cmath>

namespace augtask {

Schedule CalcSchedule(double sigma_hat, const ScheduleParams& params) noexcept {
  Schedule out;
  if (!(sigma_hat < params.epsilon)) return out;  // outside the singular region (or NaN)
  const double s = sigma_hat / params.epsilon;
  const double shape = 1.0 - s * s;                   // in (0, 1]
  out.lambda = std::sqrt(shape) * params.lambda_max;  // eq. (19)
  // eq. (20), written as w_min + (1 − √shape)(1 − w_min) so that w ≥ w_min also after rounding
  out.w = params.w_min + (1.0 - std::sqrt(shape)) * (1.0 - params.w_min);
  return out;
}

}  // namespace augtask
