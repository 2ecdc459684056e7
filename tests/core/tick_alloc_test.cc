// The real-time tick allocates nothing: 10,000 ticks of each case study under a malloc
// interposer, with Eigen's EIGEN_RUNTIME_NO_MALLOC guard armed (this binary compiles the core
// with it, so any Eigen heap allocation inside the tick would assert).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

#include "config/scenario.h"
#include "controller/reference_stream.h"
#include "core/augmented_task_solver.h"
#include "tests/common/malloc_counter.h"
#include "transport/loop_log.h"
#include "transport/message_auth.h"
#include "transport/messages.h"

namespace augtask {
namespace {

// (scenario, solver variant, σ̂ of J or of W J): every variant's tick is allocation-free.
using AllocCase = std::tuple<std::string, SolverVariant, SigmaOf>;
class TickAlloc : public ::testing::TestWithParam<AllocCase> {};

struct Counted {
  int64_t allocations = 0;
  long failed_in_scenario = 0;  // failed ticks within the scenario's own duration
};

// 10,000 ticks of `s` (from its start, q += δq) under the interposer and Eigen's guard.
Counted CountTicks(const Scenario& s) {
  AugmentedTaskSolver solver = MakeSolver(s.solver_setup());
  Reference reference(s.TrajectorySpecs());
  VectorQ q = Eigen::Map<const Eigen::VectorXd>(s.initial_q.data(), solver.num_joints());
  TickResult out = solver.MakeResult();
  ReferenceSample sample;
  sample.value.setZero(solver.num_rows());
  sample.rate.setZero(solver.num_rows());
  VectorX x0(solver.num_rows());
  Counted c;
  {
    Eigen::internal::set_is_malloc_allowed(false);
    testing::MallocCounter counter;
    solver.Reset(q, true, &x0);  // the reset (exact SVD) is allocation-free too
    reference.SetInitialValues(x0);
    for (int k = 0; k < 10000; ++k) {
      reference.Sample(k * s.timing.period, &sample);
      const TickStatus status = solver.Tick(q, sample, &out);
      if (status == TickStatus::kFailed && k < s.num_ticks()) ++c.failed_in_scenario;
      q += out.dq;
    }
    c.allocations = counter.count();
    Eigen::internal::set_is_malloc_allowed(true);
  }
  return c;
}

// The guard is armed in this binary: an Eigen heap allocation while it is up aborts (Eigen's
// check is an eigen_assert, which a -DNDEBUG build compiles out; tests/CMakeLists.txt builds the
// checked copy with -UNDEBUG).
TEST(EigenGuard, AnEigenHeapAllocationUnderTheGuardAborts) {
  EXPECT_DEATH(
      {
        Eigen::internal::set_is_malloc_allowed(false);
        Eigen::VectorXd v = Eigen::VectorXd::Ones(64);
        std::printf("%g\n", v.sum());
      },
      "heap allocation is forbidden");
}

TEST_P(TickAlloc, TenThousandTicksAllocateNothing) {
  const auto& [name, variant, sigma_of] = GetParam();
  // A name with a folder is a path from the source tree (a test scenario), else scenarios/NAME.
  const std::string file = name.find('/') != std::string::npos
                               ? std::string(AUGTASK_SOURCE_DIR) + "/" + name + ".yaml"
                               : std::string(AUGTASK_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
  Scenario s = LoadScenario(file);
  s.solver.variant = variant;
  s.solver.sigma_of = sigma_of;
  const Counted c = CountTicks(s);
  EXPECT_EQ(c.allocations, 0);
  // The paper's scheme never fails within a case study. (The ablations may: the undamped pinv
  // fails its solve at an exact singularity, docs/claims.md.)
  if (variant == SolverVariant::kWdls) {
    EXPECT_EQ(c.failed_in_scenario, 0);
  }
}

// The joint-centring objective on (solver.joint_centring, docs/design.md "Joint centring"):
// the Panda with six rows on seven joints (its ablation) and a paper case, every eq. (12) step.
TEST(TickAllocCentring, TenThousandTicksWithJointCentringAllocateNothing) {
  for (const char* name : {"tests/data/scenarios/centring_panda", "scenarios/puma7_artificial"}) {
    for (const SolverVariant variant :
         {SolverVariant::kWdls, SolverVariant::kDls, SolverVariant::kPinv}) {
      Scenario s = LoadScenario(std::string(AUGTASK_SOURCE_DIR) + "/" + name + ".yaml");
      s.solver.joint_centring = 2.0;
      s.solver.variant = variant;
      const Counted c = CountTicks(s);
      EXPECT_EQ(c.allocations, 0) << name << " " << ToString(variant);
      if (variant == SolverVariant::kWdls) {
        EXPECT_EQ(c.failed_in_scenario, 0) << name;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Paper, TickAlloc,
    ::testing::Combine(::testing::Values("planar2_line", "puma7_artificial", "puma7_kinematic",
                                         // a constraint row on another link (the elbow)
                                         "tests/data/scenarios/arm7_elbow_y",
                                         // a tool frame, orientation rows in it (.deps/robots)
                                         "examples/published/xarm7"),
                       ::testing::Values(SolverVariant::kWdls, SolverVariant::kDls,
                                         SolverVariant::kTaskPriority, SolverVariant::kPinv),
                       ::testing::Values(SigmaOf::kJ, SigmaOf::kWeightedJ)),
    [](const ::testing::TestParamInfo<AllocCase>& param) {
      const std::string& name = std::get<0>(param.param);
      return name.substr(name.rfind('/') + 1) + "_" + ToString(std::get<1>(param.param)) +
             "_sigma_of_" + ToString(std::get<2>(param.param));
    });

// A live reference (controller/reference_stream.h) in the loop: receiving a message (valid or
// forged) and applying it to the tick's sample allocate nothing, as the tick itself.
TEST(TickAllocStream, ReceivingAndApplyingTheStreamAllocateNothing) {
  const Scenario s =
      LoadScenario(std::string(AUGTASK_SOURCE_DIR) + "/examples/python/arm7_figure_eight.yaml");
  ASSERT_TRUE(s.reference_stream.enabled);
  AugmentedTaskSolver solver = MakeSolver(s.solver_setup());
  Reference reference(s.TrajectorySpecs());
  ReferenceStream stream(s.reference_stream, MessageAuth());
  VectorQ q = Eigen::Map<const Eigen::VectorXd>(s.initial_q.data(), solver.num_joints());
  TickResult out = solver.MakeResult();
  ReferenceSample sample;
  sample.value.setZero(solver.num_rows());
  sample.rate.setZero(solver.num_rows());
  VectorX x0(solver.num_rows());
  solver.Reset(q, true, &x0);
  reference.SetInitialValues(x0);
  stream.Reset(x0, 42);
  // Encoded beforehand: a small figure in x and z, one message per 10 ticks, and a forged one.
  std::vector<std::vector<uint8_t>> messages;
  for (int m = 0; m < 200; ++m) {
    augtask_msgs::reference_t r{};
    r.session_id = 42;
    r.seq = m + 1;
    r.num_rows = 2;
    r.has_rate = 1;
    const double a = 2 * M_PI * m * 0.01 / 4.0;
    r.value[0] = x0[0] + 0.05 * std::sin(a);
    r.value[1] = x0[2] + 0.025 * std::sin(2 * a);
    r.rate[0] = 0.05 * 2 * M_PI / 4.0 * std::cos(a);
    r.rate[1] = 0.05 * 2 * M_PI / 4.0 * std::cos(2 * a);
    messages.emplace_back(r.getEncodedSize());
    r.encode(messages.back().data(), 0, static_cast<int>(messages.back().size()));
  }
  std::vector<uint8_t> forged(messages[0]);
  forged[30] ^= 0x55;
  int64_t allocations = 0;
  long failed = 0;
  {
    Eigen::internal::set_is_malloc_allowed(false);
    testing::MallocCounter counter;
    for (int k = 0; k < 2000; ++k) {
      const int64_t now_ns = static_cast<int64_t>(k) * 1000000;
      if (k % 10 == 0) {
        const auto& m = messages[k / 10];
        stream.Offer(m.data(), static_cast<uint32_t>(m.size()), now_ns);
        stream.Offer(forged.data(), static_cast<uint32_t>(forged.size()), now_ns);
      }
      reference.Sample(k * s.timing.period, &sample);
      stream.Apply(now_ns, s.timing.period, &sample);
      if (solver.Tick(q, sample, &out) == TickStatus::kFailed) ++failed;
      q += out.dq;
    }
    allocations = counter.count();
    Eigen::internal::set_is_malloc_allowed(true);
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(failed, 0);
  EXPECT_EQ(stream.accepted(), 200);
  EXPECT_GE(stream.rejected(), 200);
  EXPECT_NEAR(out.x_desired[0], x0[0] + 0.05 * std::sin(2 * M_PI * 199 * 0.01 / 4.0), 1e-3)
      << "the stream drove the x row";
}

TEST(TickAllocSelfTest, TheCounterSeesMallocAndNew) {
  testing::MallocCounter counter;
  void* p = std::malloc(64);
  std::free(p);
  auto* v = new std::string(100, 'x');
  delete v;
  EXPECT_GE(counter.count(), 2);
}

TEST(LoopLogAlloc, PrintfAllocatesNothing) {
  std::FILE* sink = std::fopen("/dev/null", "w");
  ASSERT_NE(sink, nullptr);
  {
    LoopLog log(sink, 1);
    int64_t allocations = 0;
    {
      testing::MallocCounter counter;  // counts this (the loop's) thread only
      for (int i = 0; i < 1000; ++i) {
        log.Printf("augtask-controller: t = %.0f s, sigma-hat %.4f, lambda %.4f, seq %d", i * 1e-3,
                   0.01 * i, 0.03, i);
      }
      allocations = counter.count();
    }
    EXPECT_EQ(allocations, 0);
  }
  std::fclose(sink);
}

// The loops' message path with a key: encode + sign a state and a command, verify + decode
// them back (and a forged one), 1000 times each, allocates nothing.
TEST(MessageAuthAlloc, SignAndVerifyAllocateNothing) {
  uint8_t key[kAuthKeyBytes];
  for (int i = 0; i < kAuthKeyBytes; ++i) key[i] = static_cast<uint8_t>(3 * i + 1);
  const MessageAuth auth = MessageAuth::FromKey(key);  // set-up: sodium_init may allocate
  augtask_msgs::joint_state_t state{};
  augtask_msgs::joint_command_t command{};
  state.num_joints = command.num_joints = 7;
  uint8_t buffer[kMaxMessageBytes], scratch[kMaxMessageBytes];
  int verified = 0, forged_passed = 0;
  int64_t allocations = 0;
  {
    testing::MallocCounter counter;
    for (int i = 0; i < 1000; ++i) {
      state.seq = command.seq_answered = i;
      int size = state.getEncodedSize();
      state.encode(buffer, 0, kMaxMessageBytes);
      auth.Sign(buffer, size);
      verified += auth.Verify(buffer, static_cast<uint32_t>(size), scratch, kMaxMessageBytes);
      verified += Decode(buffer, static_cast<uint32_t>(size), &state) == Reject::kNone;
      size = command.getEncodedSize();
      command.encode(buffer, 0, kMaxMessageBytes);
      auth.Sign(buffer, size);
      verified += auth.Verify(buffer, static_cast<uint32_t>(size), scratch, kMaxMessageBytes);
      buffer[20] ^= 1;
      forged_passed += auth.Verify(buffer, static_cast<uint32_t>(size), scratch, kMaxMessageBytes);
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(verified, 3000);
  EXPECT_EQ(forged_passed, 0);
}

TEST(TickFailure, NonFiniteInputStopsTheArm) {
  const Scenario s =
      LoadScenario(std::string(AUGTASK_SOURCE_DIR) + "/scenarios/puma7_artificial.yaml");
  AugmentedTaskSolver solver = MakeSolver(s.solver_setup());
  VectorQ q = Eigen::Map<const Eigen::VectorXd>(s.initial_q.data(), solver.num_joints());
  VectorX x0;
  solver.Reset(q, true, &x0);
  ReferenceSample sample{x0, VectorX::Zero(x0.size())};
  TickResult out = solver.MakeResult();
  q[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solver.Tick(q, sample, &out), TickStatus::kFailed);
  EXPECT_EQ(out.dq, VectorQ::Zero(solver.num_joints()));
  q[3] = 0.0;
  sample.rate[1] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(solver.Tick(q, sample, &out), TickStatus::kFailed);
  EXPECT_EQ(out.dq, VectorQ::Zero(solver.num_joints()));
}

// The limits: the undamped pseudo-inverse at the singular start of puma7_kinematic sends
// nothing non-finite and no blow-up: every step stays within the joints' velocity limit. At the
// exact singularity the undamped solve itself fails (not positive definite): kFailed, δq = 0,
// the controller holds (the one failure left besides non-finite input).
TEST(TickLimits, PseudoInverseAtASingularityIsLimitedInsteadOfBlowingUp) {
  Scenario s = LoadScenario(std::string(AUGTASK_SOURCE_DIR) + "/scenarios/puma7_kinematic.yaml");
  s.solver.variant = SolverVariant::kPinv;
  AugmentedTaskSolver solver = MakeSolver(s.solver_setup());
  Reference reference(s.TrajectorySpecs());
  VectorQ q = Eigen::Map<const Eigen::VectorXd>(s.initial_q.data(), solver.num_joints());
  VectorX x0;
  solver.Reset(q, true, &x0);
  reference.SetInitialValues(x0);
  ReferenceSample sample;
  TickResult out = solver.MakeResult();
  long failed = 0;
  for (int k = 0; k < 100; ++k) {
    reference.Sample(k * s.timing.period, &sample);
    failed += solver.Tick(q, sample, &out) == TickStatus::kFailed;
    ASSERT_TRUE(out.dq.allFinite());
    for (int i = 0; i < solver.num_joints(); ++i) {
      ASSERT_LE(std::abs(out.dq[i]), solver.chain().limits(i).velocity * s.timing.period);
    }
    q += out.dq;
  }
  EXPECT_GT(failed, 0);
  EXPECT_EQ(out.status, TickStatus::kFailed);
}

}  // namespace
}  // namespace augtask
