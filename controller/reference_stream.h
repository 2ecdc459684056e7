#pragma once

#include <augtask_msgs/reference_t.hpp>
#include <cstdint>

#include "config/reference_stream_spec.h"
#include "core/reference.h"
#include "transport/message_auth.h"
#include "transport/messages.h"

namespace augtask {

/// Why a reference_t was dropped (ReferenceStream::Offer).
enum class ReferenceReject : int8_t {
  kNone = 0,     ///< accepted
  kDecode,       ///< does not decode (wrong type, truncated, random bytes)
  kBadTag,       ///< missing or wrong auth tag while a key is set
  kNotBound,     ///< no plant run yet: the rows' initial values (the bounds) are unknown
  kWrongSource,  ///< neither the scenario's publisher_id nor the bound plant run's session_id
  kRowCount,     ///< num_rows differs from reference_stream.rows, or has_rate not 0 or 1
  kNonFinite,    ///< NaN or ±Inf in a used value or rate
  kOutOfBounds,  ///< a value further than max_offset from the row's initial value
  kRateTooHigh,  ///< |rate| above the row's max_rate
  kOldSeq,       ///< seq not above the newest accepted one of the same publisher and session
};

/// Number of ReferenceReject values (for per-reason counters).
inline constexpr int kNumReferenceRejects = static_cast<int>(ReferenceReject::kOldSeq) + 1;

/// Name of a reject reason, as in the controller summary ("reference_rejected_<name>").
const char* ToString(ReferenceReject reason);

/// The live reference of the rows a scenario streams (reference_t, docs/scenario.md).
///
/// Offer() takes one received message: decoded and checked in full (the tag, the source, the row
/// count, finite values, bounded values and rates, a rising seq), the newest valid one becomes
/// the target. Apply() runs once per tick: for each streamed row the desired value moves toward
/// target + rate · min(age, extrapolate) (age = wall time since the target arrived), by at most
/// max_rate · period per tick, so a step in the stream never makes the reference jump. Once no
/// valid message came for `timeout` the stream is stale: the target stays where it is (counted).
/// Until the first valid message the rows keep the scenario's own reference; the stream takes over
/// from the value that reference had then. Offer() and Apply() are noexcept and allocate nothing.
class ReferenceStream {
 public:
  /// @pre spec validated by the scenario loader (rows within num_task_rows, bounds > 0).
  ReferenceStream(const ReferenceStreamSpec& spec, const MessageAuth& auth);

  bool enabled() const noexcept { return spec_.enabled; }

  /// A new plant run: forgets target and seq, takes the rows' initial values from x0 (every
  /// task row's value at the run's first state) and the run's session id.
  void Reset(const Eigen::Ref<const VectorX>& x0, int64_t session_id) noexcept;

  /// Checks one encoded reference_t received at now_ns (CLOCK_MONOTONIC, ns); keeps it as the
  /// target if valid. Counts it (accepted or per reject reason).
  ReferenceReject Offer(const void* data, uint32_t size, int64_t now_ns) noexcept;

  /// Overwrites the streamed rows of `sample` (the scenario reference sampled for this tick)
  /// with the stream's desired value and its rate (the actual change per period).
  void Apply(int64_t now_ns, double period, ReferenceSample* sample) noexcept;

  int64_t accepted() const noexcept { return accepted_; }
  int64_t rejected() const noexcept { return rejected_; }
  int64_t rejected(ReferenceReject reason) const noexcept {
    return rejected_by_[static_cast<int>(reason)];
  }
  /// Times the stream went stale (fresh → no valid message for `timeout`).
  int64_t stale_episodes() const noexcept { return stale_episodes_; }
  /// Ticks on which the rate limit cut the step toward the target (on any row).
  int64_t limited_ticks() const noexcept { return limited_ticks_; }
  bool following() const noexcept { return following_; }
  bool stale() const noexcept { return stale_; }

 private:
  ReferenceStreamSpec spec_;
  MessageAuth auth_;
  int rows_ = 0;
  int64_t timeout_ns_ = 0;
  int64_t extrapolate_ns_ = 0;
  augtask_msgs::reference_t incoming_{};
  uint8_t verify_buffer_[kMaxMessageBytes] = {};
  bool bound_ = false;      // Reset() seen: initial values known
  int64_t session_id_ = 0;  // the bound plant run's
  double initial_[kWireCapacity] = {};
  // The newest accepted message.
  bool have_target_ = false;
  double target_[kWireCapacity] = {};
  double target_rate_[kWireCapacity] = {};
  int64_t target_ns_ = 0;
  int64_t last_publisher_ = 0, last_session_ = 0, last_seq_ = 0;
  // The desired values the stream hands out (continuous, rate-limited).
  bool following_ = false;
  double desired_[kWireCapacity] = {};
  bool stale_ = false;
  int64_t accepted_ = 0, rejected_ = 0, stale_episodes_ = 0, limited_ticks_ = 0;
  int64_t rejected_by_[kNumReferenceRejects] = {};
};

}  // namespace augtask
