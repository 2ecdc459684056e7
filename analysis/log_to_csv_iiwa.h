#pragma once

#include <cstdint>
#include <cstdio>
#include <map>

#include "analysis/log_to_csv.h"
#include "core/notation.h"
#include "transport/event_log.h"

namespace augtask {

/// The iiwa driver's messages in a run's log (scenario driver: drake_iiwa; docs/real-arm.md):
/// an IIWA_STATUS event counts as a state, its positions kept by utime in `q_by_utime` (the
/// controller_status_t of that tick carries the same utime as utime_sim) and written to
/// `states_out` (if not null) as t = utime, seq = utime (µs), holding 0, q, v, utime_wall = the
/// logger's receive time, session 0; an IIWA_COMMAND event counts as a command, written to
/// `commands_out` as seq_answered = the utime it echoes, utime_wall = the logger's receive time,
/// hold 0, q. Both channels' receive times give the status rate and the status-to-command
/// latency as a third process saw them. A message that does not decode (or has another joint
/// count than n) counts as undecodable.
/// @return false if the event is on neither channel (nothing done).
bool ReadIiwaEvent(const LogEvent& event, int n, std::FILE* states_out, std::FILE* commands_out,
                   std::map<int64_t, VectorQ>* q_by_utime, LogContents* out);

}  // namespace augtask
