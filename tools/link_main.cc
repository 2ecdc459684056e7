// augtask-link: an impaired network link in user space, for kernels without tc netem. Relays
// augtask channels between two LCM URLs with a fixed delay and random loss: plant-side URL A
// (state, plant_status: A → B) and controller-side URL B (command, controller_status: B → A).
// Optional bursts of extra delay (--burst-ms for the last --burst-len-ms of every
// --burst-every-s, counted from the start it prints) model a congested link: everything sent in
// a burst arrives late. Each direction is its own FIFO (in order, like a link): what is sent just
// after a burst waits behind the burst's last packet, so a burst's effect lasts len + burst_ms.
// The delay of a state or a command counts from its utime_wall (when it was sent; one clock, as
// all namespaces of a host share CLOCK_MONOTONIC), not from its arrival here, so that the hop
// into the relay is part of the delay and the link adds what was asked, not that plus a hop.
#include <lcm/lcm.h>
#include <poll.h>

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <deque>
#include <random>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "transport/lcm_bus.h"
#include "transport/messages.h"
#include "transport/stop_signal.h"
#include "transport/timing_stats.h"

namespace {

struct Packet {
  int64_t due_ns;
  std::string channel;
  std::vector<uint8_t> data;
};

struct Link {
  double loss = 0.0;
  int64_t delay_ns = 0;
  int64_t burst_ns = 0, burst_len_ns = 0, burst_every_ns = 0, start_ns = 0;
  std::mt19937 rng{7};
  long relayed = 0, dropped = 0;
};

// One direction: what arrives on one side waits in its own FIFO, then goes out on the other.
struct Route {
  Link* link;
  lcm_t* to;
  std::deque<Packet> queue;
};

// One subscription: its direction, and whether its messages carry a send time.
enum class Kind { kState, kCommand, kOther };
struct Subscription {
  Route* route;
  Kind kind;
};

// When the message was sent (ns, CLOCK_MONOTONIC): its utime_wall, if it decodes and is not in
// the future; else `now`.
int64_t SentNs(const lcm_recv_buf_t* rbuf, Kind kind, int64_t now) {
  int64_t wall_us = -1;
  if (kind == Kind::kState) {
    augtask_msgs::joint_state_t m;
    if (augtask::Decode(rbuf->data, rbuf->data_size, &m) == augtask::Reject::kNone)
      wall_us = m.utime_wall;
  } else if (kind == Kind::kCommand) {
    augtask_msgs::joint_command_t m;
    if (augtask::Decode(rbuf->data, rbuf->data_size, &m) == augtask::Reject::kNone)
      wall_us = m.utime_wall;
  }
  return wall_us >= 0 && wall_us * 1000 <= now ? wall_us * 1000 : now;
}

void OnMessage(const lcm_recv_buf_t* rbuf, const char* channel, void* user) {
  const auto* sub = static_cast<const Subscription*>(user);
  Route* r = sub->route;
  Link* l = r->link;
  if (std::uniform_real_distribution<double>(0.0, 1.0)(l->rng) < l->loss) {
    ++l->dropped;
    return;
  }
  const auto* bytes = static_cast<const uint8_t*>(rbuf->data);
  const int64_t sent = SentNs(rbuf, sub->kind, augtask::MonotonicNs());
  const bool in_burst = l->burst_every_ns > 0 && (sent - l->start_ns) % l->burst_every_ns >=
                                                     l->burst_every_ns - l->burst_len_ns;
  r->queue.push_back({sent + l->delay_ns + (in_burst ? l->burst_ns : 0), channel,
                      std::vector<uint8_t>(bytes, bytes + rbuf->data_size)});
}

// Sends what is due; returns ns until the front packet is due (or `cap` if none is queued).
int64_t SendDue(Route* r, int64_t now, int64_t cap) {
  while (!r->queue.empty() && r->queue.front().due_ns <= now) {
    const Packet& p = r->queue.front();
    lcm_publish(r->to, p.channel.c_str(), p.data.data(), static_cast<unsigned>(p.data.size()));
    ++r->link->relayed;
    r->queue.pop_front();
  }
  return r->queue.empty() ? cap : std::min(cap, r->queue.front().due_ns - now);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"augtask-link: relays augtask channels between two LCM URLs with delay and loss."};
  std::string url_a, url_b, prefix = "augtask/";
  double delay_ms = 0.0, loss_pct = 0.0, seconds = 0.0;
  double burst_ms = 0.0, burst_len_ms = 100.0, burst_every_s = 1.0;
  app.add_option("--plant-url", url_a, "LCM URL on the plant's side")->required();
  app.add_option("--controller-url", url_b, "LCM URL on the controller's side")->required();
  app.add_option("--channel-prefix", prefix, "channel prefix");
  app.add_option("--delay-ms", delay_ms, "one-way delay (ms)")->check(CLI::NonNegativeNumber);
  app.add_option("--loss-pct", loss_pct, "loss per message and direction (%)")
      ->check(CLI::Range(0.0, 100.0));
  app.add_option("--burst-ms", burst_ms, "extra one-way delay during bursts (ms; 0: no bursts)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--burst-len-ms", burst_len_ms, "length of each burst (ms)")
      ->check(CLI::PositiveNumber);
  app.add_option("--burst-every-s", burst_every_s, "one burst at the end of every this many s")
      ->check(CLI::PositiveNumber);
  app.add_option("--seconds", seconds, "stop after this long (0: until SIGINT/SIGTERM)");
  CLI11_PARSE(app, argc, argv);

