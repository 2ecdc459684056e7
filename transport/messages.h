#pragma once

/// Message translation and validation, kept apart from transport so that it can be tested
/// without a network (as Drake's IiwaCommandReceiver never subscribes itself).

#include <cstdint>

#include <augtask_msgs/controller_status_t.hpp>
#include <augtask_msgs/joint_command_t.hpp>
#include <augtask_msgs/joint_state_t.hpp>
#include <augtask_msgs/plant_status_t.hpp>

namespace augtask {

/// Fixed capacity of every joint or task array on the wire.
inline constexpr int kWireCapacity = 16;

/// Why a received message was dropped.
enum class Reject : int8_t {
  kNone = 0,         ///< valid
  kDecode,           ///< does not decode (wrong type, truncated, random bytes)
  kJointCount,       ///< num_joints differs from the robot's
  kNonFinite,        ///< NaN or ±Inf in a used entry
  kWrongSession,     ///< command for another plant run (a stranger, or a stale controller)
  kFutureSeq,        ///< command answers a state not yet published
  kStale,            ///< command answers a state older than the newest applied command
  kOutOfLimits,      ///< commanded position beyond the joint limits by more than the margin
  kOtherController,  ///< command from another controller than the one granted (or id 0)
  kBadTag,           ///< missing or wrong auth tag while a key is set (transport/message_auth.h)
};

/// Number of Reject values (for per-reason counters).
inline constexpr int kNumRejectReasons = static_cast<int>(Reject::kBadTag) + 1;

/// Human-readable name of a reject reason.
const char* ToString(Reject reason);

/// Decodes `size` bytes into `msg`. Returns kDecode on failure. noexcept, no allocation.
template <typename Msg>
Reject Decode(const void* data, uint32_t size, Msg* msg) noexcept {
  if (msg->decode(data, 0, static_cast<int>(size)) != static_cast<int>(size)) {
    return Reject::kDecode;
  }
  return Reject::kNone;
}

/// Checks a decoded state: joint count n and finite used entries.
Reject CheckState(const augtask_msgs::joint_state_t& msg, int n) noexcept;

/// Checks a decoded command against the plant's session, the controller granted control
/// (`granted_controller_id`, 0 = none yet: any non-zero id passes), the newest published seq,
/// the newest applied seq and the joint limits (a command beyond a limit by more than `margin`
/// is rejected; within the margin it is clamped later). Checked in that order.
Reject CheckCommand(const augtask_msgs::joint_command_t& msg, int n, int64_t session_id,
                    int64_t granted_controller_id, int64_t newest_published_seq,
                    int64_t newest_applied_seq, const double* lower, const double* upper,
                    double margin) noexcept;

}  // namespace augtask
