// augtask-attack: sends hostile raw UDP datagrams to an LCM multicast group, as a stranger on
// the link would: malformed LCM fragments, fragment "bombs", junk channel names, a junk flood,
// and forged or replayed copies of the plant's states (tools/attack_states.h). It is its own small program (plain sendto, no liblcm), so that it can send what LCM
// itself never would. Loopback only: the packets leave through 127.0.0.1 with TTL 0.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "tools/attack_states.h"
#include "transport/stop_signal.h"

namespace {

// LCM's wire format (lcm/udpm_util.h): short messages start with "LC02" and a sequence number,
// fragments with "LC03", a sequence number, the message size, the fragment's offset, its
// number and the fragment count (all big-endian); then the channel (NUL-terminated, first
// fragment and short messages only) and the payload.
constexpr uint32_t kMagicShort = 0x4c433032;  // "LC02"
constexpr uint32_t kMagicLong = 0x4c433033;   // "LC03"
constexpr int kLongHeaderBytes = 20;
constexpr uint32_t kBombMessageBytes = 1u << 28;  // 256 MB: LCM_MAX_MESSAGE_SIZE, accepted

using Clock = std::chrono::steady_clock;

struct Target {
  sockaddr_in group{};
};

/// Parses the group and port of an LCM udpm URL ("udpm://239.255.76.67:7667?ttl=0").
/// Throws std::runtime_error naming the URL if it is not a udpm URL with a multicast group.
Target ParseUrl(const std::string& url) {
  std::string rest = url;
  const std::string scheme = "udpm://";
  if (rest.rfind(scheme, 0) != 0) throw std::runtime_error("--lcm-url '" + url + "': not udpm://");
  rest = rest.substr(scheme.size());
  rest = rest.substr(0, rest.find('?'));
  std::string host = "239.255.76.67";
  int port = 7667;
  if (!rest.empty()) {
    const auto colon = rest.find(':');
    host = rest.substr(0, colon);
    if (colon != std::string::npos) port = std::stoi(rest.substr(colon + 1));
  }
  Target t;
  t.group.sin_family = AF_INET;
  t.group.sin_port = htons(static_cast<uint16_t>(port));
  if (inet_pton(AF_INET, host.c_str(), &t.group.sin_addr) != 1 ||
      !IN_MULTICAST(ntohl(t.group.sin_addr.s_addr)) || port <= 0 || port > 65535) {
    throw std::runtime_error("--lcm-url '" + url + "': not a multicast group:port");
  }
  return t;
}

/// A UDP socket whose multicast leaves on loopback only (interface 127.0.0.1, TTL 0).
/// Each socket gets its own ephemeral source port. Returns -1 on failure.
int OpenLoopbackSocket() {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return -1;
  const unsigned char ttl = 0, loop = 1;
  in_addr lo{};
  lo.s_addr = htonl(INADDR_LOOPBACK);
  if (setsockopt(fd, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl) != 0 ||
      setsockopt(fd, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop) != 0 ||
      setsockopt(fd, IPPROTO_IP, IP_MULTICAST_IF, &lo, sizeof lo) != 0) {
    close(fd);
    return -1;
  }
  return fd;
}

void Put32(std::vector<uint8_t>* b, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) b->push_back(static_cast<uint8_t>(v >> s));
}
void Put16(std::vector<uint8_t>* b, uint16_t v) {
  b->push_back(static_cast<uint8_t>(v >> 8));
  b->push_back(static_cast<uint8_t>(v));
}

std::vector<uint8_t> LongHeader(uint32_t seq, uint32_t msg_size, uint32_t offset,
                                uint16_t fragment_no, uint16_t fragments) {
  std::vector<uint8_t> b;
  Put32(&b, kMagicLong);
  Put32(&b, seq);
  Put32(&b, msg_size);
  Put32(&b, offset);
  Put16(&b, fragment_no);
  Put16(&b, fragments);
  return b;
}

void PutChannel(std::vector<uint8_t>* b, const std::string& channel) {
  b->insert(b->end(), channel.begin(), channel.end());
  b->push_back(0);
}

