// LcmBus's defences against a flood: a bounded Drain(), and no LCM receive thread. Over real udpm on loopback (ports 7906, 7907).
#include "transport/lcm_bus.h"

#include <gtest/gtest.h>
#include <dirent.h>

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
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // all in the socket's queue
  EXPECT_EQ(bus.Drain(), kMaxMessagesPerDrain);
  EXPECT_EQ(handled, kMaxMessagesPerDrain);
  EXPECT_EQ(bus.Drain(), sent - kMaxMessagesPerDrain);
  EXPECT_EQ(handled, sent);
  EXPECT_EQ(bus.Drain(), 0);
}

// Issue 24: the process's own receive path starts no thread (LCM's started one on the first
// subscribe, which reassembled fragments and cached channel names).
int Threads() {
  int n = 0;
  if (DIR* d = opendir("/proc/self/task")) {
    while (const dirent* e = readdir(d)) n += e->d_name[0] != '.';
    closedir(d);
  }
  return n;
}

TEST(LcmBus, SubscribingStartsNoReceiveThread) {
  LcmBus bus("udpm://239.255.76.67:7907?ttl=0");
  const int before = Threads();
  int handled = 0;
  bus.Subscribe("bus_test/x", &Count, &handled);
  uint8_t payload[8] = {};
  ASSERT_EQ(lcm_publish(bus.get(), "bus_test/x", payload, sizeof payload), 0);
  ASSERT_TRUE(bus.WaitAndDrain(2000));
  EXPECT_EQ(handled, 1);
  EXPECT_EQ(Threads(), before);
  EXPECT_NE(bus.receive_summary().find("no LCM receive thread"), std::string::npos);
}

}  // namespace
}  // namespace augtask
