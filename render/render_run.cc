#include "render/render_run.h"

#include <sched.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "config/scenario.h"
#include "render/frame_clock.h"
#include "render/frame_output.h"
#include "render/log_scan.h"
#include "render/offline_plan.h"
#include "render/parallel_render.h"
#include "render/render_messages.h"
#include "render/scene_renderer.h"
#include "transport/event_log.h"
#include "transport/lcm_bus.h"
#include "transport/stop_signal.h"
#include "config/process_flags.h"

namespace augtask {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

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

// Everything both sources share: scenario, output, clock, counters; live renders through
// `renderer`, offline collects `plan` (rendered afterwards by worker processes, RenderPlan).
struct RenderJob {
  RenderJob(const RenderOptions& options, const Scenario& s, bool offline)
      : scenario(s),
        num_joints(static_cast<int>(s.initial_q.size())),
        renderer(offline ? nullptr
                         : std::make_unique<SceneRenderer>(s, options.width, options.height,
                                                           options.msaa)),
        output(options.out_dir.empty() ? (fs::path("out") / s.name).string() : options.out_dir,
               options.width, options.height, options.fps, options.video),
        clock(options.fps),
        progress(options.quiet),
        render_delay_ms(options.render_delay_ms),
        singular_finder(s.solver.schedule.epsilon) {
    plan.epsilon = s.solver.schedule.epsilon;
  }

  // Live: renders one frame of `state` with the newest status and writes it. Offline: plans it.
  void RenderFrame(const StateSample& state) {
    if (!renderer) {
      PlanFrame(state);
      return;
    }
    renderer->Render(MakeFrameInput(state, status), &rgb);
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
    if (renderer) {
      renderer->ObserveState(summary.t_last, state.q);
    } else {
      plan.observed.push_back({summary.t_last, state.q});
      last_state = state;
    }
  }

  void OnStatus(const void* data, int size) {
    if (DecodeStatus(data, size, &status)) {
      ++summary.statuses_seen;
      if (!renderer) PlanStatus();
    } else {
      ++summary.statuses_rejected;
    }
  }

  // Offline: frame k shows this state and, once it arrives, the status of this very tick.
  void PlanFrame(const StateSample& state) {
    PlannedFrame frame;
    frame.input = MakeFrameInput(state, status);
    frame.observed = static_cast<long>(plan.observed.size());
    frame.status_utime = status.valid ? status.utime_sim : -1;
    plan.frames.push_back(std::move(frame));
    planned_utime.push_back(state.utime_sim);
  }

  // Offline: a status updates the frames showing its tick, and may be the singular moment.
  void PlanStatus() {
    for (size_t k = plan.frames.size(); k-- > 0 && planned_utime[k] >= status.utime_sim;) {
      if (planned_utime[k] != status.utime_sim) continue;
      PlannedFrame& frame = plan.frames[k];
      frame.input = MakeFrameInput({planned_utime[k], frame.input.q}, status);
      frame.status_utime = status.utime_sim;
    }
    if (status.utime_sim == last_state.utime_sim && summary.states_seen > 0 &&
        singular_finder.Feed(status.sigma_hat)) {
      plan.has_singular = true;
      plan.singular.input = MakeFrameInput(last_state, status);
      plan.singular.observed = static_cast<long>(plan.observed.size());
      plan.singular.status_utime = status.utime_sim;
    }
  }

