// LoopPublisher (transport/loop_publisher.h) over LCM's in-process memq:// provider (no
// network): Signed() tags with the key so that the peer's Verify() accepts it, Unsigned() and a
// publisher without a key leave the tag zero, and a key-less peer accepts both.
#include "transport/loop_publisher.h"

#include <gtest/gtest.h>

#include <augtask_msgs/joint_state_t.hpp>
#include <cstring>
#include <vector>

namespace augtask {
namespace {

struct Inbox {
  std::vector<std::vector<uint8_t>> messages;
  static void On(const lcm_recv_buf_t* buffer, const char*, void* user) {
    const auto* data = static_cast<const uint8_t*>(buffer->data);
    static_cast<Inbox*>(user)->messages.emplace_back(data, data + buffer->data_size);
  }
};

augtask_msgs::joint_state_t State() {
  augtask_msgs::joint_state_t s{};
  s.num_joints = 2;
  s.seq = 42;
  s.position[1] = 0.5;
  return s;
}

bool TagIsZero(const std::vector<uint8_t>& m) {
  for (std::size_t i = m.size() - kAuthTagBytes; i < m.size(); ++i) {
    if (m[i] != 0) return false;
  }
  return true;
}

TEST(LoopPublisher, SignedCarriesTheKeysTagUnsignedAndKeylessDoNot) {
  LcmBus bus("memq://");
  Inbox inbox;
  bus.Subscribe("pub_test/state", &Inbox::On, &inbox);
  uint8_t key[kAuthKeyBytes];
  for (int i = 0; i < kAuthKeyBytes; ++i) key[i] = static_cast<uint8_t>(i + 1);
  const MessageAuth auth = MessageAuth::FromKey(key);

  LoopPublisher keyless(bus);
  LoopPublisher keyed(bus);
  keyed.set_auth(auth);
  ASSERT_TRUE(keyed.Signed("pub_test/state", State()));
  ASSERT_TRUE(keyed.Unsigned("pub_test/state", State()));
  ASSERT_TRUE(keyless.Signed("pub_test/state", State()));
  while (bus.Drain() > 0) {
  }
  ASSERT_EQ(inbox.messages.size(), 3u);

  uint8_t scratch[kMaxMessageBytes];
  const MessageAuth no_key;
  for (const auto& m : inbox.messages) {
    augtask_msgs::joint_state_t got{};
    ASSERT_EQ(got.decode(m.data(), 0, static_cast<int>(m.size())), static_cast<int>(m.size()));
    EXPECT_EQ(got.seq, 42);
    EXPECT_TRUE(no_key.Verify(m.data(), static_cast<uint32_t>(m.size()), scratch, sizeof scratch));
  }
  EXPECT_FALSE(TagIsZero(inbox.messages[0]));
  EXPECT_TRUE(auth.Verify(inbox.messages[0].data(), static_cast<uint32_t>(inbox.messages[0].size()),
                          scratch, sizeof scratch));
  for (int i : {1, 2}) {
    EXPECT_TRUE(TagIsZero(inbox.messages[i])) << i;
    EXPECT_FALSE(auth.Verify(inbox.messages[i].data(),
                             static_cast<uint32_t>(inbox.messages[i].size()), scratch,
                             sizeof scratch))
        << i;
  }
}

}  // namespace
}  // namespace augtask
