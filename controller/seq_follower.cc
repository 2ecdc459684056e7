#include "controller/seq_follower.h"

namespace augtask {

void SeqFollower::Reset(int64_t seq) noexcept {
  last_ = seq;
  has_candidate_ = false;
}

SeqVerdict SeqFollower::Next(int64_t seq, int64_t now_ns) noexcept {
  if (seq == last_) return SeqVerdict::kRepeat;
  if (seq < last_) return SeqVerdict::kOld;
  if (seq == last_ + 1) {
    // The followed line goes on: whatever jumped ahead meanwhile was not the plant.
    last_ = seq;
    has_candidate_ = false;
    return SeqVerdict::kAccept;
  }
  if (has_candidate_ && seq > candidate_last_ && seq - candidate_last_ <= kWindow) {
    candidate_last_ = seq;
    if (now_ns - candidate_start_ns_ >= kConfirmNs) {
      last_ = seq;
      has_candidate_ = false;
      adopted_held_ = candidate_held_;
      adopted_far_ = candidate_far_;
      return SeqVerdict::kAdopted;
    }
    ++candidate_held_;
    return SeqVerdict::kHeld;
  }
  // A new jump (or one that does not continue the candidate): it becomes the candidate.
  has_candidate_ = true;
  candidate_last_ = seq;
  candidate_start_ns_ = now_ns;
  candidate_held_ = 1;
  candidate_far_ = seq - last_ > kWindow;
  return SeqVerdict::kHeld;
}

}  // namespace augtask
