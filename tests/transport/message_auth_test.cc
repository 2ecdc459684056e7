// Authentication of states and commands (transport/message_auth.h) without LCM: the tag covers
// every byte of the encoding, a wrong key or a changed byte fails, no key checks nothing, and
// the key file is refused with a clear message when missing, short, long, zero or readable
// by other users.
#include "transport/message_auth.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "config/scenario.h"
#include "transport/messages.h"

namespace augtask {
namespace {

const uint8_t kKey[kAuthKeyBytes] = {1,  2,  3,  4,  5,  6,  7,  8,  9,  10, 11,
                                     12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22,
                                     23, 24, 25, 26, 27, 28, 29, 30, 31, 32};

augtask_msgs::joint_state_t MakeState() {
  augtask_msgs::joint_state_t s{};
  s.seq = 1234;
  s.session_id = 987654321;
  s.controller_id = 55;
  s.num_joints = 7;
  for (int i = 0; i < 7; ++i) s.position[i] = 0.1 * i;
  return s;
}

augtask_msgs::joint_command_t MakeCommand() {
  augtask_msgs::joint_command_t c{};
  c.seq_answered = 1234;
  c.session_id = 987654321;
  c.controller_id = 55;
  c.num_joints = 7;
  for (int i = 0; i < 7; ++i) c.position[i] = -0.1 * i;
  return c;
}

template <typename Msg>
std::vector<uint8_t> Encode(const Msg& m) {
  std::vector<uint8_t> buf(m.getEncodedSize());
  EXPECT_EQ(m.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  return buf;
}

// The tag field is the last field of both messages: the signer writes the last 32 bytes.
TEST(MessageAuth, TheTagFieldIsTheEncodingsLast32Bytes) {
  augtask_msgs::joint_state_t s = MakeState();
  std::memset(s.auth_tag, 0xab, sizeof s.auth_tag);
  std::vector<uint8_t> buf = Encode(s);
  for (std::size_t i = buf.size() - kAuthTagBytes; i < buf.size(); ++i) EXPECT_EQ(buf[i], 0xab);
  augtask_msgs::joint_command_t c = MakeCommand();
  std::memset(c.auth_tag, 0xcd, sizeof c.auth_tag);
  buf = Encode(c);
  for (std::size_t i = buf.size() - kAuthTagBytes; i < buf.size(); ++i) EXPECT_EQ(buf[i], 0xcd);
}

template <typename Msg>
void ExpectEveryByteCovered(const Msg& m) {
  const MessageAuth auth = MessageAuth::FromKey(kKey);
  std::vector<uint8_t> buf = Encode(m);
  auth.Sign(buf.data(), static_cast<int>(buf.size()));
  uint8_t scratch[kMaxMessageBytes];
  ASSERT_TRUE(auth.Verify(buf.data(), static_cast<uint32_t>(buf.size()), scratch, sizeof scratch));
  // The signed message decodes, with the tag in its field.
  Msg back{};
  ASSERT_EQ(Decode(buf.data(), static_cast<uint32_t>(buf.size()), &back), Reject::kNone);
  EXPECT_FALSE(
      std::all_of(back.auth_tag, back.auth_tag + kAuthTagBytes, [](uint8_t b) { return b == 0; }));
  for (std::size_t i = 0; i < buf.size(); ++i) {
    std::vector<uint8_t> bad = buf;
    bad[i] ^= 0x01;
    EXPECT_FALSE(
        auth.Verify(bad.data(), static_cast<uint32_t>(bad.size()), scratch, sizeof scratch))
        << "byte " << i << " of " << buf.size() << " is not covered";
  }
  uint8_t other_key[kAuthKeyBytes];
  std::memcpy(other_key, kKey, sizeof other_key);
  other_key[0] ^= 0x80;
  EXPECT_FALSE(MessageAuth::FromKey(other_key).Verify(buf.data(), static_cast<uint32_t>(buf.size()),
                                                      scratch, sizeof scratch));
  // Unsigned (tag zero) fails with a key.
  const std::vector<uint8_t> plain = Encode(m);
  EXPECT_FALSE(
      auth.Verify(plain.data(), static_cast<uint32_t>(plain.size()), scratch, sizeof scratch));
  // Too short, or larger than the scratch buffer: false, no overrun.
  EXPECT_FALSE(auth.Verify(buf.data(), kAuthTagBytes - 1, scratch, sizeof scratch));
  EXPECT_FALSE(auth.Verify(buf.data(), static_cast<uint32_t>(buf.size()), scratch, 16));
}

// The tag is libsodium's crypto_auth (HMAC-SHA-512-256) of the encoding with the tag zeroed:
// anyone with the key and libsodium can check it.
TEST(MessageAuth, TheTagIsCryptoAuthOfTheEncodingWithTheTagZeroed) {
  std::vector<uint8_t> buf = Encode(MakeState());
  uint8_t want[kAuthTagBytes];
  crypto_auth(want, buf.data(), buf.size(), kKey);
  MessageAuth::FromKey(kKey).Sign(buf.data(), static_cast<int>(buf.size()));
  EXPECT_EQ(std::memcmp(buf.data() + buf.size() - kAuthTagBytes, want, kAuthTagBytes), 0);
}

TEST(MessageAuth, EveryByteOfAStateIsCovered) { ExpectEveryByteCovered(MakeState()); }
TEST(MessageAuth, EveryByteOfACommandIsCovered) { ExpectEveryByteCovered(MakeCommand()); }

TEST(MessageAuth, WithoutAKeyNothingIsSignedOrChecked) {
  const MessageAuth none;
  EXPECT_FALSE(none.enabled());
  std::vector<uint8_t> buf = Encode(MakeState());
  const std::vector<uint8_t> before = buf;
  none.Sign(buf.data(), static_cast<int>(buf.size()));
  EXPECT_EQ(buf, before);
  uint8_t scratch[kMaxMessageBytes];
  EXPECT_TRUE(none.Verify(buf.data(), static_cast<uint32_t>(buf.size()), scratch, sizeof scratch));
}

std::string WriteKeyFile(const std::string& name, const std::string& bytes, mode_t mode) {
  const std::string path = ::testing::TempDir() + "message_auth_test_" + name;
  std::remove(path.c_str());
  std::ofstream(path, std::ios::binary) << bytes;
  EXPECT_EQ(::chmod(path.c_str(), mode), 0);
  return path;
}

void ExpectKeyError(const std::string& path, const std::string& part) {
  try {
    MessageAuth::FromKeyFile(path);
    FAIL() << "no error for " << path;
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(part), std::string::npos) << msg;
    EXPECT_NE(msg.find("head -c 32 /dev/urandom"), std::string::npos) << msg;
  }
}

TEST(MessageAuth, KeyFileLoadsAndSignsLikeTheSameKey) {
  const std::string path =
      WriteKeyFile("good", std::string(reinterpret_cast<const char*>(kKey), 32), 0600);
  const MessageAuth from_file = MessageAuth::FromKeyFile(path);
  EXPECT_TRUE(from_file.enabled());
  std::vector<uint8_t> buf = Encode(MakeCommand());
  from_file.Sign(buf.data(), static_cast<int>(buf.size()));
  uint8_t scratch[kMaxMessageBytes];
  EXPECT_TRUE(MessageAuth::FromKey(kKey).Verify(buf.data(), static_cast<uint32_t>(buf.size()),
                                                scratch, sizeof scratch));
}

TEST(MessageAuth, BadKeyFilesAreClearErrors) {
  ExpectKeyError(::testing::TempDir() + "message_auth_test_missing", "cannot open");
  ExpectKeyError(WriteKeyFile("short", std::string(31, 'k'), 0600), "is 31 bytes long");
  ExpectKeyError(WriteKeyFile("empty", "", 0600), "is 0 bytes long");
  ExpectKeyError(WriteKeyFile("long", std::string(33, 'k'), 0600), "longer than 32 bytes");
  ExpectKeyError(WriteKeyFile("world", std::string(32, 'k'), 0644), "permissions 0644");
  ExpectKeyError(WriteKeyFile("world_writable", std::string(32, 'k'), 0602), "permissions 0602");
  ExpectKeyError(WriteKeyFile("zero", std::string(32, '\0'), 0600), "zero");
  ExpectKeyError(::testing::TempDir(), "not a regular file");
  // Owner only (issue 24): the group may not read or write it either.
  ExpectKeyError(WriteKeyFile("group_readable", std::string(32, 'k'), 0640), "permissions 0640");
  ExpectKeyError(WriteKeyFile("group_writable", std::string(32, 'k'), 0660), "permissions 0660");
  EXPECT_TRUE(MessageAuth::FromKeyFile(WriteKeyFile("owner_read_only", std::string(32, 'k'), 0400))
                  .enabled());
  // A FIFO and a device are refused at once (no writer: a blocking open would wait forever).
  const std::string fifo = ::testing::TempDir() + "message_auth_test_fifo";
  std::remove(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  ExpectKeyError(fifo, "is a FIFO (named pipe), not a regular file");
  ExpectKeyError("/dev/zero", "is a character device, not a regular file");
  std::remove(fifo.c_str());
}

// The scenario names the key file as lcm.auth_key_file, relative to the scenario's folder.
TEST(MessageAuth, TheScenarioNamesTheKeyFileRelativeToItsFolder) {
  std::ifstream in(std::string(AUGTASK_SOURCE_DIR) + "/scenarios/puma7_artificial.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string from = "  channel_prefix: \"augtask/\"\n";
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.insert(at + from.size(), "  auth_key_file: keys/augtask.key\n");
  const std::string models = "../models/";
  text.replace(text.find(models), models.size(), std::string(AUGTASK_SOURCE_DIR) + "/models/");
  const std::string path = ::testing::TempDir() + "message_auth_test_scenario.yaml";
  std::ofstream(path) << text;
  const Scenario s = LoadScenario(path);
  EXPECT_EQ(s.auth_key_file, path.substr(0, path.rfind('/')) + "/keys/augtask.key");
  const Scenario plain =
      LoadScenario(std::string(AUGTASK_SOURCE_DIR) + "/scenarios/puma7_artificial.yaml");
  EXPECT_EQ(plain.auth_key_file, "");
}

}  // namespace
}  // namespace augtask
