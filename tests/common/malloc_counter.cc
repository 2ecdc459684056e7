#include "tests/common/malloc_counter.h"

#include <cstddef>

// glibc's real allocators, which the interposers below forward to.
extern "C" {
void* __libc_malloc(size_t size);
void* __libc_calloc(size_t n, size_t size);
void* __libc_realloc(void* ptr, size_t size);
void* __libc_memalign(size_t alignment, size_t size);
}

namespace {
thread_local bool tl_counting = false;
thread_local int64_t tl_count = 0;
inline void Count() {
  if (tl_counting) ++tl_count;
}
}  // namespace

extern "C" {
void* malloc(size_t size) {
  Count();
  return __libc_malloc(size);
}
void* calloc(size_t n, size_t size) {
  Count();
  return __libc_calloc(n, size);
}
void* realloc(void* ptr, size_t size) {
  Count();
  return __libc_realloc(ptr, size);
}
void* memalign(size_t alignment, size_t size) {
  Count();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(size_t alignment, size_t size) {
  Count();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, size_t alignment, size_t size) {
  Count();
  void* p = __libc_memalign(alignment, size);
  if (!p) return 12;  // ENOMEM
  *out = p;
  return 0;
}
}

namespace augtask::testing {
MallocCounter::MallocCounter() {
  tl_count = 0;
  tl_counting = true;
}
MallocCounter::~MallocCounter() { tl_counting = false; }
int64_t MallocCounter::count() const { return tl_count; }
}  // namespace augtask::testing
