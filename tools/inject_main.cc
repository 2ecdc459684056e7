// augtask-inject: publishes faults on an augtask LCM channel, for the fault tests and for
// trying the processes' defences by hand. A stranger on the network, in other words.
#include <lcm/lcm.h>
#include <poll.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "transport/lcm_bus.h"
#include "transport/messages.h"
#include "transport/timing_stats.h"

namespace {

struct Sniffed {
  bool have = false;
  augtask_msgs::joint_state_t state{};
  std::vector<uint8_t> first_state_bytes;    ///< the first state seen, verbatim (replay)
  std::vector<uint8_t> first_command_bytes;  ///< the first command seen, verbatim (replay)
};

void OnState(const lcm_recv_buf_t* rbuf, const char*, void* user) {
  auto* s = static_cast<Sniffed*>(user);
  augtask_msgs::joint_state_t st{};
  if (augtask::Decode(rbuf->data, rbuf->data_size, &st) == augtask::Reject::kNone) {
    s->state = st;
    s->have = true;
    if (s->first_state_bytes.empty()) {
      const auto* b = static_cast<const uint8_t*>(rbuf->data);
      s->first_state_bytes.assign(b, b + rbuf->data_size);
    }
  }
}

void OnCommand(const lcm_recv_buf_t* rbuf, const char*, void* user) {
  auto* s = static_cast<Sniffed*>(user);
  if (s->first_command_bytes.empty() && rbuf->data_size > 0) {
    const auto* b = static_cast<const uint8_t*>(rbuf->data);
    s->first_command_bytes.assign(b, b + rbuf->data_size);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "augtask-inject: publishes garbage or forged messages on an augtask channel. Command kinds "
      "sniff the plant's state first so that a forged command carries the right session id and "
      "seq (only the fault under test is wrong)."};
  std::string url = "udpm://239.255.76.67:7667?ttl=0", prefix = "augtask/", target = "command",
              kind;
  int count = 100, joints = 7;
  double rate = 1000.0;
  app.add_option("--lcm-url", url, "LCM URL");
  app.add_option("--channel-prefix", prefix, "channel prefix");
  app.add_option("--target", target, "channel: command or state")
      ->check(CLI::IsMember({"command", "state"}));
  app.add_option(
         "--kind", kind,
         "random | other-type | wrong-joints | nan | inf | out-of-limits | future-seq | "
         "stale-seq | stranger (valid-looking, another session) | seq-ahead (state: the sniffed "
         "state with seq + (i + 1) * --seq-step) | other-controller (command: a valid "
         "answer to the current state from another controller id) | bad-tag (valid "
         "but for a random auth tag) | replay (the first real message seen, verbatim, "
         "after --replay-delay)")
      ->required()
      ->check(CLI::IsMember({"random", "other-type", "wrong-joints", "nan", "inf", "out-of-limits",
                             "future-seq", "stale-seq", "stranger", "seq-ahead", "other-controller",
                             "bad-tag", "replay"}));
  app.add_option("--count", count, "messages to send");
  app.add_option("--rate", rate, "messages per second");
  app.add_option("--joints", joints, "the robot's joint count");
  int64_t seq_step = 1000;
  app.add_option("--seq-step", seq_step,
                 "seq-ahead: the i-th forged state claims seq + (i + 1) * this");
  double replay_delay = 0.5;
  app.add_option("--replay-delay", replay_delay,
                 "replay: seconds between recording the first real message and replaying it");
  std::string sent_csv;
  app.add_option("--sent-csv", sent_csv,
                 "append the positions of every forged command sent to this CSV (one row each)");
  CLI11_PARSE(app, argc, argv);

  augtask::LcmBus bus(url);
  const augtask::Channels ch(prefix);
  const std::string& channel = target == "command" ? ch.command : ch.state;
  Sniffed sniffed;
  bus.Subscribe(ch.state, &OnState, &sniffed);
  bus.Subscribe(ch.command, &OnCommand, &sniffed);
  const bool needs_sniff = kind != "random" && kind != "other-type";
  for (int i = 0; needs_sniff && !sniffed.have && i < 200; ++i) bus.WaitAndDrain(10);
  if (needs_sniff && !sniffed.have) {
    std::fprintf(stderr, "augtask-inject: no state seen on %s within 2 s\n", ch.state.c_str());
    return 1;
  }
  if (kind == "replay") {
    // Record the first real message, let the run go on, then send it again verbatim.
    const std::vector<uint8_t>* recorded =
        target == "command" ? &sniffed.first_command_bytes : &sniffed.first_state_bytes;
    for (int i = 0; recorded->empty() && i < 200; ++i) bus.WaitAndDrain(10);
    if (recorded->empty()) {
      std::fprintf(stderr, "augtask-inject: no %s seen within 2 s to replay\n", target.c_str());
      return 1;
    }
    const int64_t until = augtask::MonotonicNs() + static_cast<int64_t>(replay_delay * 1e9);
    while (augtask::MonotonicNs() < until) bus.WaitAndDrain(10);
  }

  FILE* sent = sent_csv.empty() ? nullptr : std::fopen(sent_csv.c_str(), "a");
  if (!sent_csv.empty() && !sent) {
    std::fprintf(stderr, "augtask-inject: cannot write %s\n", sent_csv.c_str());
    return 1;
  }
  std::mt19937 rng(12345);
  std::vector<uint8_t> buf(augtask::kMaxMessageBytes);
  const int64_t period_ns = static_cast<int64_t>(1e9 / rate);
  int64_t next = augtask::MonotonicNs();
  int sent_count = 0;
  for (int i = 0; i < count; ++i) {
    bus.Drain();  // keep the sniffed seq fresh
    int size = 0;
    if (kind == "replay") {
      const std::vector<uint8_t>& r =
          target == "command" ? sniffed.first_command_bytes : sniffed.first_state_bytes;
      size = static_cast<int>(r.size());
      std::memcpy(buf.data(), r.data(), r.size());
    } else if (kind == "random") {
      size = 1 + static_cast<int>(rng() % 600);
      for (int b = 0; b < size; ++b) buf[b] = static_cast<uint8_t>(rng());
    } else if (kind == "other-type") {
      augtask_msgs::plant_status_t other{};
      other.ticks = i;
      size = other.getEncodedSize();
      other.encode(buf.data(), 0, size);
    } else if (target == "command") {
      augtask_msgs::joint_command_t c{};
      const auto& st = sniffed.state;
      c.utime_wall = augtask::MonotonicUs();
      c.seq_answered = st.seq;
      c.utime_sim_answered = st.utime_sim;
      c.session_id = st.session_id;
      c.controller_id = st.controller_id;  // the controller in control, as the plant says
      c.num_joints = joints;
      for (int j = 0; j < joints; ++j) c.position[j] = st.position[j] + 0.05;  // a visible jump
      if (kind == "wrong-joints") c.num_joints = joints + 1;
      if (kind == "nan") c.position[i % joints] = std::nan("");
      if (kind == "inf") c.velocity[i % joints] = (i % 2 ? 1 : -1) * INFINITY;
      if (kind == "out-of-limits") c.position[i % joints] = 100.0;
      if (kind == "future-seq") c.seq_answered = st.seq + 1000000;
      if (kind == "stale-seq") c.seq_answered = st.seq > 100 ? st.seq - 100 : -1;
      if (kind == "stranger") c.session_id = st.session_id ^ 0x5a5a5a5a5a5aLL;
      if (kind == "other-controller") c.controller_id = (st.controller_id ^ 0x3c3c3c3c3c3cLL) | 1;
      if (kind == "bad-tag") {
        for (uint8_t& b : c.auth_tag) b = static_cast<uint8_t>(rng() | 1);
      }
      size = c.getEncodedSize();
      c.encode(buf.data(), 0, size);
      if (sent) {
        for (int j = 0; j < joints; ++j) std::fprintf(sent, j ? ",%.17g" : "%.17g", c.position[j]);
        std::fprintf(sent, "\n");
      }
    } else {
      augtask_msgs::joint_state_t s = sniffed.state;
      for (int j = 0; j < joints; ++j) s.position[j] += 0.05;
      if (kind == "wrong-joints") s.num_joints = joints + 1;
      if (kind == "nan") s.position[i % joints] = std::nan("");
      if (kind == "inf") s.velocity[i % joints] = INFINITY;
      if (kind == "out-of-limits") s.position[i % joints] = 100.0;
      if (kind == "future-seq") s.seq += 1000000;
      if (kind == "seq-ahead") s.seq += (i + 1) * seq_step;
      if (kind == "bad-tag") {
        s.seq += 1;  // the next state, before the plant's own
        for (uint8_t& b : s.auth_tag) b = static_cast<uint8_t>(rng() | 1);
      }
      if (kind == "stale-seq") s.seq = 0;
      if (kind == "stranger") s.session_id ^= 0x5a5a5a5a5a5aLL;
      size = s.getEncodedSize();
      s.encode(buf.data(), 0, size);
    }
    if (lcm_publish(bus.get(), channel.c_str(), buf.data(), static_cast<unsigned>(size)) == 0) ++sent_count;
    next += period_ns;
    while (augtask::MonotonicNs() < next) {
    }
  }
  if (sent) std::fclose(sent);
  std::printf("augtask-inject: %s on %s: sent %d\n", kind.c_str(), channel.c_str(), sent_count);
  return 0;
}