class Attacker {
 public:
  Attacker(const Target& target, std::vector<std::string> channels, uint32_t seed, int count,
           double duration_s, double rate)
      : target_(target),
        channels_(std::move(channels)),
        rng_(seed),
        count_(count),
        deadline_(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>(duration_s))),
        rate_(rate) {
    fd_ = OpenLoopbackSocket();
    if (fd_ < 0)
      throw std::runtime_error(std::string("cannot open a UDP socket: ") + std::strerror(errno));
  }
  ~Attacker() {
    if (fd_ >= 0) close(fd_);
  }

  int sent() const { return sent_; }
  int failed() const { return failed_; }

  /// LC03 fragments, 548 bytes, whose fragment_offset + size wraps 32 bits (to a small value
  /// within the announced message): first fragments (with the channel) and later ones, on
  /// every channel. A wrong bounds check writes ~4 GB past the reassembly buffer.
  void WrappedFragments() {
    constexpr int kPacket = 548;
    for (int i = 0; Go(i); ++i) {
      const std::string& ch = channels_[i % channels_.size()];
      const bool first = (i / channels_.size()) % 2 == 0;
      const uint32_t seq = 0x40000000u + static_cast<uint32_t>(i);
      const int payload =
          kPacket - kLongHeaderBytes - (first ? static_cast<int>(ch.size()) + 1 : 0);
      // offset + payload wraps to 16..(16 + i % 64) bytes, inside the 1000-byte message.
      const uint32_t offset = 0u - static_cast<uint32_t>(payload) + 16u + (i % 64);
      auto b = LongHeader(seq, 1000, offset, first ? 0 : 1, 2);
      if (first) PutChannel(&b, ch);
      b.resize(kPacket, 0x41);
      Send(fd_, b);
    }
  }

  /// 19-byte LC03 fragments (one byte short of the header, so size - 20 underflows): alone,
  /// and right after a valid first fragment of the same message on every channel (so that a
  /// reassembly buffer exists for them), with offsets 0..63.
  void ShortFragments() {
    for (int i = 0; Go(i); ++i) {
      const std::string& ch = channels_[(i / 4) % channels_.size()];
      const int variant = i % 4;  // 0, 1: after a valid first fragment; 2, 3: alone
      const uint32_t seq = 0x50000000u + static_cast<uint32_t>(i);
      if (variant < 2) {
        auto first = LongHeader(seq, 1000, 0, 0, 2);
        PutChannel(&first, ch);
        first.resize(first.size() + 100, 0x42);
        Send(fd_, first);
      }
      const uint32_t offset = static_cast<uint32_t>((i / 4) % 64) + (variant % 2 == 0 ? 1u : 0u);
      auto b = LongHeader(seq, 1000, offset, variant % 2 == 0 ? 1 : 0, 2);
      b.resize(19);
      Send(fd_, b);
    }
  }

  /// First fragments announcing 256 MB messages (the most LCM accepts), each from a new source
  /// port (a new socket), that never complete: each makes a receiver allocate a reassembly
  /// buffer of the announced size.
  void FragmentBombs() {
    for (int i = 0; Go(i); ++i) {
      const int fd = OpenLoopbackSocket();
      if (fd < 0) {
        ++failed_;
        continue;
      }
      const std::string& ch = channels_[i % channels_.size()];
      auto b = LongHeader(0x60000000u + static_cast<uint32_t>(i), kBombMessageBytes, 0, 0, 65535);
      PutChannel(&b, ch);
      b.resize(1400, 0x43);
      Send(fd, b);
      close(fd);
    }
  }

  /// Fragments of 256 MB messages on the run's state channel, 65,000 bytes each, sent whole but
  /// for each message's last fragment (so it never completes): a receiver that reassembles
  /// writes every page of its buffer (issue 24: LCM grew each process by ~260 MB).
  void PageBombs() {
    constexpr uint32_t kPayload = 65000;
    const auto fragments = static_cast<uint16_t>((kBombMessageBytes + kPayload - 1) / kPayload);
    for (int i = 0; Go(i); ++i) {
      const uint32_t message = static_cast<uint32_t>(i) / (fragments - 1u);
      const auto no = static_cast<uint16_t>(static_cast<uint32_t>(i) % (fragments - 1u));
      auto b = LongHeader(0x70000000u + message, kBombMessageBytes, no * kPayload, no, fragments);
      if (no == 0) PutChannel(&b, channels_[0]);
      b.resize(b.size() + kPayload, static_cast<uint8_t>(0x44 + (i & 7)));
      Send(fd_, b);
    }
  }

  /// Small LC02 messages on distinct junk channel names (one name per message; half under the
  /// run's prefix so that a prefix subscriber such as the logger gets them, half random).
  void JunkChannels() {
    std::uniform_int_distribution<int> letter(33, 126);
    for (int i = 0; Go(i); ++i) {
      std::string ch;
      if (i % 2 == 0) {
        ch = channels_[0].substr(0, channels_[0].rfind('/') + 1) + "junk" + std::to_string(i);
      } else {
        const int n = 1 + i % 63;
        for (int k = 0; k < n; ++k) ch.push_back(static_cast<char>(letter(rng_)));
      }
      std::vector<uint8_t> b;
      Put32(&b, kMagicShort);
      Put32(&b, static_cast<uint32_t>(i));
      PutChannel(&b, ch);
      for (int k = 0; k < 16; ++k) b.push_back(static_cast<uint8_t>(rng_()));
      Send(fd_, b);
    }
  }

  /// Junk at line rate: random-length LC02 messages with random payloads on every channel of
  /// the run and random ones, and random datagrams with no LCM header at all.
  void Flood() {
    std::uniform_int_distribution<int> length(0, 256);  // small: the most datagrams per second
    for (int i = 0; Go(i); ++i) {
      std::vector<uint8_t> b;
      if (i % 8 != 7) {  // an LCM short message on a channel of the run; else no header at all
        Put32(&b, kMagicShort);
        Put32(&b, static_cast<uint32_t>(i));
        PutChannel(&b, channels_[i % channels_.size()]);
      }
      const size_t n = static_cast<size_t>(length(rng_));
      for (size_t k = 0; k < n; k += 4) Put32(&b, static_cast<uint32_t>(rng_()));
      Send(fd_, b);
    }
  }

 private:
  // Whether to send packet i: within the count and the time, paced at the rate (0: no pacing).
  bool Go(int i) {
    if (i >= count_ || Clock::now() >= deadline_ || augtask::StopRequested()) return false;
    if (rate_ > 0) {
      const auto due = start_ + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(i / rate_));
      if (due > Clock::now()) std::this_thread::sleep_until(due);
    }
    return true;
  }
  void Send(int fd, const std::vector<uint8_t>& b) {
    const ssize_t r =
        sendto(fd, b.data(), b.size(), 0, reinterpret_cast<const sockaddr*>(&target_.group),
               sizeof target_.group);
    if (r == static_cast<ssize_t>(b.size())) {
      ++sent_;
    } else {
      ++failed_;
    }
  }

  Target target_;
  std::vector<std::string> channels_;
  std::mt19937 rng_;
  int count_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point deadline_;
  double rate_;
  int fd_ = -1;
  int sent_ = 0;
  int failed_ = 0;
};

