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
  signal(SIGINT, OnSignal);
  signal(SIGTERM, OnSignal);
}

bool StopRequested() noexcept { return g_stop; }

int StopSignal() noexcept { return g_signal; }

}  // namespace augtask
