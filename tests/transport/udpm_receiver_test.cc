// The processes' own udpm receive path (transport/udpm_receiver.h, issue 24 item 3): exact
// channel dispatch, LCM fragments dropped unread, unknown channels not remembered, memory flat
// under a fragment bomb that writes every page and under 10^5 distinct channel names. Real
// multicast on loopback, datagrams written here with plain sendto (LCM ports 8220-8223).
#include "transport/udpm_receiver.h"
#include "transport/timing_stats.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace augtask {
namespace {

// Under ASan the sender's freed buffers sit in its quarantine: the process's RSS is not ours to
// bound there (the normal build checks it; the drops and counts are checked in both).
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kUnderSanitizer = true;
#else
constexpr bool kUnderSanitizer = false;
#endif

// A sender on loopback (TTL 0) to the group 239.255.76.67:port.
class Sender {
 public:
  explicit Sender(int port) {
    fd_ = socket(AF_INET, SOCK_DGRAM, 0);
    const unsigned char ttl = 0;
    in_addr lo{};
    lo.s_addr = htonl(INADDR_LOOPBACK);
    setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl);
    setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_IF, &lo, sizeof lo);
    to_.sin_family = AF_INET;
    to_.sin_port = htons(static_cast<uint16_t>(port));
    inet_pton(AF_INET, "239.255.76.67", &to_.sin_addr);
  }
  ~Sender() { close(fd_); }
  bool Send(const std::vector<uint8_t>& b) {
    return sendto(fd_, b.data(), b.size(), 0, reinterpret_cast<const sockaddr*>(&to_),
                  sizeof to_) == static_cast<ssize_t>(b.size());
  }

 private:
  int fd_ = -1;
  sockaddr_in to_{};
};

void Put32(std::vector<uint8_t>* b, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) b->push_back(static_cast<uint8_t>(v >> s));
}

std::vector<uint8_t> Short(const std::string& channel, const std::string& payload) {
  std::vector<uint8_t> b;
  Put32(&b, 0x4c433032);
  Put32(&b, 7);
  b.insert(b.end(), channel.begin(), channel.end());
  b.push_back(0);
  b.insert(b.end(), payload.begin(), payload.end());
  return b;
}

// An LC03 fragment of message `seq` (msg_size bytes) at `offset`, `bytes` of payload.
std::vector<uint8_t> Fragment(uint32_t seq, uint32_t msg_size, uint32_t offset, uint16_t no,
                              uint16_t count, const std::string& channel, int bytes) {
  std::vector<uint8_t> b;
  Put32(&b, 0x4c433033);
  Put32(&b, seq);
  Put32(&b, msg_size);
  Put32(&b, offset);
  b.push_back(static_cast<uint8_t>(no >> 8));
  b.push_back(static_cast<uint8_t>(no));
  b.push_back(static_cast<uint8_t>(count >> 8));
  b.push_back(static_cast<uint8_t>(count));
  if (no == 0) {
    b.insert(b.end(), channel.begin(), channel.end());
    b.push_back(0);
  }
  b.resize(b.size() + static_cast<size_t>(bytes), 0x5a);
  return b;
}

struct Seen {
  int count = 0;
  std::string channel, payload;
  int64_t recv_utime = 0;
};
void Keep(const lcm_recv_buf_t* rbuf, const char* channel, void* user) {
  auto* s = static_cast<Seen*>(user);
  ++s->count;
  s->channel = channel;
  s->payload.assign(static_cast<const char*>(rbuf->data), rbuf->data_size);
  s->recv_utime = rbuf->recv_utime;
}

// Drains until `datagrams` have been read or 2 s pass with nothing more.
int64_t DrainAll(UdpmReceiver* r, int64_t datagrams) {
  int64_t read = 0;
  while (read < datagrams) {
    pollfd p{r->fd(), POLLIN, 0};
    if (poll(&p, 1, 2000) <= 0) break;
    int got = 0;
    r->Drain(1 << 20, 1 << 20, &got);
    read += got;
  }
  return read;
}

// A receiver on `port` subscribed to rx_test/state (into `seen`), drained empty.
std::unique_ptr<UdpmReceiver> Receiver(int port, Seen* seen) {
  auto r = std::make_unique<UdpmReceiver>("udpm://239.255.76.67:" + std::to_string(port) +
                                          "?ttl=0&recv_buf_size=4194304");
  r->Subscribe("rx_test/state", &Keep, seen, nullptr);
  DrainAll(r.get(), 0);
  return r;
}

int64_t RssKb();

// A receiver on `port` (rx_test/state into `seen`), a sender to it, and VmRSS once drained.
struct Rig {
  explicit Rig(int port) : rx(Receiver(port, &seen)), send(port), rss0(RssKb()) {}
  Seen seen;
  std::unique_ptr<UdpmReceiver> rx;
  Sender send;
  int64_t rss0;
};

int64_t RssKb() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stoll(line.substr(6));
  }
  return -1;
}

TEST(UdpmReceiver, DispatchesExactlyTheSubscribedChannels) {
  UdpmReceiver r("udpm://239.255.76.67:8220?ttl=0");
  Seen state, command;
  r.Subscribe("rx_test/state", &Keep, &state, nullptr);
  r.Subscribe("rx_test/command", &Keep, &command, nullptr);
  Sender s(8220);
  ASSERT_TRUE(s.Send(Short("rx_test/state", "hello")));
  ASSERT_TRUE(s.Send(Short("rx_test/statex", "prefix is not enough")));
  ASSERT_TRUE(s.Send(Short("rx_test/.*", "not a regex")));
  ASSERT_TRUE(s.Send(Short("rx_test/command", "")));
  EXPECT_EQ(DrainAll(&r, 4), 4);
  EXPECT_EQ(state.count, 1);
  EXPECT_EQ(state.channel, "rx_test/state");
  EXPECT_EQ(state.payload, "hello");
  EXPECT_EQ(command.count, 1);
  EXPECT_EQ(command.payload, "");
  EXPECT_EQ(r.drops().other_channel, 2);
  EXPECT_EQ(r.received(), 2);
}

