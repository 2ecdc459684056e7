#include "render/parallel_render.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <thread>
#include <vector>

#include "render/png_writer.h"
#include "render/scene_renderer.h"

namespace augtask {
namespace {

// What a worker shares with the parent (one page of MAP_SHARED memory each).
struct WorkerShared {
  std::atomic<long> frames_done;
  char error[1024];
};

// One picture a worker renders: a frame (index >= 0) or the singular still (index -1).
struct WorkItem {
  const PlannedFrame* frame;
  long index;
};

// Writes all of `bytes` to a pipe; false on error (EPIPE when the reader is gone).
bool WriteAll(int fd, const unsigned char* data, size_t bytes) {
  while (bytes > 0) {
    const ssize_t n = ::write(fd, data, bytes);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    bytes -= static_cast<size_t>(n);
  }
  return true;
}

// Reads exactly `bytes` from a pipe; false on end of file or error.
bool ReadAll(int fd, unsigned char* data, size_t bytes) {
  while (bytes > 0) {
    const ssize_t n = ::read(fd, data, bytes);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    bytes -= static_cast<size_t>(n);
  }
  return true;
}

// Worker w of n: renders items w, w+n, ... (plus the still for worker 0) and exits.
[[noreturn]] void RunWorker(int w, int n, const Scenario& scenario, const OfflinePlan& plan,
                            const ParallelRenderSpec& spec, const std::string& singular_path,
                            const FrameOutput& output, int video_fd, WorkerShared* shared) {
  int code = 0;
  try {
    std::vector<WorkItem> items;
    for (long k = w; k < static_cast<long>(plan.frames.size()); k += n) {
      items.push_back({&plan.frames[static_cast<size_t>(k)], k});
    }
    if (w == 0 && plan.has_singular && !singular_path.empty()) {
      // In trail order: the trail only moves forward.
      const auto at = std::find_if(items.begin(), items.end(), [&](const WorkItem& item) {
        return item.frame->observed > plan.singular.observed;
      });
      items.insert(at, {&plan.singular, -1});
    }
    SceneRenderer renderer(scenario, spec.width, spec.height, spec.msaa);
    const size_t frame_bytes = static_cast<size_t>(spec.width) * spec.height * 3;
    std::vector<unsigned char> buffers[2];
    std::thread encoder;
    std::exception_ptr encoder_error;
    long next_observed = 0;
    for (size_t i = 0; i < items.size(); ++i) {
      const WorkItem& item = items[i];
      while (next_observed < item.frame->observed) {
        const ObservedState& s = plan.observed[static_cast<size_t>(next_observed++)];
        renderer.ObserveState(s.t, s.q);
      }
      std::vector<unsigned char>& rgb = buffers[i % 2];
      renderer.Render(item.frame->input, &rgb);
      // The previous picture's PNG must be done before its buffer is rendered into again, and
      // the video frames must leave in order.
      if (encoder.joinable()) encoder.join();
      if (encoder_error) std::rethrow_exception(encoder_error);
      const std::string path = item.index >= 0 ? output.TempFramePath(item.index) : singular_path;
      const bool to_video = item.index >= 0 && video_fd >= 0;
      encoder = std::thread([&, path, to_video, data = rgb.data()] {
        try {
          WritePng(path, data, spec.width, spec.height, 1);
          if (to_video && !WriteAll(video_fd, data, frame_bytes)) {
            throw std::runtime_error("the parent stopped reading video frames");
          }
          shared->frames_done.fetch_add(1);
        } catch (...) {
          encoder_error = std::current_exception();
        }
      });
      if (spec.render_delay_ms > 0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(spec.render_delay_ms));
      }
    }
    if (encoder.joinable()) encoder.join();
    if (encoder_error) std::rethrow_exception(encoder_error);
  } catch (const std::exception& e) {
    std::snprintf(shared->error, sizeof(shared->error), "%s", e.what());
    code = 1;
  }
  if (video_fd >= 0) ::close(video_fd);
  _exit(code);
}

}  // namespace

int ResolveWorkers(int requested, long frames) {
  int n = requested;
  if (n <= 0) {
    const unsigned cpus = std::thread::hardware_concurrency();
    n = static_cast<int>(std::min(16u, std::max(1u, cpus)));
  }
  return static_cast<int>(std::max(1L, std::min<long>(n, std::max(1L, frames))));
}

