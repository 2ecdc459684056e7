#pragma once

#include <string>

namespace augtask {

/// Outcome of one process set-up step: whether it took effect, and a one-line message.
struct RtResult {
  bool ok = false;
  std::string message;
};

/// Locks current and future memory (mlockall), so page faults cannot stall the loop.
RtResult LockMemory();
/// SCHED_FIFO at `priority` (1..99) for the calling thread; needs CAP_SYS_NICE.
RtResult SetFifoPriority(int priority);
/// Pins the calling thread to `cpu` (0-based); cpu < 0 leaves it free.
RtResult SetCpuAffinity(int cpu);

/// Real-time settings of one process, and what took effect.
struct RtSettings {
  bool mlock = true;
  int fifo_priority = 80;  ///< 0: stay SCHED_OTHER
  int cpu = -1;            ///< -1: no pinning
};
struct RtReport {
  RtResult mlock, fifo, affinity;
  /// One line for the log, e.g. "mlockall ok; SCHED_FIFO 80 ok; CPU 0 ok".
  std::string Summary() const;
};

/// Applies the settings; never aborts: on a machine that refuses (no CAP_SYS_NICE, a
/// container) the step reports why and the process runs on without it.
RtReport ApplyRtSettings(const RtSettings& settings);

}  // namespace augtask
