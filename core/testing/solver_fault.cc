#include "core/testing/solver_fault.h"

#include <atomic>

namespace augtask {
namespace {

std::atomic<SolverFault> g_fault{SolverFault::kNone};

}  // namespace

SolverFault ActiveSolverFault() noexcept { return g_fault.load(std::memory_order_relaxed); }

ScopedSolverFault::ScopedSolverFault(SolverFault fault) : previous_(g_fault.exchange(fault)) {}

ScopedSolverFault::~ScopedSolverFault() { g_fault.store(previous_); }

}  // namespace augtask
