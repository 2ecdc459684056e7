#pragma once

#include <string>

#include "transport/rt_setup.h"

namespace augtask {

/// The options every loop process has (plant, controller), filled once from the flags and the
/// scenario by ProcessFlags::FillLoopOptions (config/process_flags.h). PlantOptions and
/// ControllerOptions add their own.
struct LoopOptions {
  std::string lcm_url;
  std::string channel_prefix;
  double duration = 0.0;       ///< s to run (the process says of which time); <= 0: forever
  std::string summary_json;    ///< write the final summary here as JSON (optional)
  std::string histograms_csv;  ///< write the timing histograms here as CSV (optional)
  /// Shared key file (32 bytes, not readable by other users) authenticating states and
  /// commands (docs/security.md); empty: no authentication.
  std::string auth_key_file;
  RtSettings rt;  ///< mlockall, SCHED_FIFO, CPU affinity (reported, never fatal)
  bool quiet = false;
};

}  // namespace augtask
