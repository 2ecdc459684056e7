// Process set-up (transport/rt_setup.h): every step says what it did, and on a machine that
// refuses (no CAP_SYS_NICE, a container) it reports why instead of aborting. The scheduling
// steps run on a thread of their own so that the test process is left as it was.
#include "transport/rt_setup.h"

#include <gtest/gtest.h>
#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>

#include <string>
#include <thread>

namespace augtask {
namespace {

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Either it took effect (and says what it did) or it says it was refused and why.
void ExpectOkOrRefused(const RtResult& r) {
  if (r.ok) {
    EXPECT_FALSE(r.message.empty());
    EXPECT_FALSE(Contains(r.message, "refused")) << r.message;
  } else {
    EXPECT_TRUE(Contains(r.message, "refused: ")) << r.message;
  }
}

TEST(RtSetup, OffSettingsDoNothingAndSaySo) {
  RtSettings off;
  off.mlock = false;
  off.fifo_priority = 0;
  off.cpu = -1;
  off.pm_qos = false;
  const RtReport r = ApplyRtSettings(off);
  EXPECT_FALSE(r.mlock.ok || r.fifo.ok || r.affinity.ok || r.pm_qos.ok);
  EXPECT_EQ(r.pm_qos_fd, -1);
  EXPECT_EQ(r.Summary(), "mlockall off; SCHED_FIFO off (SCHED_OTHER); CPU affinity off; PM QoS off");
}

TEST(RtSetup, FifoAndAffinityTakeEffectOrSayWhyNot) {
  std::thread worker([] {
    const RtResult fifo = SetFifoPriority(1);
    ExpectOkOrRefused(fifo);
    if (fifo.ok) {
      EXPECT_EQ(sched_getscheduler(0), SCHED_FIFO);
    }
    const RtResult cpu = SetCpuAffinity(0);
    ExpectOkOrRefused(cpu);
    if (cpu.ok) {
      EXPECT_EQ(sched_getcpu(), 0);
    }
    EXPECT_FALSE(SetFifoPriority(0).ok);
    EXPECT_FALSE(SetCpuAffinity(-1).ok);
  });
  worker.join();
  // A CPU that does not exist is refused, never fatal.
  std::thread nowhere([] {
    const RtResult r = SetCpuAffinity(CPU_SETSIZE - 1);
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(Contains(r.message, "refused: ")) << r.message;
  });
  nowhere.join();
}

TEST(RtSetup, MemoryLockingAndPmQosTakeEffectOrSayWhyNot) {
  const RtResult lock = LockMemory();
  ExpectOkOrRefused(lock);
  ExpectOkOrRefused(StopLockingNewMemory());
  munlockall();
  int fd = -2;
  const RtResult qos = HoldCpuDmaLatencyZero(&fd);
  ExpectOkOrRefused(qos);
  if (qos.ok) {
    EXPECT_GE(fd, 0);
    close(fd);
  } else {
    EXPECT_EQ(fd, -1);
  }
}

}  // namespace
}  // namespace augtask
