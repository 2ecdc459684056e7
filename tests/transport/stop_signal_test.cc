// The one stop-signal implementation (transport/stop_signal.h): nothing requested before a
// signal, SIGTERM (or SIGINT) then asks to stop and is remembered as the reason; installing
// again starts afresh; restoring the defaults lets SIGTERM terminate again.
#include "transport/stop_signal.h"

#include <gtest/gtest.h>
#include <signal.h>

namespace augtask {
namespace {

TEST(StopSignal, ASignalAfterInstallAsksToStopAndNamesItself) {
  InstallStopHandlers();
  EXPECT_FALSE(StopRequested());
  EXPECT_EQ(StopSignal(), 0);
  ASSERT_EQ(raise(SIGTERM), 0);  // handled: the test process lives on
  EXPECT_TRUE(StopRequested());
  EXPECT_EQ(StopSignal(), SIGTERM);
  ASSERT_EQ(raise(SIGINT), 0);
  EXPECT_EQ(StopSignal(), SIGINT);  // the latest one
}

TEST(StopSignal, InstallingAgainForgetsTheEarlierRequest) {
  InstallStopHandlers();
  ASSERT_EQ(raise(SIGTERM), 0);
  ASSERT_TRUE(StopRequested());
  InstallStopHandlers();
  EXPECT_FALSE(StopRequested());
  EXPECT_EQ(StopSignal(), 0);
}

TEST(StopSignal, RestoringTheDefaultsMakesSigtermTerminateAgain) {
  InstallStopHandlers();
  RestoreDefaultStopHandlers();
  EXPECT_EXIT(raise(SIGTERM), ::testing::KilledBySignal(SIGTERM), "");
  EXPECT_FALSE(StopRequested());
}

}  // namespace
}  // namespace augtask
