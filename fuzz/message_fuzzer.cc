// libFuzzer target for the message validation path: decode + checks of every message type
// the processes receive. Built by scripts/fuzz with clang -fsanitize=fuzzer,address,undefined.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "transport/messages.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const double lower[augtask::kWireCapacity] = {-3, -3, -3, -3, -3, -3, -3, -3,
                                                       -3, -3, -3, -3, -3, -3, -3, -3};
  static const double upper[augtask::kWireCapacity] = {3, 3, 3, 3, 3, 3, 3, 3,
                                                       3, 3, 3, 3, 3, 3, 3, 3};
  const uint32_t n = static_cast<uint32_t>(size);
  augtask_msgs::joint_state_t state{};
  if (augtask::Decode(data, n, &state) == augtask::Reject::kNone) {
    (void)augtask::CheckState(state, 7);
  }
  augtask_msgs::joint_command_t command{};
  if (augtask::Decode(data, n, &command) == augtask::Reject::kNone) {
    (void)augtask::CheckCommand(command, 7, 42, 0, 1000, 10, lower, upper, 0.1);
  }
  // Random bytes rarely carry a valid type fingerprint, so also feed the checks arbitrary
  // field values directly, and through an encode/decode round trip.
  if (size >= 2 * sizeof(int64_t) + sizeof(int32_t)) {
    augtask_msgs::joint_command_t c{};
    std::memcpy(&c.seq_answered, data, sizeof(int64_t));
    std::memcpy(&c.session_id, data + 8, sizeof(int64_t));
    std::memcpy(&c.num_joints, data + 16, sizeof(int32_t));
    const size_t rest = size - 20;
    std::memcpy(c.position, data + 20, rest < sizeof(c.position) ? rest : sizeof(c.position));
    (void)augtask::CheckCommand(c, 7, 42, 5, 1000, 10, lower, upper, 0.1);
    uint8_t buf[2048];
    const int len = c.getEncodedSize();
    if (len <= static_cast<int>(sizeof buf) && c.encode(buf, 0, len) == len) {
      augtask_msgs::joint_command_t back{};
      if (augtask::Decode(buf, static_cast<uint32_t>(len), &back) != augtask::Reject::kNone) {
        __builtin_trap();  // a valid encoding must decode
      }
      (void)augtask::CheckCommand(back, 7, 42, 5, 1000, 10, lower, upper, 0.1);
    }
    augtask_msgs::joint_state_t s{};
    std::memcpy(&s.num_joints, data + 16, sizeof(int32_t));
    std::memcpy(s.position, data + 20, rest < sizeof(s.position) ? rest : sizeof(s.position));
    (void)augtask::CheckState(s, 7);
  }
  augtask_msgs::controller_status_t status{};
  (void)augtask::Decode(data, n, &status);
  augtask_msgs::plant_status_t plant{};
  (void)augtask::Decode(data, n, &plant);
  return 0;
}