void RenderPlan(const Scenario& scenario, const OfflinePlan& plan, const ParallelRenderSpec& spec,
                const std::string& singular_path, FrameOutput* output,
                const std::function<void(long, long)>& progress) {
  const long total = static_cast<long>(plan.frames.size());
  const int n = ResolveWorkers(spec.workers, total);
  const bool video = !output->video_path().empty();
  const size_t page = static_cast<size_t>(sysconf(_SC_PAGESIZE));
  const size_t slot = (sizeof(WorkerShared) + page - 1) / page * page;
  void* memory = mmap(nullptr, slot * n, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (memory == MAP_FAILED) throw std::runtime_error("render workers: mmap failed");
  auto shared = [&](int w) {
    return reinterpret_cast<WorkerShared*>(static_cast<char*>(memory) + slot * w);
  };
  std::vector<int> read_fds(n, -1);
  std::vector<pid_t> pids;
  // Stops and reaps every worker still running (by pid), frees what the parent holds.
  auto finish = [&](bool kill_all) {
    for (pid_t pid : pids) {
      if (kill_all) ::kill(pid, SIGTERM);
    }
    std::string errors;
    for (size_t w = 0; w < pids.size(); ++w) {
      int status = 0;
      while (::waitpid(pids[w], &status, 0) < 0 && errno == EINTR) {
      }
      const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
      if (!ok && shared(static_cast<int>(w))->error[0] != '\0') {
        errors += (errors.empty() ? "" : "; ") + std::string(shared(static_cast<int>(w))->error);
      } else if (!ok && !kill_all) {
        errors += (errors.empty() ? "" : "; ") + std::string("render worker ") + std::to_string(w) +
                  " ended abnormally (status " + std::to_string(status) + ")";
      }
    }
    for (int fd : read_fds) {
      if (fd >= 0) ::close(fd);
    }
    munmap(memory, slot * n);
    return errors;
  };

  for (int w = 0; w < n; ++w) {
    new (shared(w)) WorkerShared();
    shared(w)->frames_done.store(0);
    shared(w)->error[0] = '\0';
  }
  std::vector<int> write_fds(n, -1);
  if (video) {
    for (int w = 0; w < n; ++w) {
      int fds[2];
      if (::pipe2(fds, O_CLOEXEC) != 0) {
        finish(true);
        throw std::runtime_error("render workers: pipe failed");
      }
      read_fds[w] = fds[0];
      write_fds[w] = fds[1];
      // One whole frame in flight per worker where the system allows it.
      ::fcntl(fds[1], F_SETPIPE_SZ, 1 << 20);
    }
  }
  std::fflush(nullptr);  // no buffered output duplicated into the workers
  for (int w = 0; w < n; ++w) {
    const pid_t pid = ::fork();
    if (pid < 0) {
      for (int fd : write_fds) {
        if (fd >= 0) ::close(fd);
      }
      finish(true);
      throw std::runtime_error("render workers: fork failed: " + std::string(std::strerror(errno)));
    }
    if (pid == 0) {
      for (int v = 0; v < n; ++v) {
        if (read_fds[v] >= 0) ::close(read_fds[v]);
        if (v != w && write_fds[v] >= 0) ::close(write_fds[v]);
      }
      RunWorker(w, n, scenario, plan, spec, singular_path, *output, write_fds[w], shared(w));
    }
    pids.push_back(pid);
  }
  for (int fd : write_fds) {
    if (fd >= 0) ::close(fd);
  }

  bool failed = false;
  try {
    if (video) {
      // Frames into ffmpeg in order, while the workers render the next ones.
      std::vector<unsigned char> frame(static_cast<size_t>(spec.width) * spec.height * 3);
      for (long k = 0; k < total && !failed; ++k) {
        if (!ReadAll(read_fds[static_cast<size_t>(k % n)], frame.data(), frame.size())) {
          failed = true;
          break;
        }
        output->WriteVideoFrame(frame.data());
        if (k + 1 < total) progress(k + 1, total);
      }
    } else {
      // Wait for the workers (without reaping them: finish() does), reporting progress.
      for (;;) {
        long done = 0;
        for (int w = 0; w < n; ++w) {
          done += shared(w)->frames_done.load();
          failed = failed || shared(w)->error[0] != '\0';
        }
        bool all_exited = true;
        for (pid_t pid : pids) {
          siginfo_t info{};
          const int rc =
              ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT);
          if (rc == 0 && info.si_pid == 0) all_exited = false;
        }
        if (failed || all_exited) break;
        progress(std::min(done, total), total);
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    }
  } catch (const std::exception&) {
    finish(true);  // ffmpeg failed: stop the workers, the caller reports
    throw;
  }
  const std::string errors = finish(failed);
  if (!errors.empty()) throw std::runtime_error(errors);
  if (failed) throw std::runtime_error("a render worker stopped before the last frame");
  output->AddWrittenFrames(total);
  progress(total, total);
}

}  // namespace augtask
