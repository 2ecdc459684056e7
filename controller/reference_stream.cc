#include "controller/reference_stream.h"

#include <algorithm>
#include <cmath>

namespace augtask {

const char* ToString(ReferenceReject reason) {
  switch (reason) {
    case ReferenceReject::kNone:
      return "accepted";
    case ReferenceReject::kDecode:
      return "decode";
    case ReferenceReject::kBadTag:
      return "bad_tag";
    case ReferenceReject::kNotBound:
      return "not_bound";
    case ReferenceReject::kWrongSource:
      return "wrong_source";
    case ReferenceReject::kRowCount:
      return "row_count";
    case ReferenceReject::kNonFinite:
      return "non_finite";
    case ReferenceReject::kOutOfBounds:
      return "out_of_bounds";
    case ReferenceReject::kRateTooHigh:
      return "rate_too_high";
    case ReferenceReject::kOldSeq:
      return "old_seq";
  }
  return "unknown";
}

ReferenceStream::ReferenceStream(const ReferenceStreamSpec& spec, const MessageAuth& auth)
    : spec_(spec),
      auth_(auth),
      rows_(static_cast<int>(spec.rows.size())),
      timeout_ns_(static_cast<int64_t>(std::llround(spec.timeout * 1e9))),
      extrapolate_ns_(static_cast<int64_t>(std::llround(spec.extrapolate * 1e9))) {}

void ReferenceStream::Reset(const Eigen::Ref<const VectorX>& x0, int64_t session_id) noexcept {
  for (int r = 0; r < rows_; ++r) initial_[r] = x0[spec_.rows[r]];
  session_id_ = session_id;
  bound_ = true;
  have_target_ = false;
  following_ = false;
  stale_ = false;
  last_publisher_ = last_session_ = last_seq_ = 0;
}

ReferenceReject ReferenceStream::Offer(const void* data, uint32_t size, int64_t now_ns) noexcept {
  const augtask_msgs::reference_t& m = incoming_;
  ReferenceReject r = ReferenceReject::kNone;
  if (Decode(data, size, &incoming_) != Reject::kNone) {
    r = ReferenceReject::kDecode;
  } else if (!auth_.Verify(data, size, verify_buffer_, kMaxMessageBytes)) {
    r = ReferenceReject::kBadTag;
  } else if (!bound_) {
    r = ReferenceReject::kNotBound;
  } else if (!((spec_.publisher_id != 0 && m.publisher_id == spec_.publisher_id) ||
               (m.session_id != 0 && m.session_id == session_id_))) {
    r = ReferenceReject::kWrongSource;
  } else if (m.num_rows != rows_ || (m.has_rate != 0 && m.has_rate != 1)) {
    r = ReferenceReject::kRowCount;
  } else {
    for (int i = 0; i < rows_ && r == ReferenceReject::kNone; ++i) {
      const double rate = m.has_rate ? m.rate[i] : 0.0;
      if (!std::isfinite(m.value[i]) || !std::isfinite(rate)) {
        r = ReferenceReject::kNonFinite;
      } else if (std::abs(m.value[i] - initial_[i]) > spec_.max_offset[i]) {
        r = ReferenceReject::kOutOfBounds;
      } else if (std::abs(rate) > spec_.max_rate[i]) {
        r = ReferenceReject::kRateTooHigh;
      }
    }
    if (r == ReferenceReject::kNone && have_target_ && m.publisher_id == last_publisher_ &&
        m.session_id == last_session_ && m.seq <= last_seq_) {
      r = ReferenceReject::kOldSeq;
    }
  }
  if (r != ReferenceReject::kNone) {
    ++rejected_;
    ++rejected_by_[static_cast<int>(r)];
    return r;
  }
  for (int i = 0; i < rows_; ++i) {
    target_[i] = m.value[i];
    target_rate_[i] = m.has_rate ? m.rate[i] : 0.0;
  }
  target_ns_ = now_ns;
  have_target_ = true;
  last_publisher_ = m.publisher_id;
  last_session_ = m.session_id;
  last_seq_ = m.seq;
  ++accepted_;
  return r;
}

void ReferenceStream::Apply(int64_t now_ns, double period, ReferenceSample* sample) noexcept {
  if (!spec_.enabled) return;
  if (!following_) {
    // Not following yet: the scenario's reference; the stream starts from its value.
    for (int r = 0; r < rows_; ++r) desired_[r] = sample->value[spec_.rows[r]];
    if (!have_target_) return;
    following_ = true;
  }
  const int64_t age_ns = std::max<int64_t>(0, now_ns - target_ns_);
  const bool stale = age_ns > timeout_ns_;
  if (stale && !stale_) ++stale_episodes_;
  stale_ = stale;
  const double age = 1e-9 * static_cast<double>(std::min(age_ns, extrapolate_ns_));
  bool limited = false;
  for (int r = 0; r < rows_; ++r) {
    const double goal = target_[r] + target_rate_[r] * age;
    const double max_step = spec_.max_rate[r] * period;
    double step = goal - desired_[r];
    if (std::abs(step) > max_step) {
      step = std::copysign(max_step, step);
      limited = true;
    }
    desired_[r] += step;
    const int i = spec_.rows[r];
    sample->value[i] = desired_[r];
    sample->rate[i] = step / period;
  }
  if (limited) ++limited_ticks_;
}

}  // namespace augtask
