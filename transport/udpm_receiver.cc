#include "transport/udpm_receiver.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <sys/uio.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>

namespace augtask {
namespace {

constexpr uint32_t kMagicShort = 0x4c433032;  // "LC02"
constexpr uint32_t kMagicLong = 0x4c433033;   // "LC03"
constexpr int kShortHeaderBytes = 8;          // magic, sequence number

uint32_t Get32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) << 24 | static_cast<uint32_t>(p[1]) << 16 |
         static_cast<uint32_t>(p[2]) << 8 | p[3];
}

int64_t WallUs() {
  timeval tv{};
  gettimeofday(&tv, nullptr);
  return static_cast<int64_t>(tv.tv_sec) * 1000000 + tv.tv_usec;
}

[[noreturn]] void Fail(const std::string& url, const std::string& what) {
  throw std::runtime_error("LCM URL '" + url + "': " + what);
}

}  // namespace

UdpmAddress ParseUdpmUrl(const std::string& url) {
  UdpmAddress a;
  std::string host = "239.255.76.67", rest = url;
  int port = 7667;
  if (!url.empty()) {
    const std::string scheme = "udpm://";
    if (url.rfind(scheme, 0) != 0) Fail(url, "not a udpm:// URL");
    rest = url.substr(scheme.size());
    const auto q = rest.find('?');
    const std::string hostport = rest.substr(0, q);
    std::string options = q == std::string::npos ? "" : rest.substr(q + 1);
    if (!hostport.empty()) {
      const auto colon = hostport.find(':');
      host = hostport.substr(0, colon);
      if (colon != std::string::npos) {
        try {
          port = std::stoi(hostport.substr(colon + 1));
        } catch (const std::exception&) {
          Fail(url, "bad port");
        }
      }
    }
    for (std::size_t start = 0; start <= options.size() && !options.empty();) {
      const auto end = options.find('&', start);
      const std::string kv = options.substr(start, end - start);
      if (kv.rfind("recv_buf_size=", 0) == 0) {
        try {
          a.recv_buf_size = std::stoi(kv.substr(14));
        } catch (const std::exception&) {
          Fail(url, "bad recv_buf_size");
        }
      }
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
  in_addr group{};
  if (inet_pton(AF_INET, host.c_str(), &group) != 1 || !IN_MULTICAST(ntohl(group.s_addr))) {
    Fail(url, "'" + host + "' is not an IPv4 multicast group");
  }
  if (port <= 0 || port > 65535) Fail(url, "port out of range");
  a.group = ntohl(group.s_addr);
  a.port = static_cast<uint16_t>(port);
  return a;
}

UdpmReceiver::UdpmReceiver(const std::string& url, int buffer_bytes) {
  UdpmAddress a = ParseUdpmUrl(url);
  if (a.recv_buf_size <= 0) a.recv_buf_size = buffer_bytes;
  fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd_ < 0) Fail(url, std::string("socket: ") + std::strerror(errno));
  const int one = 1;
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(a.group);  // as LCM binds: only the group's datagrams
  addr.sin_port = htons(a.port);
  ip_mreq mreq{};
  mreq.imr_multiaddr.s_addr = htonl(a.group);
  mreq.imr_interface.s_addr = htonl(INADDR_ANY);
  const char* step = nullptr;
  if (setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one) != 0) step = "SO_REUSEADDR";
  if (!step && a.recv_buf_size > 0 &&
      setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &a.recv_buf_size, sizeof a.recv_buf_size) != 0) {
    step = "SO_RCVBUF";
  }
  // The kernel's arrival time of each datagram (recv_utime): a receiver that was not running
  // for a while judges what came meanwhile by when it came, not by when it was read.
  if (!step && setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMPNS, &one, sizeof one) != 0) {
    step = "SO_TIMESTAMPNS";
  }
  if (!step && bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) step = "bind";
  if (!step && setsockopt(fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &mreq, sizeof mreq) != 0) {
    step = "IP_ADD_MEMBERSHIP (no multicast route? try 'ip route add 224.0.0.0/4 dev lo')";
  }
  if (step) {
    const int err = errno;
    close(fd_);
    Fail(url, std::string(step) + ": " + std::strerror(err));
  }
  socklen_t len = sizeof kernel_buffer_bytes_;
  getsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &kernel_buffer_bytes_, &len);
}

