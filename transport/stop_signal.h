#pragma once

namespace augtask {

/// SIGINT and SIGTERM ask a process's loop to stop: InstallStopHandlers() once at start, then
/// the loop polls StopRequested() (a lock-free atomic load, safe on the real-time path) and the
/// process exits 128 + StopSignal() when a signal cut a timed run short. The one implementation
/// for every process (plant, controller, renderer, tools).
///
/// InstallStopHandlers() also forgets an earlier request, so that a process that listens more
/// than once (the renderer's live mode, in tests) starts each time with none pending.
void InstallStopHandlers();
/// Gives SIGINT and SIGTERM back their default action (terminate), e.g. once a loop that
/// polled StopRequested() is over and the rest of the process does not poll it.
void RestoreDefaultStopHandlers();
bool StopRequested() noexcept;
/// The signal that asked to stop, 0 if none.
int StopSignal() noexcept;

}  // namespace augtask
