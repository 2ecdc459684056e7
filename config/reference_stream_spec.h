#pragma once

#include <cstdint>
#include <vector>

namespace augtask {

/// The scenario's `reference_stream` block (docs/scenario.md "Reference stream"): which task rows
/// take their desired values from reference_t messages on the channel `<prefix>reference`, whom
/// to accept them from, and how the controller follows them.
struct ReferenceStreamSpec {
  bool enabled = false;   ///< the block is present
  std::vector<int> rows;  ///< task row indices streamed, in the message's order (1..16, distinct)
  /// Accepted publisher id (no unit); 0: only messages naming the bound plant run's session_id.
  int64_t publisher_id = 0;
  double timeout = 0.2;  ///< s (wall clock) without a valid message before the target is held
  /// s (wall clock): a message's rates move its target for at most this long after it arrived
  /// (value + rate · min(age, extrapolate)); ≤ timeout.
  double extrapolate = 0.05;
  std::vector<double> max_rate;    ///< per streamed row: units/s the target may move (and rates)
  std::vector<double> max_offset;  ///< per streamed row: |value − the row's initial value| bound
};

}  // namespace augtask