UdpmReceiver::~UdpmReceiver() {
  if (fd_ >= 0) close(fd_);
}

void UdpmReceiver::Subscribe(const std::string& channel, lcm_msg_handler_t handler, void* user,
                             lcm_t* lcm) {
  if (num_subscriptions_ >= kMaxSubscriptions) {
    throw std::runtime_error("cannot subscribe to '" + channel + "': more than " +
                             std::to_string(kMaxSubscriptions) + " channels");
  }
  if (channel.empty() || channel.size() > static_cast<std::size_t>(kMaxChannelBytes)) {
    throw std::runtime_error("cannot subscribe to '" + channel + "': a channel name is 1 to " +
                             std::to_string(kMaxChannelBytes) + " bytes");
  }
  Subscription& s = subscriptions_[num_subscriptions_++];
  std::memcpy(s.channel, channel.c_str(), channel.size() + 1);
  s.handler = handler;
  s.user = user;
  lcm_ = lcm;
}

// One datagram of `size` bytes in buffer_: dispatched or dropped (counted).
void UdpmReceiver::Handle(int size) noexcept {
  if (size < kShortHeaderBytes) {
    ++drops_.malformed;
    return;
  }
  const uint32_t magic = Get32(buffer_);
  if (magic == kMagicLong) {
    ++drops_.fragments;
    return;
  }
  if (magic != kMagicShort) {
    ++drops_.malformed;
    return;
  }
  const char* channel = reinterpret_cast<const char*>(buffer_ + kShortHeaderBytes);
  const int room = size - kShortHeaderBytes;
  const void* nul = std::memchr(channel, 0, static_cast<std::size_t>(
                                               room < kMaxChannelBytes + 1 ? room : kMaxChannelBytes + 1));
  if (nul == nullptr) {
    ++drops_.malformed;
    return;
  }
  const int channel_bytes = static_cast<int>(static_cast<const char*>(nul) - channel) + 1;
  for (int i = 0; i < num_subscriptions_; ++i) {
    const Subscription& s = subscriptions_[i];
    if (std::memcmp(s.channel, channel, static_cast<std::size_t>(channel_bytes)) != 0) continue;
    lcm_recv_buf_t rbuf{};
    rbuf.data = buffer_ + kShortHeaderBytes + channel_bytes;
    rbuf.data_size = static_cast<uint32_t>(room - channel_bytes);
    rbuf.recv_utime = arrival_us_;
    rbuf.lcm = lcm_;
    s.handler(&rbuf, channel, s.user);
    ++received_;
    return;
  }
  ++drops_.other_channel;
}

int UdpmReceiver::Drain(int max_messages, int max_datagrams, int* datagrams) noexcept {
  int handled = 0, read = 0;
  while (handled < max_messages && read < max_datagrams) {
    iovec iov{buffer_, sizeof buffer_};
    msghdr msg{};
    msg.msg_iov = &iov;
    msg.msg_iovlen = 1;
    msg.msg_control = control_;
    msg.msg_controllen = sizeof control_;
    const ssize_t got = recvmsg(fd_, &msg, MSG_DONTWAIT);
    if (got < 0) {
      if (errno == EINTR) continue;
      break;  // EAGAIN: nothing more queued
    }
    ++read;
    arrival_us_ = -1;
    for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
      if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
        timespec ts{};
        std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
        arrival_us_ = static_cast<int64_t>(ts.tv_sec) * 1000000 + ts.tv_nsec / 1000;
      }
    }
    if (arrival_us_ < 0) arrival_us_ = WallUs();  // no timestamp: the read time
    const int64_t before = received_;
    Handle(static_cast<int>(got));
    handled += static_cast<int>(received_ - before);
  }
  if (datagrams != nullptr) *datagrams = read;
  return handled;
}

int64_t ArrivalMonotonicNs(int64_t recv_utime, int64_t now_monotonic_ns) noexcept {
  const int64_t age_ns = (WallUs() - recv_utime) * 1000;
  return age_ns > 0 ? now_monotonic_ns - age_ns : now_monotonic_ns;
}

}  // namespace augtask
