#pragma once

namespace augtask {

/// SIGINT and SIGTERM ask a process's loop to stop: InstallStopHandlers() once at start, then
/// the loop polls StopRequested() (a lock-free atomic load, safe on the real-time path) and the
/// process exits 128 + StopSignal() when a signal cut a timed run short.
void InstallStopHandlers();
bool StopRequested() noexcept;
/// The signal that asked to stop, 0 if none.
int StopSignal() noexcept;

}  // namespace augtask
