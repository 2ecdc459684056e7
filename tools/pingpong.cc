#include "tools/pingpong.h"

#include <algorithm>
#include <cinttypes>
#include <climits>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <stdexcept>

#include "core/output_file.h"
#include "transport/deadline_book.h"
#include "transport/json_line.h"
#include "transport/lcm_bus.h"
#include "transport/loop_publisher.h"
#include "transport/message_auth.h"
#include "transport/messages.h"
#include "transport/stop_signal.h"
#include "transport/timing_stats.h"

namespace augtask {
namespace {

int32_t Ns32(int64_t ns) { return static_cast<int32_t>(std::min<int64_t>(ns, INT32_MAX)); }


// The plant's loop without MuJoCo (plant_process.cc, plant_node.cc).
class Ping {
 public:
  explicit Ping(const PingPongOptions& o)
      : o_(o),
        channels_(o.channel_prefix),
        bus_(o.lcm_url),
        publisher_(bus_),
        book_(kPingPongPeriodNs, &c_) {
    std::random_device rd;
    session_id_ = ((static_cast<int64_t>(rd()) << 31) ^ static_cast<int64_t>(rd())) | 1;
    state_.session_id = session_id_;
    state_.num_joints = kPingPongJoints;
    for (int i = 0; i < kPingPongJoints; ++i) state_.position[i] = 0.1 * i;
    bus_.Subscribe(channels_.command, &Ping::OnCommandThunk, this);
  }

  int Run(const RtReport& rt) {
    rt_ = rt;
    if (!o_.quiet) {
      std::printf("augtask-pingpong: ping: real-time set-up: %s; %s\n", rt.Summary().c_str(),
                  bus_.receive_summary().c_str());
      std::printf("augtask-pingpong: ping: %d joints, 1 kHz, %.3g s, LCM %s, channels %s*\n",
                  kPingPongJoints, o_.duration, o_.lcm_url.c_str(), o_.channel_prefix.c_str());
      std::fflush(stdout);
    }
    const int64_t last_seq = std::llround(o_.duration * 1e9 / kPingPongPeriodNs);
    int64_t next_ns = MonotonicNs();
    int64_t last_wake_ns = next_ns;
    while (!StopRequested()) {
      // Publish state k, then handle commands until the deadline (the plant's realtime loop).
      PublishState();
      if (seq_ >= last_seq) break;
      next_ns += kPingPongPeriodNs;
      bus_.DrainUntil(next_ns);
      const int64_t wake = MonotonicNs();
      next_ns += book_.NoteWakeUp(next_ns, wake, last_wake_ns) * kPingPongPeriodNs;
      last_wake_ns = wake;
      // The plant's Step() without the simulation: count the tick.
      book_.NoteTick(!engaged_   ? DeadlineBook::Tick::kHolding
                     : answered_ ? DeadlineBook::Tick::kOnTime
                                 : DeadlineBook::Tick::kMiss);
      answered_ = false;
      ++seq_;
      // --work-us: stand in for the plant's step, between the deadline and the next publish.
      if (o_.work_us > 0) {
        const int64_t until_ns = MonotonicNs() + o_.work_us * int64_t{1000};
        while (MonotonicNs() < until_ns) {
        }
      }
    }
    const int code = StopRequested() && seq_ < last_seq ? 128 + StopSignal() : 0;
    const std::string text = SummaryJson(code);
    if (!o_.quiet) std::printf("augtask-pingpong: ping: summary %s\n", text.c_str());
    bool written = o_.summary_json.empty() ||
                   WriteWholeFileOrSay("augtask-pingpong", o_.summary_json, text + "\n");
    if (!o_.histograms_csv.empty()) {
      written &= WriteWholeFileOrSay(
          "augtask-pingpong", o_.histograms_csv,
          HistogramsCsv({{"period", &book_.period()}, {"wakeup", &book_.wakeup()},
                         {"rtt", &book_.rtt()}}));
    }
    return code == 0 && !written ? 1 : code;
  }

 private:
  static void OnCommandThunk(const lcm_recv_buf_t* rbuf, const char*, void* user) {
    static_cast<Ping*>(user)->HandleCommand(rbuf->data, rbuf->data_size);
  }