struct ModeDefaults {
  int count;
  double rate;
};

ModeDefaults DefaultsFor(const std::string& mode) {
  if (mode == "wrapped-fragment") return {64, 0};
  if (mode == "short-fragment") return {256, 0};
  if (mode == "fragment-bomb") return {200, 20};  // 20/s for 10 s
  if (mode == "junk-channels") return {100000, 50000};
  if (mode == "page-bomb") return {2 * 4129, 5000};  // two 256 MB messages, ~1.6 s
  if (mode == "other-controller-states") return {3, 20};
  if (mode == "replay-last-state") return {4000, 100};  // 40 s at 100 Hz (or --duration)
  return {2000000, 0};  // flood: as fast as the socket takes them, until --duration
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "augtask-attack: sends hostile raw UDP datagrams (not through liblcm) to an LCM group on "
      "loopback: malformed fragments, fragment bombs, junk channel names, a junk flood. On every "
      "channel of the run (<prefix>state, command, controller_status, plant_status) and random "
      "ones. Stops by itself after --count datagrams or --duration seconds, or on SIGINT/SIGTERM "
      "(then it reports what it sent and exits 0)."};
  std::string url = "udpm://239.255.76.67:7667?ttl=0", prefix = "augtask/", mode;
  double duration = 10.0, rate = -1;
  int count = -1;
  uint32_t seed = 1;
  app.add_option("--lcm-url", url, "LCM URL (udpm://group:port; the group must be multicast)");
  app.add_option("--channel-prefix", prefix, "the run's channel prefix");
  app.add_option("--mode", mode,
                 "wrapped-fragment (548-byte LC03, offset + size wraps 32 bits) | short-fragment "
                 "(19-byte LC03) | fragment-bomb (first fragments of 256 MB messages, a new source "
                 "port each, 20/s) | page-bomb (256 MB messages sent whole but for the last "
                 "fragment: every page written) | junk-channels (10^5 distinct channel names) | "
                 "flood (junk at line rate) | other-controller-states (sniffed states with seq + "
                 "10..12 and another controller id, 3 per burst, 20 bursts/s) | replay-last-state "
                 "(once the plant falls silent for 0.1 s, its last state verbatim, 100/s)")
      ->required()
      ->check(CLI::IsMember(
          {"wrapped-fragment", "short-fragment", "fragment-bomb", "page-bomb", "junk-channels",
           "flood", "other-controller-states", "replay-last-state"}));
  app.add_option("--count", count, "datagrams at most (default: per mode)")
      ->check(CLI::Range(1, 10000000));
  app.add_option("--duration", duration, "seconds at most")->check(CLI::Range(0.0, 120.0));
  app.add_option("--rate", rate, "datagrams per second (0: as fast as possible; default: per mode)")
      ->check(CLI::Range(0.0, 1e7));
  app.add_option("--seed", seed, "random seed");
  bool keep_controller = false;
  app.add_flag("--keep-controller-id", keep_controller,
               "other-controller-states: keep the sniffed controller id (the seq jump alone)");
  CLI11_PARSE(app, argc, argv);
  augtask::InstallStopHandlers();

  try {
    const Target target = ParseUrl(url);
    const ModeDefaults d = DefaultsFor(mode);
    std::vector<std::string> channels = {prefix + "state",
                                         prefix + "command",
                                         prefix + "controller_status",
                                         prefix + "plant_status",
                                         prefix + "x",
                                         "random/" + std::to_string(seed),
                                         "",
                                         "Q"};
    const int n = count > 0 ? count : d.count;
    const double r = rate >= 0 ? rate : d.rate;
    const auto t0 = Clock::now();
    if (mode == "other-controller-states" || mode == "replay-last-state") {
      const augtask_attack::Report rep =
          mode == "replay-last-state"
              ? augtask_attack::ReplayLastState(target.group, channels[0], n, r, duration)
              : augtask_attack::ForgeOtherControllerStates(target.group, channels[0], n, r,
                                                            duration, seed, keep_controller);
      const double s = std::chrono::duration<double>(Clock::now() - t0).count();
      std::printf("augtask-attack: %s: %d datagrams sent in %.2f s (%d failed)%s%s\n",
                  mode.c_str(), rep.sent, s, rep.failed, rep.note.empty() ? "" : ": ",
                  rep.note.c_str());
      return rep.sent > 0 ? 0 : 1;
    }
    Attacker a(target, channels, seed, n, duration, r);
    if (mode == "wrapped-fragment") a.WrappedFragments();
    if (mode == "short-fragment") a.ShortFragments();
    if (mode == "fragment-bomb") a.FragmentBombs();
    if (mode == "page-bomb") a.PageBombs();
    if (mode == "junk-channels") a.JunkChannels();
    if (mode == "flood") a.Flood();
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    std::printf("augtask-attack: %s: %d datagrams sent in %.2f s (%d failed)\n", mode.c_str(),
                a.sent(), s, a.failed());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "augtask-attack: error: %s\n", e.what());
    return 1;
  }
}
