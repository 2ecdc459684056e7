#pragma once

/// @file
/// AUGTASK_DEMAND(condition, message): the core's set-up checks, in the manner of Drake's
/// DRAKE_DEMAND and Pinocchio's PINOCCHIO_CHECK_ARGUMENT_SIZE, but throwing
/// std::invalid_argument (set-up errors are the caller's, to report with the file and key that
/// gave them; docs/design.md "Errors"), never aborting. For constructors and other set-up
/// calls only: the real-time calls (Tick, Solve, Update) are noexcept and check nothing, so
/// every size they trust is demanded when their object is built. Internal to the core's
/// sources (not installed).

#include <string>

namespace augtask {
namespace internal {

/// Throws std::invalid_argument("MESSAGE [CONDITION failed at FILE:LINE]").
[[noreturn]] void ThrowDemandFailed(const char* condition, const char* file, int line,
                                    const std::string& message);

}  // namespace internal
}  // namespace augtask

/// If `condition` is false, throws std::invalid_argument with `message` (a std::string
/// expression, evaluated only then), the condition's text and where it was demanded.
#define AUGTASK_DEMAND(condition, message)                                                   \
  do {                                                                                       \
    if (!(condition)) {                                                                      \
      ::augtask::internal::ThrowDemandFailed(#condition, __FILE__, __LINE__, (message));     \
    }                                                                                        \
  } while (false)
