// LcmBus's defences against a flood: a bounded Drain(), and LCM's receive thread below a
// SCHED_FIFO caller. Over real udpm on loopback (ports 7906, 7907).
#include "transport/lcm_bus.h"

#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <thread>

namespace augtask {
namespace {

void Count(const lcm_recv_buf_t*, const char*, void* user) { ++*static_cast<int*>(user); }

TEST(LcmBus, DrainHandlesAtMostItsBudgetAndLeavesTheRestQueued) {
  LcmBus bus("udpm://239.255.76.67:7906?ttl=0");
  int handled = 0;
  bus.Subscribe("bus_test/flood", &Count, &handled);
  const int sent = kMaxMessagesPerDrain + 36;
  uint8_t payload[8] = {};
  for (int i = 0; i < sent; ++i) {
    ASSERT_EQ(lcm_publish(bus.get(), "bus_test/flood", payload, sizeof payload), 0);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // all in LCM's queue
  EXPECT_EQ(bus.Drain(), kMaxMessagesPerDrain);
  EXPECT_EQ(handled, kMaxMessagesPerDrain);
  EXPECT_EQ(bus.Drain(), sent - kMaxMessagesPerDrain);
  EXPECT_EQ(handled, sent);
  EXPECT_EQ(bus.Drain(), 0);
}

// Reads a thread's policy and priority. Returns false if it cannot.
bool PolicyOf(pid_t tid, int* policy, int* priority) {
  sched_param p{};
  *policy = sched_getscheduler(tid);
  if (*policy < 0 || sched_getparam(tid, &p) != 0) return false;
  *priority = p.sched_priority;
  return true;
}

TEST(LcmBus, ReceiveThreadRunsOnePriorityBelowAFifoCaller) {
  std::string summary;
  bool fifo = false;
  std::thread t([&] {
    sched_param p{};
    p.sched_priority = 20;
    fifo = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
    LcmBus bus("udpm://239.255.76.67:7907?ttl=0");
    int handled = 0;
    bus.Subscribe("bus_test/x", &Count, &handled);
    summary = bus.receive_thread_summary();
    if (!fifo) return;
    // "LCM receive thread <tid>: SCHED_FIFO 19 ...": check the kernel's view of that thread.
    const pid_t tid =
        static_cast<pid_t>(std::atoi(summary.c_str() + summary.find_first_of("0123456789")));
    int policy = -1, priority = -1;
    ASSERT_TRUE(PolicyOf(tid, &policy, &priority)) << summary;
    EXPECT_EQ(policy, SCHED_FIFO) << summary;
    EXPECT_EQ(priority, 19) << summary;
  });
  t.join();
  if (!fifo) GTEST_SKIP() << "no CAP_SYS_NICE here: SCHED_FIFO refused (" << summary << ")";
  EXPECT_NE(summary.find("SCHED_FIFO 19"), std::string::npos) << summary;
}

}  // namespace
}  // namespace augtask
