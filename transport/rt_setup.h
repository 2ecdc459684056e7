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
/// After set-up, with LockMemory() in effect: what is mapped now stays locked and resident;
/// memory mapped from now on is not locked (mlockall(MCL_CURRENT): MCL_FUTURE off). The loops
/// map nothing after set-up (they allocate nothing: tick_alloc_test, rt_alloc tests); LCM's
/// receive thread does, for hostile datagrams: a first fragment announcing a 256 MB message
/// makes it malloc 256 MB, which with MCL_FUTURE the kernel faulted in and locked whole, on the
/// loop's CPU (875 ms without a tick; docs/validation.md).
RtResult StopLockingNewMemory();
/// SCHED_FIFO at `priority` (1..99) for the calling thread; needs CAP_SYS_NICE.
RtResult SetFifoPriority(int priority);
/// Pins the calling thread to `cpu` (0-based); cpu < 0 leaves it free.
RtResult SetCpuAffinity(int cpu);

/// Holds /dev/cpu_dma_latency at 0 µs for the life of the process (no deep CPU idle states:
/// faster wake-ups, more power). Returns the open descriptor in `fd` (keep it open).
RtResult HoldCpuDmaLatencyZero(int* fd);

/// Real-time settings of one process, and what took effect.
struct RtSettings {
  bool mlock = true;
  int fifo_priority = 80;  ///< 0: stay SCHED_OTHER
  int cpu = -1;            ///< -1: no pinning
  bool pm_qos = false;     ///< hold /dev/cpu_dma_latency at 0 (see HoldCpuDmaLatencyZero)
};
struct RtReport {
  RtResult mlock, fifo, affinity, pm_qos;
  int pm_qos_fd = -1;
  /// One line for the log, e.g. "mlockall ok; SCHED_FIFO 80 ok; CPU 0 ok; PM QoS off".
  std::string Summary() const;
};

/// Applies the settings; never aborts: on a machine that refuses (no CAP_SYS_NICE, a
/// container) the step reports why and the process runs on without it.
RtReport ApplyRtSettings(const RtSettings& settings);

}  // namespace augtask