  void PublishState() noexcept {
    state_.seq = seq_;
    state_.utime_sim = seq_ * kPingPongPeriodNs / 1000;
    publish_ns_ = MonotonicNs();
    state_.utime_wall = publish_ns_ / 1000;
    publisher_.Signed(channels_.state, state_);  // no key: unsigned, as the pair's default
  }

  // The plant's HandleCommand without the limits and the grant: decode, this run's session,
  // then answered when it answers the current state, late when an older one.
  void HandleCommand(const void* data, uint32_t size) noexcept {
    const int64_t now = MonotonicNs();
    if (Decode(data, size, &incoming_) != Reject::kNone || incoming_.session_id != session_id_ ||
        incoming_.num_joints != kPingPongJoints || incoming_.seq_answered > seq_) {
      ++rejected_;
      return;
    }
    if (incoming_.seq_answered < seq_) {
      ++late_;
      return;
    }
    engaged_ = true;
    if (!answered_) book_.NoteAnswer(now - publish_ns_);
    answered_ = true;
  }

  // The plant's summary keys that describe timing (plant_node.cc SummaryJson), so that
  // scripts/jitter_report reads a ping's summary as a loop's.
  std::string SummaryJson(int code) const {
    const LatencyHistogram &period = book_.period(), &wakeup = book_.wakeup(), &rtt = book_.rtt();
    nlohmann::ordered_json j;
    j["role"] = "ping";
    j["exit_code"] = code;
    j["session_id"] = session_id_;
    j["ticks"] = seq_;
    j["ticks_on_time"] = c_.on_time;
    j["deadline_misses"] = c_.misses;
    j["skipped_cycles"] = c_.skipped;
    j["late_commands"] = late_;
    j["rejected_commands"] = rejected_;
    j["watchdog_trips"] = 0;  // nothing to hold: a ping has no watchdog
    j["mlock_ok"] = rt_.mlock.ok ? 1 : 0;
    j["fifo_ok"] = rt_.fifo.ok ? 1 : 0;
    j["affinity_ok"] = rt_.affinity.ok ? 1 : 0;
    j["deadline_misses_in_stall"] = c_.misses_in_stall;
    j["miss_episodes"] = c_.miss_episodes;
    j["miss_episodes_in_stall"] = c_.miss_episodes_in_stall;
    j["longest_miss_run"] = c_.longest_miss_run;
    j["ticks_holding"] = c_.holding_ticks;
    j["rt_setup"] = rt_.Summary();
    j["period_p50_ns"] = Ns32(period.PercentileNs(0.5));
    j["period_p99_ns"] = Ns32(period.PercentileNs(0.99));
    j["period_max_ns"] = Ns32(period.max_ns());
    j["wakeup_p50_ns"] = Ns32(wakeup.PercentileNs(0.5));
    j["wakeup_p99_ns"] = Ns32(wakeup.PercentileNs(0.99));
    j["wakeup_max_ns"] = Ns32(wakeup.max_ns());
    j["rtt_samples"] = rtt.count();
    j["rtt_p50_us"] = static_cast<int32_t>(rtt.PercentileNs(0.5) / 1000);
    j["rtt_p99_us"] = static_cast<int32_t>(rtt.PercentileNs(0.99) / 1000);
    j["rtt_max_us"] = static_cast<int32_t>(rtt.max_ns() / 1000);
    return DumpJsonLine(j);
  }

  PingPongOptions o_;
  Channels channels_;
  LcmBus bus_;
  LoopPublisher publisher_;
  DeadlineCounters c_;
  DeadlineBook book_;
  RtReport rt_;
  int64_t session_id_ = 1;
  int64_t seq_ = 0;
  int64_t publish_ns_ = 0;
  int64_t late_ = 0, rejected_ = 0;
  bool engaged_ = false, answered_ = false;
  augtask_msgs::joint_state_t state_{};
  augtask_msgs::joint_command_t incoming_{};
};

// The controller's loop without the solver (controller_process.cc, controller_node.cc).
class Pong {
 public:
  explicit Pong(const PingPongOptions& o)
      : o_(o), channels_(o.channel_prefix), bus_(o.lcm_url), publisher_(bus_) {
    std::random_device rd;
    command_.controller_id = static_cast<int64_t>(rd()) | 1;
    command_.num_joints = kPingPongJoints;
    bus_.Subscribe(channels_.state, &Pong::OnStateThunk, this);
  }

