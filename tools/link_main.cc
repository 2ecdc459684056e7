// augtask-link: an impaired network link in user space, for kernels without tc netem. Relays
// augtask channels between two LCM URLs with a fixed delay and random loss: plant-side URL A
// (state, plant_status: A → B) and controller-side URL B (command, controller_status: B → A).
// Optional bursts of extra delay (--burst-ms for --burst-len-ms every --burst-every-s) model a
// congested link: everything sent in a burst arrives late, in order.
#include <lcm/lcm.h>
#include <poll.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <deque>
#include <random>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/lcm_bus.h"
#include "common/timing_stats.h"

namespace {

struct Packet {
  int64_t due_ns;
  lcm_t* to;
  std::string channel;
  std::vector<uint8_t> data;
};

struct Link {
  lcm_t* a = nullptr;
  lcm_t* b = nullptr;
  double loss = 0.0;
  int64_t delay_ns = 0;
  int64_t burst_ns = 0, burst_len_ns = 0, burst_every_ns = 0, start_ns = 0;
  std::mt19937 rng{7};
  std::deque<Packet> queue;
  long relayed = 0, dropped = 0;
};

struct Route {
  Link* link;
  lcm_t* to;
};

void OnMessage(const lcm_recv_buf_t* rbuf, const char* channel, void* user) {
  auto* r = static_cast<Route*>(user);
  Link* l = r->link;
  if (std::uniform_real_distribution<double>(0.0, 1.0)(l->rng) < l->loss) {
    ++l->dropped;
    return;
  }
  const auto* bytes = static_cast<const uint8_t*>(rbuf->data);
  const int64_t now = augtask::MonotonicNs();
  const bool in_burst =
      l->burst_every_ns > 0 && (now - l->start_ns) % l->burst_every_ns >= l->burst_every_ns - l->burst_len_ns;
  l->queue.push_back({now + l->delay_ns + (in_burst ? l->burst_ns : 0), r->to, channel,
                      std::vector<uint8_t>(bytes, bytes + rbuf->data_size)});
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
  app.add_option("--delay-ms", delay_ms, "one-way delay (ms)");
  app.add_option("--loss-pct", loss_pct, "loss per message and direction (%)");
  app.add_option("--burst-ms", burst_ms, "extra one-way delay during bursts (ms; 0: no bursts)");
  app.add_option("--burst-len-ms", burst_len_ms, "length of each burst (ms)")->check(CLI::PositiveNumber);
  app.add_option("--burst-every-s", burst_every_s, "one burst at the end of every this many s")
      ->check(CLI::PositiveNumber);
  app.add_option("--seconds", seconds, "stop after this long (0: until killed)");
  CLI11_PARSE(app, argc, argv);

  augtask::LcmBus a(url_a), b(url_b);
  Link link;
  link.a = a.get();
  link.b = b.get();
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
  link.start_ns = augtask::MonotonicNs();
  Route to_b{&link, b.get()}, to_a{&link, a.get()};
  const augtask::Channels ch(prefix);
  a.Subscribe(ch.state, &OnMessage, &to_b);
  a.Subscribe(ch.plant_status, &OnMessage, &to_b);
  b.Subscribe(ch.command, &OnMessage, &to_a);
  b.Subscribe(ch.controller_status, &OnMessage, &to_a);
  const int64_t end = seconds > 0 ? augtask::MonotonicNs() + static_cast<int64_t>(seconds * 1e9) : 0;
  pollfd fds[2] = {{lcm_get_fileno(a.get()), POLLIN, 0}, {lcm_get_fileno(b.get()), POLLIN, 0}};
  while (end == 0 || augtask::MonotonicNs() < end) {
    // Wait for traffic or until the next packet is due (at most 10 ms, to notice the end).
    int64_t wait_ns = 10000000;
    if (!link.queue.empty()) {
      wait_ns = std::max<int64_t>(0, std::min(wait_ns, link.queue.front().due_ns - augtask::MonotonicNs()));
    }
    const timespec ts{0, static_cast<long>(wait_ns)};
    if (ppoll(fds, 2, &ts, nullptr) > 0) {
      a.Drain();
      b.Drain();
    }
    const int64_t now = augtask::MonotonicNs();
    while (!link.queue.empty() && link.queue.front().due_ns <= now) {
      const Packet& p = link.queue.front();
      lcm_publish(p.to, p.channel.c_str(), p.data.data(), static_cast<unsigned>(p.data.size()));
      ++link.relayed;
      link.queue.pop_front();
    }
  }
  std::printf("augtask-link: relayed %ld, dropped %ld (%.2f%%)\n", link.relayed, link.dropped,
              100.0 * static_cast<double>(link.dropped) /
                  static_cast<double>(link.relayed + link.dropped + (link.relayed + link.dropped == 0)));
  return 0;
}