  const Scenario& scenario;
  int num_joints;
  std::unique_ptr<SceneRenderer> renderer;  // live only
  FrameOutput output;
  FrameClock clock;
  Progress progress;
  int render_delay_ms;
  StatusSample status;
  RenderSummary summary;
  std::vector<unsigned char> rgb;
  OfflinePlan plan;                    // offline only
  std::vector<int64_t> planned_utime;  // offline: state time of each planned frame
  StateSample last_state;              // offline: the newest state seen
  SingularMomentFinder singular_finder;
};

// --- offline --------------------------------------------------------------------------------

void RenderOffline(const std::string& path, const std::string& state_channel,
                   const std::string& status_channel, const LogScan& scan, RenderJob* job) {
  const int n = job->num_joints;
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

// Renders the plan RenderOffline collected with worker processes, and writes the frames
// table (<out>/frames.csv) and the singular-moment still (<out>/singular_moment.png).
void RenderPlannedFrames(const RenderOptions& options, RenderJob* job) {
  ParallelRenderSpec spec;
  spec.width = options.width;
  spec.height = options.height;
  spec.msaa = options.msaa;
  spec.workers = options.workers;
  spec.render_delay_ms = options.render_delay_ms;
  const std::string singular = job->output.TempSidePath("singular_moment.png");
  WriteFramesCsv(job->plan, job->output.TempSidePath("frames.csv"));
  const auto started = Clock::now();
  Progress* progress = &job->progress;
  const RenderSummary* summary = &job->summary;
  const bool quiet = options.quiet;
  RenderPlan(job->scenario, job->plan, spec, singular, &job->output, [&](long done, long total) {
    if (done < total) {
      progress->Print("augtask-render: frame %ld / %ld (t = %.2f s)\n", done, total,
                      summary->t_last);
    } else if (!quiet) {
      const double wall = Seconds(Clock::now() - started);
      std::fprintf(stderr, "augtask-render: frame %ld / %ld in %.2f s (%.1f fps, %d workers)\n",
                   done, total, wall, wall > 0 ? done / wall : 0.0,
                   ResolveWorkers(options.workers, total));
    }
  });
}

// --- live -----------------------------------------------------------------------------------

// Collects what arrives between two drains: every valid state (for the trail) and the statuses.
class LiveInbox {
 public:
  LiveInbox(int num_joints, RenderJob* job) : num_joints_(num_joints), job_(job) {
    states_.reserve(4096);
  }
  // LCM C callbacks (LcmBus: the C API, which hands over the bytes without a copy).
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

void RenderLive(const std::string& url, const std::string& state_channel,
                const std::string& status_channel, const RenderOptions& options, RenderJob* job) {
  // A large socket buffer: a frame can take longer than the default buffer lasts at 1 kHz
  // (the kernel drops the newest datagrams when it is full, and we want the newest).
  LcmBus bus(url, kRenderReceiveBufferBytes);
  LiveInbox inbox(job->num_joints, job);
  bus.Subscribe(state_channel, &LiveInbox::OnState, &inbox);
  bus.Subscribe(status_channel, &LiveInbox::OnStatus, &inbox);

  InstallStopHandlers();
  const double until = options.until >= 0 ? options.until : job->scenario.duration;
  const auto until_utime = static_cast<int64_t>(1e6 * (until - 0.5 * job->scenario.timing.period));
  const auto started = Clock::now();
  auto last_state_wall = started;
  bool clock_started = false;
  if (!options.quiet) {
    std::fprintf(stderr, "augtask-render: listening on %s channel %s (until t = %.3f s)\n",
                 url.c_str(), state_channel.c_str(), until);
  }

  while (!StopRequested()) {
    // Wait for traffic (bounded), then drain the queue without blocking.
    if (bus.WaitAndDrain(50)) {
      while (bus.Drain() == kMaxMessagesPerDrain) {
      }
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
    // At most fps frames per second of wall time too (a lockstep run is faster than real
    // time): a slot that would exceed the budget is dropped, not rendered.
    const double budget = options.fps * Seconds(Clock::now() - started) + 2.0;
    if (due > 0 && static_cast<double>(job->output.frames_written()) >= budget) {
      job->summary.frames_dropped += due;
    } else if (due > 0) {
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
  RestoreDefaultStopHandlers();
  if (job->summary.states_seen == 0) {
    throw std::runtime_error("stopped before any joint_state_t arrived on '" + state_channel +
                             "' at '" + url + "'");
  }
  job->summary.frame_slots =
      job->clock.CountSlots(static_cast<int64_t>(std::llround(1e6 * job->summary.t_first)),
                            static_cast<int64_t>(std::llround(1e6 * job->summary.t_last)));
}

// Live: SCHED_IDLE for this thread and every thread made after it (llvmpipe's rasterizers,
// made with the GL context), so that the renderer only gets CPU time nothing else wants: the
// loop's processes and their LCM threads (SCHED_OTHER) always go first, and the renderer drops
// frames instead. Not fatal if refused (a warning).
void EnterIdleScheduling(bool quiet) {
  sched_param param{};
  param.sched_priority = 0;
  if (sched_setscheduler(0, SCHED_IDLE, &param) != 0) {
    std::fprintf(stderr,
                 "augtask-render: warning: SCHED_IDLE refused (%s): rendering competes "
                 "with the loop\n",
                 std::strerror(errno));
  } else if (!quiet) {
    std::fprintf(stderr, "augtask-render: live rendering at SCHED_IDLE (only idle CPU time)\n");
  }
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
  // driver drake_iiwa: the arm's states are IIWA_STATUS (docs/real-arm.md).
  const std::string state_channel =
      scenario.driver == DriverKind::kDrakeIiwa ? "IIWA_STATUS" : prefix + "state";
  const std::string status_channel = prefix + "controller_status";

  // A dying ffmpeg must show as a write error, not kill us.
  augtask::IgnoreSigpipe();
  // Check the whole log before creating any output.
  LogScan scan;
  if (!options.log_path.empty()) {
    scan = ScanLog(options.log_path, state_channel, static_cast<int>(scenario.initial_q.size()),
                   options.fps);
  }
  const bool offline = !options.log_path.empty();
  if (offline) SceneRenderer::CheckModel(scenario);  // before any output, without GL
  if (!offline && options.live_idle) EnterIdleScheduling(options.quiet);
  RenderJob job(options, scenario, offline);
  try {
    if (offline) {
      RenderOffline(options.log_path, state_channel, status_channel, scan, &job);
      RenderPlannedFrames(options, &job);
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
