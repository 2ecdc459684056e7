#include "transport/rt_setup.h"

#include <fcntl.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

namespace augtask {

RtResult LockMemory() {
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) return {true, "mlockall ok"};
  return {false, std::string("mlockall refused: ") + std::strerror(errno)};
}

RtResult StopLockingNewMemory() {
  if (mlockall(MCL_CURRENT) == 0) return {true, "new memory no longer locked"};
  return {false, std::string("mlockall(MCL_CURRENT) refused: ") + std::strerror(errno)};
}

RtResult SetFifoPriority(int priority) {
  if (priority <= 0) return {false, "SCHED_FIFO off (SCHED_OTHER)"};
  sched_param p{};
  p.sched_priority = priority;
  const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p);
  if (err == 0) return {true, "SCHED_FIFO " + std::to_string(priority) + " ok"};
  return {false, "SCHED_FIFO " + std::to_string(priority) + " refused: " + std::strerror(err)};
}

RtResult SetCpuAffinity(int cpu) {
  if (cpu < 0) return {false, "CPU affinity off"};
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  const int err = pthread_setaffinity_np(pthread_self(), sizeof set, &set);
  if (err == 0) return {true, "CPU " + std::to_string(cpu) + " ok"};
  return {false, "CPU " + std::to_string(cpu) + " refused: " + std::strerror(err)};
}

RtResult HoldCpuDmaLatencyZero(int* fd) {
  *fd = open("/dev/cpu_dma_latency", O_WRONLY | O_CLOEXEC);
  if (*fd < 0) return {false, std::string("PM QoS refused: ") + std::strerror(errno)};
  const int32_t zero = 0;
  if (write(*fd, &zero, sizeof zero) != static_cast<ssize_t>(sizeof zero)) {
    const std::string why = std::strerror(errno);
    close(*fd);
    *fd = -1;
    return {false, "PM QoS refused: " + why};
  }
  return {true, "PM QoS cpu_dma_latency 0 ok"};
}

std::string RtReport::Summary() const {
  return mlock.message + "; " + fifo.message + "; " + affinity.message + "; " + pm_qos.message;
}

RtReport ApplyRtSettings(const RtSettings& s) {
  RtReport r;
  r.mlock = s.mlock ? LockMemory() : RtResult{false, "mlockall off"};
  r.fifo = SetFifoPriority(s.fifo_priority);
  r.affinity = SetCpuAffinity(s.cpu);
  r.pm_qos = s.pm_qos ? HoldCpuDmaLatencyZero(&r.pm_qos_fd) : RtResult{false, "PM QoS off"};
  return r;
}

}  // namespace augtask
