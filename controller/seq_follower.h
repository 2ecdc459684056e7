#pragma once

/// The controller's rule for following the plant's state sequence (seq), kept apart from
/// transport so that it can be tested without LCM (docs/security.md, "Seq following").

#include <cstdint>

namespace augtask {

/// What the controller does with one received state of its bound plant run.
enum class SeqVerdict : int8_t {
  kAccept = 0,  ///< continues the followed sequence: act on it
  kRepeat,      ///< the same seq as the last accepted one (lockstep re-send): answer it again
  kOld,         ///< older than the last accepted one (a duplicate or a replay): drop
  kHeld,        ///< jumps ahead: held as a candidate, not acted on until the plant confirms it
  kAdopted,     ///< confirms a candidate jump (the plant really went there): act on it
};

/// Follows the plant's seq as the plant produces it. Only the next state (last + 1) is accepted
/// at once. A state further ahead, by 2 or by a million, does not move what the controller
/// expects: it starts (or restarts) a candidate line. The candidate is adopted only once it has
/// been continued (each state within kWindow of the candidate's newest) for at least kConfirmNs
/// of the controller's clock without a single state on the followed line meanwhile: the
/// plant's own states keep coming on the followed line, so a forged jump (seq + 10 as much as
/// seq + 1000) is never confirmed while the plant is there, whereas a real jump (states lost on
/// the link) is confirmed by the plant's next states within kConfirmNs (those few states are
/// not answered: the cost of the rule). Pure, noexcept, allocation-free.
class SeqFollower {
 public:
  /// Most a candidate line's next state may be ahead of its newest (states lost in a row while
  /// the candidate is being confirmed).
  static constexpr int64_t kWindow = 10;
  /// Time a candidate line must run alone before it is adopted (ns of the controller's clock).
  static constexpr int64_t kConfirmNs = 3000000;

  /// Starts following at `seq` (the state the controller initialised from).
  void Reset(int64_t seq) noexcept;

  /// Classifies one state with sequence number `seq`, received at `now_ns` (CLOCK_MONOTONIC),
  /// and updates what is followed.
  SeqVerdict Next(int64_t seq, int64_t now_ns) noexcept;

  int64_t last() const noexcept { return last_; }
  bool has_candidate() const noexcept { return has_candidate_; }
  /// After kAdopted: the states held on the adopted line before it (the plant's own, not
  /// forged), and whether its first state was more than kWindow ahead (a far jump, not a few
  /// states lost).
  int64_t adopted_held() const noexcept { return adopted_held_; }
  bool adopted_far() const noexcept { return adopted_far_; }

 private:
  int64_t last_ = -1;
  bool has_candidate_ = false;
  int64_t candidate_last_ = 0;      ///< newest seq of the candidate line
  int64_t candidate_start_ns_ = 0;  ///< when the candidate line's first state arrived
  int64_t candidate_held_ = 0;      ///< states held on the candidate line
  bool candidate_far_ = false;      ///< its first state was more than kWindow ahead of last_
  int64_t adopted_held_ = 0;
  bool adopted_far_ = false;
};

}  // namespace augtask
