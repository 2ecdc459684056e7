#include "tools/attack_states.h"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <random>
#include <thread>
#include <vector>

#include "transport/stop_signal.h"

namespace augtask_attack {
namespace {

using Clock = std::chrono::steady_clock;
constexpr uint32_t kMagicShort = 0x4c433032;  // "LC02"

// A socket joined to the group (receives the run's datagrams) that also sends on loopback.
class Tap {
 public:
  explicit Tap(const sockaddr_in& group) : group_(group) {
    fd_ = socket(AF_INET, SOCK_DGRAM, 0);
    const int one = 1;
    const unsigned char ttl = 0, loop = 1;
    in_addr lo{};
    lo.s_addr = htonl(INADDR_LOOPBACK);
    sockaddr_in bind_to = group;
    ip_mreq mreq{};
    mreq.imr_multiaddr = group.sin_addr;
    mreq.imr_interface.s_addr = htonl(INADDR_ANY);
    ok_ = fd_ >= 0 && setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one) == 0 &&
          bind(fd_, reinterpret_cast<const sockaddr*>(&bind_to), sizeof bind_to) == 0 &&
          setsockopt(fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &mreq, sizeof mreq) == 0 &&
          setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl) == 0 &&
          setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop) == 0 &&
          setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_IF, &lo, sizeof lo) == 0;
  }
  ~Tap() {
    if (fd_ >= 0) close(fd_);
  }
  bool ok() const { return ok_; }

  // Reads what is queued (waiting up to timeout_ms for the first datagram); keeps the newest
  // payload on `channel` that is not one of ours. Returns whether one was seen.
  bool Sniff(const std::string& channel, int timeout_ms, std::vector<uint8_t>* payload) {
    bool seen = false;
    uint8_t b[65536];
    for (int wait = timeout_ms;; wait = 0) {
      pollfd p{fd_, POLLIN, 0};
      if (poll(&p, 1, wait) <= 0) return seen;
      const ssize_t n = recv(fd_, b, sizeof b, MSG_DONTWAIT);
      const size_t head = 8 + channel.size() + 1;
      if (n < static_cast<ssize_t>(head) || Get32(b) != kMagicShort ||
          std::memcmp(b + 8, channel.c_str(), channel.size() + 1) != 0 || Get32(b + 4) == kOurs) {
        continue;
      }
      payload->assign(b + head, b + n);
      seen = true;
    }
  }

  bool Send(const std::string& channel, const std::vector<uint8_t>& payload) {
    std::vector<uint8_t> b;
    Put(&b, kMagicShort, 4);
    Put(&b, kOurs, 4);  // our LCM sequence number: Sniff skips our own datagrams by it
    b.insert(b.end(), channel.begin(), channel.end());
    b.push_back(0);
    b.insert(b.end(), payload.begin(), payload.end());
    return sendto(fd_, b.data(), b.size(), 0, reinterpret_cast<const sockaddr*>(&group_),
                  sizeof group_) == static_cast<ssize_t>(b.size());
  }

  static void Put(std::vector<uint8_t>* b, uint64_t v, int bytes) {
    for (int s = 8 * (bytes - 1); s >= 0; s -= 8) b->push_back(static_cast<uint8_t>(v >> s));
  }

 private:
  static constexpr uint32_t kOurs = 0x61747461;  // "atta"
  static uint32_t Get32(const uint8_t* p) {
    return static_cast<uint32_t>(p[0]) << 24 | static_cast<uint32_t>(p[1]) << 16 |
           static_cast<uint32_t>(p[2]) << 8 | p[3];
  }
  sockaddr_in group_;
  int fd_ = -1;
  bool ok_ = false;
};

int64_t Get64(const std::vector<uint8_t>& b, int at) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = v << 8 | b[static_cast<size_t>(at + i)];
  return static_cast<int64_t>(v);
}
void Set64(std::vector<uint8_t>* b, int at, int64_t value) {
  for (int i = 7; i >= 0; --i, value >>= 8) (*b)[static_cast<size_t>(at + i)] = static_cast<uint8_t>(value);
}

Clock::time_point After(double s) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

}  // namespace

Report ForgeOtherControllerStates(const sockaddr_in& group, const std::string& channel,
                                  int count, double rate, double duration_s, unsigned seed,
                                  bool keep_controller) {
  Report r;
  Tap tap(group);
  if (!tap.ok()) {
    r.note = "cannot join the group";
    return r;
  }
  std::mt19937_64 rng(seed);
  const int64_t other = static_cast<int64_t>(rng() >> 1) | 1;
  const auto end = After(duration_s);
  std::vector<uint8_t> state;
  while (r.sent + r.failed < count && Clock::now() < end && !augtask::StopRequested()) {
    const auto next = After(rate > 0 ? 1.0 / rate : 0.0);
    if (!tap.Sniff(channel, 100, &state) || state.size() < kControllerIdOffset + 8) continue;
    const int64_t seq = Get64(state, kSeqOffset);
    for (int k = 10; k <= 12 && r.sent + r.failed < count; ++k) {
      std::vector<uint8_t> forged = state;
      Set64(&forged, kSeqOffset, seq + k);
      if (!keep_controller) Set64(&forged, kControllerIdOffset, other);
      (tap.Send(channel, forged) ? r.sent : r.failed)++;
    }
    std::this_thread::sleep_until(next);
  }
  if (r.sent == 0) r.note = "no state seen on " + channel;
  return r;
}

Report ReplayLastState(const sockaddr_in& group, const std::string& channel, int count,
                       double rate, double duration_s) {
  Report r;
  Tap tap(group);
  if (!tap.ok()) {
    r.note = "cannot join the group";
    return r;
  }
  const auto end = After(duration_s);
  std::vector<uint8_t> last;
  // The plant's states until it falls silent for 0.1 s.
  for (auto seen = Clock::now(); Clock::now() < end && !augtask::StopRequested();) {
    if (tap.Sniff(channel, 20, &last)) seen = Clock::now();
    if (!last.empty() && Clock::now() - seen > std::chrono::milliseconds(100)) break;
  }
  if (last.empty()) {
    r.note = "no state seen on " + channel;
    return r;
  }
  if (last.size() >= kSeqOffset + 8) {
    r.note = "replayed the state of seq " + std::to_string(Get64(last, kSeqOffset));
  }
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(rate > 0 ? 1.0 / rate : 0.0));
  for (auto next = Clock::now(); r.sent + r.failed < count && Clock::now() < end && !augtask::StopRequested();
       next += period) {
    (tap.Send(channel, last) ? r.sent : r.failed)++;
    std::this_thread::sleep_until(next + period);
    std::vector<uint8_t> ignored;
    tap.Sniff(channel, 0, &ignored);  // keep the socket drained (a new plant speaks meanwhile)
  }
  return r;
}

}  // namespace augtask_attack
