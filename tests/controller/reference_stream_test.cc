// The live reference (reference_t): every check of a received message, the rate limit, the
// hold when the stream goes stale, and no allocation on the receive and tick paths.
#include "controller/reference_stream.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#ifdef AUGTASK_MALLOC_COUNTER
#include "tests/common/malloc_counter.h"
#endif

namespace augtask {
namespace {

constexpr int64_t kSession = 777;
constexpr int64_t kPublisher = 4242;
constexpr int64_t kMs = 1000000;  // ns
constexpr double kPeriod = 0.001;

// Three task rows; the stream drives rows 2 and 0 (in that order), 0.5 units/s at most, within
// ±0.2 of the initial values (1.0, 2.0, 3.0).
ReferenceStreamSpec Spec() {
  ReferenceStreamSpec s;
  s.enabled = true;
  s.rows = {2, 0};
  s.publisher_id = kPublisher;
  s.timeout = 0.1;
  s.extrapolate = 0.05;
  s.max_rate = {0.5, 0.5};
  s.max_offset = {0.2, 0.2};
  return s;
}

VectorX Initial() { return (VectorX(3) << 1.0, 2.0, 3.0).finished(); }

augtask_msgs::reference_t Message(int64_t seq, double v0, double v1) {
  augtask_msgs::reference_t m{};
  m.publisher_id = kPublisher;
  m.seq = seq;
  m.num_rows = 2;
  m.value[0] = v0;
  m.value[1] = v1;
  return m;
}

// Encodes (and signs, with a key) m; offers it at now_ns.
ReferenceReject Offer(ReferenceStream* stream, const augtask_msgs::reference_t& m, int64_t now_ns,
                      const MessageAuth& auth = MessageAuth()) {
  std::vector<uint8_t> buf(m.getEncodedSize());
  m.encode(buf.data(), 0, static_cast<int>(buf.size()));
  auth.Sign(buf.data(), static_cast<int>(buf.size()));
  return stream->Offer(buf.data(), static_cast<uint32_t>(buf.size()), now_ns);
}

ReferenceSample ScenarioSample() { return ReferenceSample{Initial(), VectorX::Zero(3)}; }

TEST(ReferenceStream, EveryBadMessageIsRejectedAndCountedByReason) {
  ReferenceStream stream(Spec(), MessageAuth());
  EXPECT_EQ(Offer(&stream, Message(1, 3.1, 1.1), 0), ReferenceReject::kNotBound);
  stream.Reset(Initial(), kSession);
  const uint8_t garbage[7] = {1, 2, 3, 4, 5, 6, 7};
  EXPECT_EQ(stream.Offer(garbage, sizeof garbage, 0), ReferenceReject::kDecode);
  auto m = Message(1, 3.1, 1.1);
  m.publisher_id = 99;
  EXPECT_EQ(Offer(&stream, m, 0), ReferenceReject::kWrongSource);
  m.session_id = kSession;  // another publisher naming the bound plant run: accepted below
  m.num_rows = 3;
  EXPECT_EQ(Offer(&stream, m, 0), ReferenceReject::kRowCount);
  m = Message(1, 3.1, 1.1);
  m.has_rate = 2;
  EXPECT_EQ(Offer(&stream, m, 0), ReferenceReject::kRowCount);
  m = Message(1, std::numeric_limits<double>::quiet_NaN(), 1.1);
  EXPECT_EQ(Offer(&stream, m, 0), ReferenceReject::kNonFinite);
  m = Message(1, 3.1, 1.1);
  m.has_rate = 1;
  m.rate[1] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(Offer(&stream, m, 0), ReferenceReject::kNonFinite);
  m.rate[1] = 0.51;
  EXPECT_EQ(Offer(&stream, m, 0), ReferenceReject::kRateTooHigh);
  m = Message(1, 3.21, 1.1);  // row 2 starts at 3.0: 0.21 > max_offset
  EXPECT_EQ(Offer(&stream, m, 0), ReferenceReject::kOutOfBounds);
  m = Message(1, 3.1, 0.79);
  EXPECT_EQ(Offer(&stream, m, 0), ReferenceReject::kOutOfBounds);
  EXPECT_EQ(stream.accepted(), 0);

  EXPECT_EQ(Offer(&stream, Message(5, 3.1, 1.1), 0), ReferenceReject::kNone);
  EXPECT_EQ(Offer(&stream, Message(5, 3.1, 1.1), 0), ReferenceReject::kOldSeq) << "a replay";
  EXPECT_EQ(Offer(&stream, Message(4, 3.1, 1.1), 0), ReferenceReject::kOldSeq);
  EXPECT_EQ(Offer(&stream, Message(6, 3.1, 1.1), 0), ReferenceReject::kNone);
  m = Message(1, 3.0, 1.0);  // the session's own publisher, its own seq
  m.publisher_id = 0;
  m.session_id = kSession;
  EXPECT_EQ(Offer(&stream, m, 0), ReferenceReject::kNone);
  m.session_id = kSession + 1;  // an old plant run's
  m.seq = 2;
  EXPECT_EQ(Offer(&stream, m, 0), ReferenceReject::kWrongSource);

  EXPECT_EQ(stream.accepted(), 3);
  EXPECT_EQ(stream.rejected(), 13);
  EXPECT_EQ(stream.rejected(ReferenceReject::kRowCount), 2);
  EXPECT_EQ(stream.rejected(ReferenceReject::kOldSeq), 2);
  EXPECT_EQ(stream.rejected(ReferenceReject::kWrongSource), 2);
}

TEST(ReferenceStream, WithAKeyOnlySignedMessagesPass) {
  uint8_t key[kAuthKeyBytes];
  for (int i = 0; i < kAuthKeyBytes; ++i) key[i] = static_cast<uint8_t>(i + 1);
  const MessageAuth auth = MessageAuth::FromKey(key);
  ReferenceStream stream(Spec(), auth);
  stream.Reset(Initial(), kSession);
  EXPECT_EQ(Offer(&stream, Message(1, 3.1, 1.1), 0), ReferenceReject::kBadTag) << "unsigned";
  key[0] ^= 1;
  EXPECT_EQ(Offer(&stream, Message(1, 3.1, 1.1), 0, MessageAuth::FromKey(key)),
            ReferenceReject::kBadTag)
      << "another key";
  EXPECT_EQ(Offer(&stream, Message(1, 3.1, 1.1), 0, auth), ReferenceReject::kNone);
}

TEST(ReferenceStream, KeepsTheScenarioReferenceUntilTheFirstMessageThenMovesAtMaxRate) {
  ReferenceStream stream(Spec(), MessageAuth());
  stream.Reset(Initial(), kSession);
  ReferenceSample sample = ScenarioSample();
  sample.value[2] = 3.05;  // the scenario's reference of row 2 at this tick
  stream.Apply(0, kPeriod, &sample);
  EXPECT_EQ(sample.value[2], 3.05) << "no message yet: the scenario's reference";
  EXPECT_FALSE(stream.following());
  // A step of the target (0.14 and -0.1 away): x_d moves by max_rate · period per tick.
  ASSERT_EQ(Offer(&stream, Message(1, 3.19, 0.9), kMs), ReferenceReject::kNone);
  double last[2] = {3.05, 1.0};
  int ticks_to_reach = -1;
  for (int k = 1; k <= 400; ++k) {
    sample = ScenarioSample();
    sample.value[2] = 3.05;  // the scenario's (constant) reference of row 2
    stream.Apply(kMs + k * kMs / 10, kPeriod, &sample);  // fresh: 0.1 ms apart
    const double now[2] = {sample.value[2], sample.value[0]};
    for (int r = 0; r < 2; ++r) {
      EXPECT_LE(std::abs(now[r] - last[r]), 0.5 * kPeriod + 1e-15) << "tick " << k;
      EXPECT_NEAR(sample.rate[r == 0 ? 2 : 0], (now[r] - last[r]) / kPeriod, 1e-9);
      last[r] = now[r];
    }
    EXPECT_EQ(sample.value[1], 2.0) << "a row the stream does not drive";
    if (ticks_to_reach < 0 && std::abs(now[0] - 3.19) < 1e-12) ticks_to_reach = k;
  }
  EXPECT_NEAR(ticks_to_reach, 280, 1) << "0.14 at 0.5 units/s: 0.28 s";
  EXPECT_NEAR(last[1], 0.9, 1e-12);
  EXPECT_GT(stream.limited_ticks(), 0);
}

TEST(ReferenceStream, AMessageBeforeTheFirstTickStartsFromTheScenarioReference) {
  ReferenceStream stream(Spec(), MessageAuth());
  stream.Reset(Initial(), kSession);
  ASSERT_EQ(Offer(&stream, Message(1, 3.1, 1.1), 0), ReferenceReject::kNone);
  ReferenceSample sample = ScenarioSample();
  stream.Apply(kMs, kPeriod, &sample);
  EXPECT_NEAR(sample.value[2], 3.0 + 0.5 * kPeriod, 1e-15) << "one limited step from 3.0";
  EXPECT_NEAR(sample.value[0], 1.0 + 0.5 * kPeriod, 1e-15);
}

TEST(ReferenceStream, FollowsRatesWhileFreshAndHoldsWhenStale) {
  ReferenceStream stream(Spec(), MessageAuth());
  stream.Reset(Initial(), kSession);
  ReferenceSample sample = ScenarioSample();
  stream.Apply(0, kPeriod, &sample);
  auto m = Message(1, 3.0, 1.0);
  m.has_rate = 1;
  m.rate[0] = 0.2;  // row 2 moves at 0.2 units/s
  ASSERT_EQ(Offer(&stream, m, 0), ReferenceReject::kNone);
  // Ticks every 1 ms of wall time; rates move the target for 50 ms, the timeout is 100 ms.
  for (int k = 1; k <= 300; ++k) {
    sample = ScenarioSample();
    stream.Apply(k * kMs, kPeriod, &sample);
    if (k <= 50) {
      EXPECT_NEAR(sample.value[2], 3.0 + 0.2 * k * kPeriod, 1e-12) << "tick " << k;
      EXPECT_NEAR(sample.rate[2], 0.2, 1e-9);
    } else {
      EXPECT_NEAR(sample.value[2], 3.0 + 0.2 * 0.05, 1e-12) << "held after 50 ms";
      EXPECT_EQ(sample.rate[2], 0.0);
    }
    EXPECT_EQ(stream.stale(), k > 100) << "tick " << k;
  }
  EXPECT_EQ(stream.stale_episodes(), 1);
  // The stream comes back: it moves on from where it held, without a jump.
  ASSERT_EQ(Offer(&stream, Message(2, 3.1, 1.0), 301 * kMs), ReferenceReject::kNone);
  sample = ScenarioSample();
  stream.Apply(302 * kMs, kPeriod, &sample);
  EXPECT_NEAR(sample.value[2], 3.01 + 0.5 * kPeriod, 1e-12);
  EXPECT_FALSE(stream.stale());
}

TEST(ReferenceStream, ANewPlantRunForgetsTheTargetAndTheSeq) {
  ReferenceStream stream(Spec(), MessageAuth());
  stream.Reset(Initial(), kSession);
  ASSERT_EQ(Offer(&stream, Message(9, 3.1, 1.0), 0), ReferenceReject::kNone);
  stream.Reset(Initial(), kSession + 1);
  ReferenceSample sample = ScenarioSample();
  stream.Apply(kMs, kPeriod, &sample);
  EXPECT_EQ(sample.value[2], 3.0) << "no target in the new run";
  EXPECT_EQ(Offer(&stream, Message(1, 3.1, 1.0), 0), ReferenceReject::kNone) << "seq restarts";
}

#ifdef AUGTASK_MALLOC_COUNTER
TEST(ReferenceStream, ReceivingAndTickingAllocateNothing) {
  uint8_t key[kAuthKeyBytes] = {9};
  const MessageAuth auth = MessageAuth::FromKey(key);
  ReferenceStream stream(Spec(), auth);
  stream.Reset(Initial(), kSession);
  // Encoded beforehand: one good (signed) message per seq, and garbage.
  std::vector<std::vector<uint8_t>> good;
  for (int k = 0; k < 100; ++k) {
    auto m = Message(k + 1, 3.0 + 0.001 * k, 1.0);
    std::vector<uint8_t> buf(m.getEncodedSize());
    m.encode(buf.data(), 0, static_cast<int>(buf.size()));
    auth.Sign(buf.data(), static_cast<int>(buf.size()));
    good.push_back(buf);
  }
  std::vector<uint8_t> bad(good[0]);
  bad[40] ^= 0xFF;
  ReferenceSample sample = ScenarioSample();
  int64_t allocations = 0;
  {
    testing::MallocCounter counter;
    for (int k = 0; k < 100; ++k) {
      stream.Offer(good[k].data(), static_cast<uint32_t>(good[k].size()), k * kMs);
      stream.Offer(bad.data(), static_cast<uint32_t>(bad.size()), k * kMs);
      for (int j = 0; j < 10; ++j) stream.Apply(k * kMs + j * kMs / 10, kPeriod, &sample);
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(stream.accepted(), 100);
  EXPECT_EQ(stream.rejected(), 100);
}
#endif

}  // namespace
}  // namespace augtask
