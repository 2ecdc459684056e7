#include "transport/messages.h"

#include <cmath>

namespace augtask {

const char* ToString(Reject reason) {
  switch (reason) {
    case Reject::kNone: return "valid";
    case Reject::kDecode: return "does not decode";
    case Reject::kJointCount: return "wrong joint count";
    case Reject::kNonFinite: return "non-finite value";
    case Reject::kWrongSession: return "wrong session id";
    case Reject::kFutureSeq: return "answers a future state";
    case Reject::kStale: return "stale (older than the applied command)";
    case Reject::kOutOfLimits: return "position outside the joint limits";
    case Reject::kOtherController: return "from another controller than the one in control";
    case Reject::kBadTag: return "missing or wrong auth tag";
  }
  return "unknown";
}

namespace {
bool AllFinite(const double* v, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}
}  // namespace

Reject CheckState(const augtask_msgs::joint_state_t& msg, int n) noexcept {
  if (msg.num_joints != n || n < 1 || n > kWireCapacity) return Reject::kJointCount;
  if (!AllFinite(msg.position, n) || !AllFinite(msg.velocity, n)) return Reject::kNonFinite;
  return Reject::kNone;
}

Reject CheckCommand(const augtask_msgs::joint_command_t& msg, int n, int64_t session_id,
                    int64_t granted_controller_id, int64_t newest_published_seq,
                    int64_t newest_applied_seq, const double* lower, const double* upper,
                    double margin) noexcept {
  if (msg.session_id != session_id) return Reject::kWrongSession;
  if (msg.controller_id == 0 ||
      (granted_controller_id != 0 && msg.controller_id != granted_controller_id)) {
    return Reject::kOtherController;
  }
  if (msg.num_joints != n || n < 1 || n > kWireCapacity) return Reject::kJointCount;
  if (!AllFinite(msg.position, n) || !AllFinite(msg.velocity, n)) return Reject::kNonFinite;
  if (msg.seq_answered > newest_published_seq) return Reject::kFutureSeq;
  if (msg.seq_answered < newest_applied_seq) return Reject::kStale;
  for (int i = 0; i < n; ++i) {
    if (msg.position[i] < lower[i] - margin || msg.position[i] > upper[i] + margin) {
      return Reject::kOutOfLimits;
    }
  }
  return Reject::kNone;
}

}  // namespace augtask
