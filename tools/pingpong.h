#pragma once

#include <cstdint>
#include <string>

#include "transport/rt_setup.h"

namespace augtask {

/// The ping-pong's message sizes: the puma7 scenarios' 7 joints.
inline constexpr int kPingPongJoints = 7;
/// The ping's period: the loop's 1 kHz.
inline constexpr int64_t kPingPongPeriodNs = 1000000;

/// Options of one augtask-pingpong process (its flags).
struct PingPongOptions {
  bool ping = true;  ///< ping (the plant's side) or pong (the controller's)
  std::string lcm_url;
  std::string channel_prefix;
  double duration = 10.0;      ///< s; ping: ticks = duration / period; pong: <= 0 until a signal
  std::string summary_json;    ///< ping: the plant's summary keys; pong: its own counts
  std::string histograms_csv;  ///< ping: period, wakeup, rtt (the plant's CSV format)
  /// ping: µs of busy work between the wake-up and the publish, as the plant's step (an
  /// experiment: what the plant's step before its publish costs the structure); 0: none
  int work_us = 0;
  /// pong: publish a controller_status_t after each command, as the controller does (an
  /// experiment: what its second datagram per tick costs)
  bool status = false;
  RtSettings rt;  ///< mlockall, SCHED_FIFO, CPU (as plant and controller)
  bool quiet = false;
};

/// The structure of the plant-controller pair with none of its work: the transport's own limit
/// at 1 kHz (scripts/jitter's pingpong case; docs/validation.md).
///
/// ping is the plant's loop without MuJoCo: an absolute CLOCK_MONOTONIC deadline every 1 ms;
/// publish joint_state_t k, handle joint_command_t as it arrives until the deadline
/// (LcmBus::DrainUntil, the plant's wait), count the tick as the plant does (DeadlineBook: on
/// time when the command answering k arrived before the deadline, else a miss; holding until
/// the first answer). pong is the controller's loop without the solver: WaitAndDrain(50), then
/// answer the newest state with a joint_command_t echoing its seq and session. Both use LcmBus,
/// LoopPublisher (unsigned, as the pair's default), ApplyRtSettings and mlockall as the pair
/// does, and allocate nothing on the loop.
/// @return the exit code: 0 done, 1 set-up error, 128 + signal when a ping was interrupted.
int RunPingPong(const PingPongOptions& options);

}  // namespace augtask
