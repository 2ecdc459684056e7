#include "transport/stop_signal.h"

#include <signal.h>

#include <atomic>

namespace augtask {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};

void OnSignal(int signal_number) {
  g_signal = signal_number;
  g_stop = true;
}

}  // namespace

void InstallStopHandlers() {
  g_stop = false;
  g_signal = 0;
  signal(SIGINT, OnSignal);
  signal(SIGTERM, OnSignal);
}

void RestoreDefaultStopHandlers() {
  signal(SIGINT, SIG_DFL);
  signal(SIGTERM, SIG_DFL);
}

bool StopRequested() noexcept { return g_stop; }

int StopSignal() noexcept { return g_signal; }

}  // namespace augtask
