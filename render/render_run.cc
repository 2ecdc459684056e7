#include "render/render_run.h"

#include <lcm/lcm.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "common/event_log.h"
#include "common/scenario.h"
#include "render/frame_clock.h"
#include "render/frame_output.h"
#include "render/log_scan.h"
#include "render/render_messages.h"
#include "render/scene_renderer.h"

namespace augtask {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_stop_requested = 0;
void RequestStop(int) { g_stop_requested = 1; }

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// Progress lines, at most two per second.
class Progress {
 public:
  explicit Progress(bool quiet) : quiet_(quiet), last_(Clock::now()) {}
  template <typename... Args>
  void Print(const char* format, Args... args) {
    if (quiet_ || Clock::now() - last_ < std::chrono::milliseconds(500)) return;
    last_ = Clock::now();
    std::fprintf(stderr, format, args...);
  }

 private:
  bool quiet_;
  Clock::time_point last_;
};

// Everything both sources share: scenario, renderer, output, clock, counters.
struct RenderJob {
  RenderJob(const RenderOptions& options, const Scenario& s)
      : scenario(s),
        renderer(s, options.width, options.height, options.msaa),
        output(options.out_dir.empty() ? (fs::path("out") / s.name).string() : options.out_dir,
               options.width, options.height, options.fps, options.video),
        clock(options.fps),
        progress(options.quiet),
        render_delay_ms(options.render_delay_ms) {}

  // Renders one frame of `state` with the newest status and writes it.
  void RenderFrame(const StateSample& state) {
    renderer.Render(MakeFrameInput(state, status), &rgb);
    output.Write(rgb);
    if (render_delay_ms > 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(render_delay_ms));
    }
  }

  // Counts a valid state in and remembers the time span.
  void NoteState(const StateSample& state) {
    if (summary.states_seen == 0) summary.t_first = 1e-6 * static_cast<double>(state.utime_sim);
    summary.t_last = 1e-6 * static_cast<double>(state.utime_sim);
    ++summary.states_seen;
    renderer.ObserveState(summary.t_last, state.q);
  }

  void OnStatus(const void* data, int size) {
    if (DecodeStatus(data, size, &status)) {
      ++summary.statuses_seen;
    } else {
      ++summary.statuses_rejected;
    }
  }

  const Scenario& scenario;
  SceneRenderer renderer;
  FrameOutput output;
  FrameClock clock;
  Progress progress;
  int render_delay_ms;
  StatusSample status;
  RenderSummary summary;
  std::vector<unsigned char> rgb;
};

// --- offline --------------------------------------------------------------------------------

void RenderOffline(const std::string& path, const std::string& state_channel,
                   const std::string& status_channel, const LogScan& scan, RenderJob* job) {
  const int n = job->renderer.num_joints();
  const long total = static_cast<long>(scan.slots);
  job->summary.frame_slots = total;

  // ScanLog read and checked the whole log; read it again the same way.
  EventLogReader log(path);
  LogEvent event;
  StateSample previous;
  StateSample current;
  bool have_previous = false;
  while (log.Next(&event)) {
    const int size = static_cast<int>(event.data.size());
    if (event.channel == status_channel) {
      job->OnStatus(event.data.data(), size);
      continue;
    }
    if (event.channel != state_channel) continue;
    // Every valid, newer state goes into the trail and advances the frame clock.
    if (!DecodeState(event.data.data(), size, n, &current) ||
        (have_previous && current.utime_sim <= previous.utime_sim)) {
      ++job->summary.states_rejected;
      continue;
    }
    // The frame cap was checked on the scan: a log that grew since must not bypass it.
    if (current.utime_sim > scan.last_utime) {
      log.Fail(event, "the log changed after it was checked (a state past the last one scanned)");
    }
    job->NoteState(current);
    const FrameClock::Slots slots = job->clock.Advance(current.utime_sim);
    // Each due slot shows the latest state at or before its time.
    for (int64_t k = slots.first; k <= slots.last; ++k) {
      const bool exact = job->clock.SlotTime(k) == current.utime_sim;
      job->RenderFrame(exact || !have_previous ? current : previous);
      job->progress.Print("augtask-render: frame %ld / %ld (t = %.2f s)\n",
                          job->output.frames_written(), total, job->summary.t_last);
    }
    std::swap(previous, current);
    have_previous = true;
  }
}

