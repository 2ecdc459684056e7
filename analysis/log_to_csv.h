#pragma once

#include <string>
#include <vector>

#include "analysis/run_record.h"
#include "config/scenario.h"

namespace augtask {

/// What a run's LCM log holds, converted.
struct LogContents {
  std::vector<RunRecord> records;  ///< one per controller_status_t, paired with its state
  long states = 0;                 ///< joint_state_t events
  long commands = 0;               ///< joint_command_t events
  long statuses = 0;               ///< controller_status_t events
  long plant_statuses = 0;         ///< plant_status_t events
  long undecodable = 0;            ///< events on our channels that did not decode
};

/// Reads an LCM log (lcm-logger's format) of a run of `scenario` on channels with `prefix`,
/// and pairs every controller_status_t with the joint_state_t of the same seq and session into
/// a RunRecord: t = (seq − first seq) · period, q from the state, task values, σ̂, λ, w and
/// status from the status, and the exact σ_n recomputed from q (diagnostics). The result is
/// directly comparable with RunIdeal's records. Also writes `states_csv` (every state: t, seq,
/// holding, q, v, wall time, session id: forged states on the channel are in it too) and
/// `commands_csv` (every command: seq answered, wall time, hold, q) if not empty, and
/// `plant_status_csv` (each 1 Hz plant_status_t: wall time, cumulative ticks, on-time ticks,
/// misses, skipped cycles, rejected commands, holding).
/// The log is an untrusted file read with EventLogReader: the CSVs are written under temporary
/// names and appear only once the whole log has been read (no partial output).
/// @throws LogFormatError "LOG: event N at byte B: PROBLEM" for a malformed event (see
///   EventLogReader), or naming the log if it cannot be opened; std::runtime_error naming a CSV
///   that cannot be written.
LogContents ReadRunLog(const Scenario& scenario, const std::string& prefix,
                       const std::string& log_path, const std::string& states_csv = "",
                       const std::string& commands_csv = "",
                       const std::string& plant_status_csv = "");

}  // namespace augtask
