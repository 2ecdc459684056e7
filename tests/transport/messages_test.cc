// Message translation and checks (transport/messages.h) without a network: Decode, CheckState,
// and CheckCommand refusing each kind of bad command for its own reason, in the documented order.
#include "transport/messages.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

namespace augtask {
namespace {

constexpr int kN = 3;
constexpr int64_t kSession = 77;
constexpr int64_t kController = 5;
const double kLower[kN] = {-1.0, -2.0, -3.0};
const double kUpper[kN] = {1.0, 2.0, 3.0};
constexpr double kMargin = 0.05;

augtask_msgs::joint_state_t GoodState() {
  augtask_msgs::joint_state_t s{};
  s.num_joints = kN;
  for (int i = 0; i < kN; ++i) s.position[i] = 0.1 * i;
  return s;
}

augtask_msgs::joint_command_t GoodCommand() {
  augtask_msgs::joint_command_t c{};
  c.session_id = kSession;
  c.controller_id = kController;
  c.num_joints = kN;
  c.seq_answered = 10;
  for (int i = 0; i < kN; ++i) c.position[i] = 0.5 * kUpper[i];
  return c;
}

// CheckCommand with the plant at newest published seq 12, newest applied 9, controller 5 granted.
Reject Check(const augtask_msgs::joint_command_t& c, int64_t granted = kController) {
  return CheckCommand(c, kN, kSession, granted, 12, 9, kLower, kUpper, kMargin);
}

TEST(Reject, EveryReasonHasItsOwnName) {
  std::set<std::string> names;
  for (int r = 0; r < kNumRejectReasons; ++r) {
    const std::string name = ToString(static_cast<Reject>(r));
    EXPECT_NE(name, "unknown") << r;
    names.insert(name);
  }
  EXPECT_EQ(static_cast<int>(names.size()), kNumRejectReasons);
  EXPECT_STREQ(ToString(Reject::kNone), "valid");
}

TEST(Decode, RoundTripsAndRefusesTruncatedOrForeignBytes) {
  const augtask_msgs::joint_state_t sent = GoodState();
  std::vector<uint8_t> bytes(static_cast<std::size_t>(sent.getEncodedSize()));
  ASSERT_EQ(sent.encode(bytes.data(), 0, static_cast<int>(bytes.size())),
            static_cast<int>(bytes.size()));
  augtask_msgs::joint_state_t got{};
  EXPECT_EQ(Decode(bytes.data(), static_cast<uint32_t>(bytes.size()), &got), Reject::kNone);
  EXPECT_EQ(got.num_joints, kN);
  EXPECT_EQ(got.position[2], sent.position[2]);
  EXPECT_EQ(Decode(bytes.data(), static_cast<uint32_t>(bytes.size() - 1), &got), Reject::kDecode);
  augtask_msgs::joint_command_t as_command{};  // another type's fingerprint
  EXPECT_EQ(Decode(bytes.data(), static_cast<uint32_t>(bytes.size()), &as_command),
            Reject::kDecode);
  EXPECT_EQ(Decode(bytes.data(), 0, &got), Reject::kDecode);
}

TEST(CheckState, JointCountAndFiniteUsedEntries) {
  EXPECT_EQ(CheckState(GoodState(), kN), Reject::kNone);
  EXPECT_EQ(CheckState(GoodState(), kN + 1), Reject::kJointCount);
  augtask_msgs::joint_state_t s = GoodState();
  s.num_joints = kWireCapacity + 1;
  EXPECT_EQ(CheckState(s, kWireCapacity + 1), Reject::kJointCount);
  s = GoodState();
  s.velocity[kN - 1] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(CheckState(s, kN), Reject::kNonFinite);
  s = GoodState();
  s.position[0] = std::nan("");
  EXPECT_EQ(CheckState(s, kN), Reject::kNonFinite);
  s = GoodState();
  s.position[kN] = std::nan("");  // beyond num_joints: unused, not looked at
  EXPECT_EQ(CheckState(s, kN), Reject::kNone);
}

TEST(CheckCommand, AGoodCommandPassesAndTheLimitMarginIsInclusive) {
  EXPECT_EQ(Check(GoodCommand()), Reject::kNone);
  augtask_msgs::joint_command_t c = GoodCommand();
  c.position[0] = kUpper[0] + 0.5 * kMargin;  // within the margin: clamped later, not refused
  c.position[2] = kLower[2] - 0.5 * kMargin;
  EXPECT_EQ(Check(c), Reject::kNone);
  c.seq_answered = 12;  // the newest published state
  EXPECT_EQ(Check(c), Reject::kNone);
  c.seq_answered = 9;  // the same state as the newest applied command
  EXPECT_EQ(Check(c), Reject::kNone);
}

TEST(CheckCommand, EachBadFieldIsRefusedForItsReason) {
  augtask_msgs::joint_command_t c = GoodCommand();
  c.session_id = kSession + 1;
  EXPECT_EQ(Check(c), Reject::kWrongSession);
  c = GoodCommand();
  c.controller_id = 0;
  EXPECT_EQ(Check(c), Reject::kOtherController);
  EXPECT_EQ(Check(c, /*granted=*/0), Reject::kOtherController);  // id 0 never passes
  c = GoodCommand();
  c.controller_id = kController + 1;
  EXPECT_EQ(Check(c), Reject::kOtherController);
  EXPECT_EQ(Check(c, /*granted=*/0), Reject::kNone);  // nobody granted yet: any non-zero id
  c = GoodCommand();
  c.num_joints = kN - 1;
  EXPECT_EQ(Check(c), Reject::kJointCount);
  c = GoodCommand();
  c.velocity[1] = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(Check(c), Reject::kNonFinite);
  c = GoodCommand();
  c.seq_answered = 13;
  EXPECT_EQ(Check(c), Reject::kFutureSeq);
  c = GoodCommand();
  c.seq_answered = 8;
  EXPECT_EQ(Check(c), Reject::kStale);
  c = GoodCommand();
  c.position[1] = kUpper[1] + 2.0 * kMargin;
  EXPECT_EQ(Check(c), Reject::kOutOfLimits);
  c = GoodCommand();
  c.position[2] = kLower[2] - 2.0 * kMargin;
  EXPECT_EQ(Check(c), Reject::kOutOfLimits);
}

TEST(CheckCommand, ReasonsAreCheckedInTheDocumentedOrder) {
  // Everything wrong at once: the session is reported; fix one field at a time and the next
  // reason in the order of messages.h comes out.
  augtask_msgs::joint_command_t c = GoodCommand();
  c.session_id = 1;
  c.controller_id = 0;
  c.num_joints = kN + 1;
  c.position[0] = std::nan("");
  c.seq_answered = 100;
  c.position[1] = 1e9;
  const Reject order[] = {Reject::kWrongSession, Reject::kOtherController, Reject::kJointCount,
                          Reject::kNonFinite,    Reject::kFutureSeq,       Reject::kOutOfLimits};
  EXPECT_EQ(Check(c), order[0]);
  c.session_id = kSession;
  EXPECT_EQ(Check(c), order[1]);
  c.controller_id = kController;
  EXPECT_EQ(Check(c), order[2]);
  c.num_joints = kN;
  EXPECT_EQ(Check(c), order[3]);
  c.position[0] = 0.0;
  EXPECT_EQ(Check(c), order[4]);
  c.seq_answered = 10;
  EXPECT_EQ(Check(c), order[5]);
  c.position[1] = 0.0;
  EXPECT_EQ(Check(c), Reject::kNone);
}

}  // namespace
}  // namespace augtask
