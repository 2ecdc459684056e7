#pragma once

#include <cstdint>
#include <string>

namespace augtask {

/// Longest span of sim time augtask-render renders from a log (s): one hour.
constexpr int64_t kMaxRenderSpanSeconds = 3600;
/// Largest sim time of a state augtask-render accepts (µs, 10^13 µs ≈ 116 days): the frame
/// clock's slot arithmetic (µs · fps, fps ≤ 1000) stays far from int64 overflow.
constexpr int64_t kMaxRenderUtime = 10000000000000;

/// What a log holds for the renderer: its valid states' span.
struct LogScan {
  long events = 0;          ///< events in the log
  long states = 0;          ///< valid, increasing joint states on the state channel
  int64_t first_utime = 0;  ///< sim time of the first valid state (µs)
  int64_t last_utime = 0;   ///< sim time of the last valid state (µs)
  int64_t slots = 0;        ///< frame slots between them at the fps
};

/// Reads the whole log at `path` (EventLogReader: an untrusted file) before anything is
/// rendered, and finds the span of its valid joint states on `state_channel` (decoded, with
/// `num_joints` joints, sim time increasing; others are skipped as the renderer skips them).
/// @throws LogFormatError "PATH: event N at byte B: PROBLEM" for a malformed event; for a valid
///   state whose sim time exceeds kMaxRenderUtime; and for one that is more than
///   kMaxRenderSpanSeconds of sim time after the first state (its frames would be more than an
///   hour at `fps`). @throws std::runtime_error naming the log when it is missing or holds no
///   valid state.
LogScan ScanLog(const std::string& path, const std::string& state_channel, int num_joints, int fps);

}  // namespace augtask
