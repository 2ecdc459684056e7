// Heap-allocation trace of a whole process, loaded with LD_PRELOAD (the allocation proof of the
// plant and controller processes; see tests/processes/rt_alloc_test.sh). It replaces the C
// allocators, counts each call of the main thread (the 1 kHz loop of both binaries) and of all
// other threads per 100 ms since the process started, and at exit writes the counts to the file
// named by AUGTASK_ALLOC_TRACE as CSV lines "t_ms,main,other". It allocates nothing itself.
#include <fcntl.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace {

constexpr int kBuckets = 3000;  // 100 ms each: five minutes
constexpr int64_t kBucketNs = 100000000;
std::atomic<int64_t> g_main[kBuckets];
std::atomic<int64_t> g_other[kBuckets];
int64_t g_start_ns = 0;
pid_t g_pid = 0;
__thread int tl_is_main __attribute__((tls_model("initial-exec"))) = -1;

int64_t NowNs() {
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<int64_t>(t.tv_sec) * 1000000000 + t.tv_nsec;
}

void CountAllocation() {
  if (g_pid == 0) return;  // before the constructor ran
  if (tl_is_main < 0) tl_is_main = static_cast<pid_t>(syscall(SYS_gettid)) == g_pid ? 1 : 0;
  int64_t b = (NowNs() - g_start_ns) / kBucketNs;
  if (b < 0) b = 0;
  if (b >= kBuckets) b = kBuckets - 1;
  (tl_is_main ? g_main : g_other)[b].fetch_add(1, std::memory_order_relaxed);
}

__attribute__((constructor)) void Start() {
  g_start_ns = NowNs();
  g_pid = getpid();
}

__attribute__((destructor)) void Write() {
  const char* path = std::getenv("AUGTASK_ALLOC_TRACE");
  if (!path) return;
  const int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return;
  // Every bucket of the process's lifetime (nothing is counted after now).
  const int64_t end_bucket = (NowNs() - g_start_ns) / kBucketNs;
  char line[96];
  int n = std::snprintf(line, sizeof line, "t_ms,main,other\n");
  if (write(fd, line, n) != n) return;
  for (int b = 0; b <= end_bucket && b < kBuckets; ++b) {
    n = std::snprintf(line, sizeof line, "%lld,%lld,%lld\n", static_cast<long long>(b) * 100,
                      static_cast<long long>(g_main[b].load()),
                      static_cast<long long>(g_other[b].load()));
    if (write(fd, line, n) != n) break;
  }
  close(fd);
}

}  // namespace

#include "tests/common/allocators.inc"