  augtask::LcmBus a(url_a), b(url_b);
  Link link;
  link.loss = loss_pct / 100.0;
  link.delay_ns = static_cast<int64_t>(delay_ms * 1e6);
  if (burst_ms > 0) {
    link.burst_ns = static_cast<int64_t>(burst_ms * 1e6);
    link.burst_len_ns = static_cast<int64_t>(burst_len_ms * 1e6);
    link.burst_every_ns = static_cast<int64_t>(burst_every_s * 1e9);
    if (link.burst_len_ns >= link.burst_every_ns) {
      std::fprintf(stderr, "augtask-link: --burst-len-ms must be shorter than --burst-every-s\n");
      return 1;
    }
  }
  Route to_b{&link, b.get(), {}}, to_a{&link, a.get(), {}};
  const augtask::Channels ch(prefix);
  Subscription state{&to_b, Kind::kState}, plant_status{&to_b, Kind::kOther},
      command{&to_a, Kind::kCommand}, controller_status{&to_a, Kind::kOther};
  a.Subscribe(ch.state, &OnMessage, &state);
  a.Subscribe(ch.plant_status, &OnMessage, &plant_status);
  b.Subscribe(ch.command, &OnMessage, &command);
  b.Subscribe(ch.controller_status, &OnMessage, &controller_status);
  augtask::InstallStopHandlers();
  link.start_ns = augtask::MonotonicNs();
  // The bursts' clock, in the states' utime_wall units (CLOCK_MONOTONIC µs), for the tests.
  std::printf("augtask-link: start_us %" PRId64 "\n", link.start_ns / 1000);
  std::fflush(stdout);
  const int64_t end = seconds > 0 ? link.start_ns + static_cast<int64_t>(seconds * 1e9) : 0;
  pollfd fds[2] = {{a.fd(), POLLIN, 0}, {b.fd(), POLLIN, 0}};
  int64_t wait_ns = 0;
  while (!augtask::StopRequested() && (end == 0 || augtask::MonotonicNs() < end)) {
    // Wait for traffic or until the next packet is due (at most 10 ms, to notice the end).
    const timespec ts{0, static_cast<long>(std::max<int64_t>(0, wait_ns))};
    if (ppoll(fds, 2, &ts, nullptr) > 0) {
      a.Drain();
      b.Drain();
    }
    const int64_t now = augtask::MonotonicNs();
    wait_ns = SendDue(&to_a, now, SendDue(&to_b, now, 10000000));
  }
  std::printf(
      "augtask-link: relayed %ld, dropped %ld (%.2f%%)\n", link.relayed, link.dropped,
      100.0 * static_cast<double>(link.dropped) /
          static_cast<double>(link.relayed + link.dropped + (link.relayed + link.dropped == 0)));
  return 0;
}
