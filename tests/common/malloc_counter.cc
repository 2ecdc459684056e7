#include "tests/common/malloc_counter.h"

#include <cstddef>

namespace {
thread_local bool tl_counting = false;
thread_local int64_t tl_count = 0;
inline void CountAllocation() {
  if (tl_counting) ++tl_count;
}
}  // namespace

#include "tests/common/allocators.inc"

namespace augtask::testing {
MallocCounter::MallocCounter() {
  tl_count = 0;
  tl_counting = true;
}
MallocCounter::~MallocCounter() { tl_counting = false; }
int64_t MallocCounter::count() const { return tl_count; }
}  // namespace augtask::testing
