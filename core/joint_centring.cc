#include "core/joint_centring.h"

#include <cmath>

namespace augtask {

JointCentring::JointCentring(const KinematicChain& chain, double gain, double period)
    : on_(gain > 0.0) {
  const int n = chain.num_joints();
  middle_.setZero(n);
  rate_.setZero(n);
  for (int i = 0; i < n; ++i) {
    const JointLimits& lim = chain.limits(i);
    if (!std::isfinite(lim.lower) || !std::isfinite(lim.upper)) continue;  // continuous joint
    middle_[i] = 0.5 * (lim.lower + lim.upper);
    rate_[i] = gain * period;
  }
}

void JointCentring::Calc(const Eigen::Ref<const VectorQ>& q, VectorQ* z) const noexcept {
  *z = -rate_.cwiseProduct(q - middle_);
}

}  // namespace augtask