// --- live -----------------------------------------------------------------------------------

// Collects what arrives between two drains: every valid state (for the trail) and the statuses.
class LiveInbox {
 public:
  LiveInbox(int num_joints, RenderJob* job) : num_joints_(num_joints), job_(job) {
    states_.reserve(4096);
  }
  // LCM C callbacks (the C API: its C++ wrapper trips UBSan's vptr check in LCM 1.3.1).
  static void OnState(const lcm_recv_buf_t* buffer, const char*, void* user) {
    auto* self = static_cast<LiveInbox*>(user);
    StateSample sample;
    const int64_t newest =
        self->states_.empty() ? self->last_utime_ : self->states_.back().utime_sim;
    if (DecodeState(buffer->data, static_cast<int>(buffer->data_size), self->num_joints_,
                    &sample) &&
        sample.utime_sim > newest) {
      self->states_.push_back(std::move(sample));
    } else {
      ++self->job_->summary.states_rejected;
    }
  }
  static void OnStatus(const lcm_recv_buf_t* buffer, const char*, void* user) {
    auto* self = static_cast<LiveInbox*>(user);
    self->job_->OnStatus(buffer->data, static_cast<int>(buffer->data_size));
  }
  std::vector<StateSample>& states() { return states_; }
  void Clear() {
    if (!states_.empty()) last_utime_ = states_.back().utime_sim;
    states_.clear();
  }

 private:
  int num_joints_;
  RenderJob* job_;
  std::vector<StateSample> states_;
  int64_t last_utime_ = -1;
};

// Owns an lcm_t.
struct LcmHandle {
  explicit LcmHandle(const std::string& url) : lcm(lcm_create(url.c_str())) {
    if (lcm == nullptr) throw std::runtime_error("LCM: cannot open URL '" + url + "'");
  }
  ~LcmHandle() { lcm_destroy(lcm); }
  LcmHandle(const LcmHandle&) = delete;
  LcmHandle& operator=(const LcmHandle&) = delete;
  lcm_t* lcm;
};

void RenderLive(const std::string& url, const std::string& state_channel,
                const std::string& status_channel, const RenderOptions& options, RenderJob* job) {
  LcmHandle lcm(url);
  LiveInbox inbox(job->renderer.num_joints(), job);
  lcm_subscription_t* state_sub =
      lcm_subscribe(lcm.lcm, state_channel.c_str(), &LiveInbox::OnState, &inbox);
  lcm_subscription_t* status_sub =
      lcm_subscribe(lcm.lcm, status_channel.c_str(), &LiveInbox::OnStatus, &inbox);
  if (state_sub == nullptr || status_sub == nullptr) {
    throw std::runtime_error("LCM: cannot subscribe to '" + state_channel + "' at '" + url + "'");
  }
  // Large queues: LCM drops the newest messages when a queue is full, and we want the newest.
  lcm_subscription_set_queue_capacity(state_sub, 5000);
  lcm_subscription_set_queue_capacity(status_sub, 5000);

  g_stop_requested = 0;
  std::signal(SIGINT, RequestStop);
  std::signal(SIGTERM, RequestStop);
  const double until = options.until >= 0 ? options.until : job->scenario.duration;
  const auto until_utime = static_cast<int64_t>(1e6 * (until - 0.5 * job->scenario.solver.period));
  const auto started = Clock::now();
  auto last_state_wall = started;
  bool clock_started = false;
  if (!options.quiet) {
    std::fprintf(stderr, "augtask-render: listening on %s channel %s (until t = %.3f s)\n",
                 url.c_str(), state_channel.c_str(), until);
  }

  while (!g_stop_requested) {
    // Wait for traffic (bounded), then drain the queue without blocking.
    if (lcm_handle_timeout(lcm.lcm, 50) < 0) {
      throw std::runtime_error("LCM: receive failed on '" + url + "'");
    }
    while (lcm_handle_timeout(lcm.lcm, 0) > 0) {
    }
    if (inbox.states().empty()) {
      const double idle = Seconds(Clock::now() - last_state_wall);
      if (job->summary.states_seen == 0 && idle > options.wait_timeout) {
        throw std::runtime_error("no joint_state_t on channel '" + state_channel + "' at '" + url +
                                 "' within " + std::to_string(options.wait_timeout) + " s");
      }
      if (job->summary.states_seen > 0 && idle > options.idle_timeout) break;
      continue;
    }
    last_state_wall = Clock::now();
    for (const StateSample& s : inbox.states()) job->NoteState(s);
    const StateSample& newest = inbox.states().back();
    // Start the clock at the oldest state of the first batch (the slot count of the summary
    // starts there too), then render only the newest due slot; older due slots are dropped and
    // counted, so that written + dropped = slots.
    int64_t due = 0;
    if (!clock_started) {
      due += job->clock.Advance(inbox.states().front().utime_sim).count();
      clock_started = true;
    }
    due += job->clock.Advance(newest.utime_sim).count();
    if (due > 0) {
      job->summary.frames_dropped += due - 1;
      job->RenderFrame(newest);
      job->progress.Print("augtask-render: t = %.2f s, frames written %ld, dropped %ld\n",
                          job->summary.t_last, job->output.frames_written(),
                          job->summary.frames_dropped);
    }
    const bool done = newest.utime_sim >= until_utime;
    inbox.Clear();
    if (done) break;
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (job->summary.states_seen == 0) {
    throw std::runtime_error("stopped before any joint_state_t arrived on '" + state_channel +
                             "' at '" + url + "'");
  }
  job->summary.frame_slots =
      job->clock.CountSlots(static_cast<int64_t>(std::llround(1e6 * job->summary.t_first)),
                            static_cast<int64_t>(std::llround(1e6 * job->summary.t_last)));
}

}  // namespace