  int Run(const RtReport& rt) {
    if (!o_.quiet) {
      std::printf("augtask-pingpong: pong: real-time set-up: %s; %s\n", rt.Summary().c_str(),
                  bus_.receive_summary().c_str());
      std::printf("augtask-pingpong: pong: LCM %s, channels %s*; waiting for the ping\n",
                  o_.lcm_url.c_str(), o_.channel_prefix.c_str());
      std::fflush(stdout);
    }
    const int64_t end_ns =
        o_.duration > 0 ? MonotonicNs() + static_cast<int64_t>(o_.duration * 1e9) : INT64_MAX;
    while (!StopRequested() && MonotonicNs() < end_ns) {
      if (!bus_.WaitAndDrain(50) || !have_new_) continue;
      // Answer the newest state: a command echoing its seq and session.
      have_new_ = false;
      if (newest_.seq > last_seq_ + 1 && last_seq_ >= 0) gaps_ += newest_.seq - last_seq_ - 1;
      last_seq_ = newest_.seq;
      command_.utime_wall = MonotonicNs() / 1000;
      command_.seq_answered = newest_.seq;
      command_.session_id = newest_.session_id;
      for (int i = 0; i < kPingPongJoints; ++i) command_.position[i] = newest_.position[i];
      publisher_.Signed(channels_.command, command_);
      ++answered_;
      if (o_.status) {  // --status: the controller's second datagram, right after the command
        status_.utime_wall = MonotonicNs() / 1000;
        status_.seq_answered = newest_.seq;
        status_.num_rows = 7;
        publisher_.Unsigned(channels_.controller_status, status_);
      }
    }
    nlohmann::ordered_json j;
    j["role"] = "pong";
    j["ticks"] = answered_;
    j["states_received"] = received_;
    j["states_rejected"] = rejected_;
    j["seq_gaps"] = gaps_;
    j["mlock_ok"] = rt.mlock.ok ? 1 : 0;
    j["fifo_ok"] = rt.fifo.ok ? 1 : 0;
    j["affinity_ok"] = rt.affinity.ok ? 1 : 0;
    j["rt_setup"] = rt.Summary();
    const std::string text = DumpJsonLine(j);
    if (!o_.quiet) std::printf("augtask-pingpong: pong: summary %s\n", text.c_str());
    const bool written = o_.summary_json.empty() ||
                         WriteWholeFileOrSay("augtask-pingpong", o_.summary_json, text + "\n");
    return written ? 0 : 1;
  }

 private:
  static void OnStateThunk(const lcm_recv_buf_t* rbuf, const char*, void* user) {
    static_cast<Pong*>(user)->HandleState(rbuf->data, rbuf->data_size);
  }

  // The controller's HandleState without the session binding: decode, check, keep the newest.
  void HandleState(const void* data, uint32_t size) noexcept {
    if (Decode(data, size, &incoming_) != Reject::kNone ||
        CheckState(incoming_, kPingPongJoints) != Reject::kNone) {
      ++rejected_;
      return;
    }
    ++received_;
    if (have_new_ && incoming_.seq <= newest_.seq) return;
    newest_ = incoming_;
    have_new_ = true;
  }

  PingPongOptions o_;
  Channels channels_;
  LcmBus bus_;
  LoopPublisher publisher_;
  bool have_new_ = false;
  int64_t last_seq_ = -1;
  int64_t answered_ = 0, received_ = 0, rejected_ = 0, gaps_ = 0;
  augtask_msgs::joint_state_t incoming_{}, newest_{};
  augtask_msgs::joint_command_t command_{};
  augtask_msgs::controller_status_t status_{};
};

template <typename Role>
int RunRole(const PingPongOptions& o) {
  // Real-time set-up first: LCM's receive thread, started in the constructor, inherits it.
  const RtReport rt = ApplyRtSettings(o.rt);
  std::unique_ptr<Role> role;
  try {
    role = std::make_unique<Role>(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "augtask-pingpong: error: %s\n", e.what());
    return 1;
  }
  // Set-up done: what is mapped stays locked, nothing mapped later is (as plant and controller).
  if (rt.mlock.ok) StopLockingNewMemory();
  return role->Run(rt);
}

}  // namespace

int RunPingPong(const PingPongOptions& options) {
  InstallStopHandlers();
  return options.ping ? RunRole<Ping>(options) : RunRole<Pong>(options);
}

}  // namespace augtask