TEST(UdpmReceiver, MalformedDatagramsAreDroppedAndCounted) {
  UdpmReceiver r("udpm://239.255.76.67:8221?ttl=0");
  Seen seen;
  r.Subscribe("rx_test/state", &Keep, &seen, nullptr);
  Sender s(8221);
  std::vector<uint8_t> no_nul;
  Put32(&no_nul, 0x4c433032);
  Put32(&no_nul, 1);
  no_nul.resize(no_nul.size() + 200, 'a');  // a channel without its NUL (longer than 63 too)
  ASSERT_TRUE(s.Send(no_nul));
  ASSERT_TRUE(s.Send({1, 2, 3}));                  // shorter than the header
  ASSERT_TRUE(s.Send(std::vector<uint8_t>(100, 0)));  // no magic
  std::vector<uint8_t> truncated = Short("rx_test/state", "");
  truncated.pop_back();  // the NUL gone: the channel runs to the end
  ASSERT_TRUE(s.Send(truncated));
  EXPECT_EQ(DrainAll(&r, 4), 4);
  EXPECT_EQ(r.drops().malformed, 4);
  EXPECT_EQ(seen.count, 0);
}

// The bomb: a 16 MB message on a subscribed channel sent whole, fragment by fragment,
// so that a reassembling receiver writes every page (LCM: +260 MB per process for 256 MB);
// and first fragments of 256 MB messages. Nothing is reassembled or dispatched; memory flat.
TEST(UdpmReceiver, FragmentsAreDroppedUnreadAndMemoryStaysFlat) {
  Rig rig(8222);
  constexpr uint32_t kMsg = 16u << 20;
  constexpr int kPiece = 60000;
  const uint16_t pieces = static_cast<uint16_t>((kMsg + kPiece - 1) / kPiece);
  int64_t sent = 0, read = 0;
  for (uint32_t off = 0, no = 0; off < kMsg; off += kPiece, ++no) {
    const int bytes = static_cast<int>(std::min<uint32_t>(kPiece, kMsg - off));
    sent += rig.send.Send(Fragment(1, kMsg, off, static_cast<uint16_t>(no), pieces, "rx_test/state", bytes));
    if (no % 16 == 15) read += DrainAll(rig.rx.get(), 1);  // keep the socket buffer from overflowing
  }
  for (uint32_t i = 0; i < 50; ++i) {
    sent += rig.send.Send(Fragment(100 + i, 1u << 28, 0, 0, 65535, "rx_test/state", 1400));
  }
  read += DrainAll(rig.rx.get(), sent - read);
  EXPECT_GT(read, 0);
  EXPECT_EQ(rig.rx->drops().fragments, read);
  EXPECT_EQ(rig.seen.count, 0);
  if (!kUnderSanitizer) {
    EXPECT_LT(RssKb() - rig.rss0, 1024) << "kB grown";
  }
}

int64_t WallUs() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000 + ts.tv_nsec / 1000;
}

// recv_utime is when the datagram arrived (the kernel's timestamp, taken within the send on
// loopback), not when it was read: a receiver that did not run for a while still knows when
// each queued state came.
TEST(UdpmReceiver, ReceiveTimeIsTheArrivalNotTheRead) {
  Rig rig(8224);
  const int64_t before = WallUs();
  ASSERT_TRUE(rig.send.Send(Short("rx_test/state", "queued")));
  const int64_t after = WallUs();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const int64_t read_from = WallUs();
  EXPECT_EQ(DrainAll(rig.rx.get(), 1), 1);
  ASSERT_EQ(rig.seen.count, 1);
  EXPECT_GE(rig.seen.recv_utime, before - 1);
  EXPECT_LE(rig.seen.recv_utime, after + 1);
  EXPECT_LT(rig.seen.recv_utime, read_from);
  // On CLOCK_MONOTONIC: as long ago as it arrived.
  const int64_t now = MonotonicNs();
  EXPECT_LE(ArrivalMonotonicNs(rig.seen.recv_utime, now), now - 100000000 + 2000000);
  EXPECT_EQ(ArrivalMonotonicNs(WallUs() + 1000000, now), now);  // never later than now
}

TEST(UdpmReceiver, DistinctChannelNamesAreNotRemembered) {
  Rig rig(8223);
  int64_t read = 0;
  constexpr int kNames = 100000;
  for (int i = 0; i < kNames; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "rx_test/junk%d", i);
    rig.send.Send(Short(name, "x"));
    if (i % 200 == 199) read += DrainAll(rig.rx.get(), 1);
  }
  read += DrainAll(rig.rx.get(), 1);
  EXPECT_GT(read, kNames / 2);
  EXPECT_EQ(rig.rx->drops().other_channel, read);
  if (!kUnderSanitizer) {
    EXPECT_LT(RssKb() - rig.rss0, 1024) << "kB grown";
  }
  // The subscribed channel still works afterwards.
  ASSERT_TRUE(rig.send.Send(Short("rx_test/state", "still here")));
  DrainAll(rig.rx.get(), 1);
  EXPECT_EQ(rig.seen.payload, "still here");
}

TEST(UdpmReceiver, BadUrlsAreNamedErrors) {
  for (const char* url : {"udpm://10.0.0.1:7667", "udpm://239.255.76.67:99999", "tcpq://x",
                          "udpm://239.255.76.67:x"}) {
    try {
      UdpmReceiver r(url);
      ADD_FAILURE() << url << " accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(url), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace augtask