RenderSummary RunRender(const RenderOptions& options) {
  if (options.width <= 0 || options.height <= 0) {
    throw std::runtime_error("--width and --height must be positive");
  }
  if (options.fps <= 0 || options.fps > 1000) throw std::runtime_error("--fps must be 1..1000");
  const Scenario scenario = LoadScenario(options.scenario_path);
  const std::string prefix =
      options.channel_prefix_set ? options.channel_prefix : scenario.channel_prefix;
  const std::string state_channel = prefix + "state";
  const std::string status_channel = prefix + "controller_status";

  // A dying ffmpeg must show as a write error, not kill us.
  std::signal(SIGPIPE, SIG_IGN);
  // Check the whole log before creating any output.
  LogScan scan;
  if (!options.log_path.empty()) {
    scan = ScanLog(options.log_path, state_channel, static_cast<int>(scenario.initial_q.size()),
                   options.fps);
  }
  RenderJob job(options, scenario);
  try {
    if (!options.log_path.empty()) {
      RenderOffline(options.log_path, state_channel, status_channel, scan, &job);
    } else {
      RenderLive(options.lcm_url.empty() ? scenario.lcm_url : options.lcm_url, state_channel,
                 status_channel, options, &job);
    }
    job.output.Commit();
  } catch (const std::exception& e) {
    const long partial = job.output.frames_written();
    job.output.Abort();
    throw std::runtime_error(
        std::string(e.what()) +
        (partial > 0 ? " (" + std::to_string(partial) + " partial frames deleted, nothing written)"
                     : std::string(" (nothing written)")));
  }
  RenderSummary summary = job.summary;
  summary.frames_written = job.output.frames_written();
  summary.frames_dir = job.output.frames_dir();
  summary.video_path = job.output.video_path();
  summary.video_encoder = job.output.video_encoder();
  return summary;
}

std::string FormatSummary(const RenderSummary& s) {
  char line[1024];
  std::snprintf(line, sizeof(line),
                "frames written %ld, dropped %ld, slots %ld (sim %.3f..%.3f s); states %ld "
                "(rejected %ld), statuses %ld (rejected %ld); frames %s; video %s%s%s%s",
                s.frames_written, s.frames_dropped, s.frame_slots, s.t_first, s.t_last,
                s.states_seen, s.states_rejected, s.statuses_seen, s.statuses_rejected,
                s.frames_dir.c_str(), s.video_path.empty() ? "none" : s.video_path.c_str(),
                s.video_path.empty() ? "" : " (", s.video_encoder.c_str(),
                s.video_path.empty() ? "" : ")");
  return line;
}

}  // namespace augtask
