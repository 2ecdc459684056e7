#pragma once

#include <cstdint>

namespace augtask::testing {

/// Counts heap allocations (malloc, calloc, realloc, aligned_alloc, posix_memalign, memalign,
/// and so operator new) made by the calling thread while an instance is alive. The interposer
/// replaces the C allocation functions for the whole test binary, so Eigen's std::malloc is
/// caught too (an operator-new counter would miss it).
class MallocCounter {
 public:
  MallocCounter();
  ~MallocCounter();
  MallocCounter(const MallocCounter&) = delete;
  MallocCounter& operator=(const MallocCounter&) = delete;

  /// Allocations counted so far on this thread.
  int64_t count() const;
};

}  // namespace augtask::testing
