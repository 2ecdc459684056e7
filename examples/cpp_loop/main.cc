// The augtask solver inside your own 1 kHz loop: your robot's URDF and links, a task for its
// joint count, a 5 cm circle of the tool to follow, q += dq standing in for your robot.
//   3 joints (a planar arm): tool x, y; the tool's angle rz as the constraint
//   6 joints: the full tool pose;  7 joints: the full tool pose, q3 (upper-arm roll) held
// usage: cpp_loop URDF [SECONDS [BASE_LINK TIP_LINK [Q1 ... QN]]]
//   e.g. cpp_loop examples/own_robot.urdf
//   or, the published Panda (scripts/setup), on one line:
//        cpp_loop .deps/robots/share/example-robot-data/robots/panda_description/urdf/panda.urdf
//          2 panda_link0 panda_hand_tcp 0.3 -0.6 0.2 -2.2 0.1 1.7 0.8
#include <augtask/augtask.h>
#include <time.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace {

using namespace augtask;

// The task rows this example picks for an n-joint chain (throws for another n).
std::vector<TaskRow> RowsFor(int n) {
  auto ee = [](const char* c) { return ParseTaskRow(c, TaskPriority::kEndEffector); };
  if (n == 3) return {ee("x"), ee("y"), ParseTaskRow("rz", TaskPriority::kConstraint)};
  std::vector<TaskRow> rows = {ee("x"), ee("y"), ee("z"), ee("rx"), ee("ry"), ee("rz")};
  if (n == 7) rows.push_back(ParseTaskRow("q3", TaskPriority::kConstraint));
  if (n != 6 && n != 7) {
    throw std::runtime_error("the chain has " + std::to_string(n) +
                             " joints: this example has a task for 3, 6 or 7; write your rows");
  }
  return rows;
}

int Run(int argc, char** argv) {
  const std::string base = argc > 4 ? argv[3] : "base", tip = argc > 4 ? argv[4] : "tool";
  KinematicChain chain = KinematicChain::FromUrdfFile(argv[1], base, tip);
  const int n = chain.num_joints();
  AugmentedTask task(RowsFor(n), n);
  const int rows = task.num_rows();
  SolverParams params;
  params.schedule = {/*epsilon=*/0.05, /*lambda_max=*/0.05, /*w_min=*/0.1};
  params.gain.assign(rows, 200.0);  // K (1/s) per row
  params.gain[rows - 1] = 20.0;     // the constraint's
  const double dt = 0.001;          // s: the loop's period, the solver's δt (1 kHz)
  AugmentedTaskSolver solver(chain, task, params, dt);

  VectorQ q = VectorQ::Constant(n, 0.3);
  if (n == 3) q << 0.3, 1.2, 0.8;
  if (argc > 5 && argc != 5 + n) {
    throw std::runtime_error("give all " + std::to_string(n) + " joint positions, or none");
  }
  for (int i = 0; argc > 5 && i < n; ++i) q[i] = std::stod(argv[5 + i]);
  VectorX x0;
  solver.Reset(q, true, &x0);  // set-up: the only call that may be slow
  TickResult out = solver.MakeResult();
  ReferenceSample ref{x0, VectorX::Zero(rows)};
  const int ticks = static_cast<int>((argc > 2 ? std::stod(argv[2]) : 2.0) / dt);
  double worst = 0.0;
  timespec next;
  clock_gettime(CLOCK_MONOTONIC, &next);
  for (int k = 0; k < ticks; ++k) {
    // Your reference: a 5 cm circle in x-y around the start, one turn per second; the rest held.
    const double t = k * dt, a = 2 * M_PI * t;
    ref.value[0] = x0[0] + 0.05 * (std::cos(a) - 1);
    ref.value[1] = x0[1] + 0.05 * std::sin(a);
    ref.rate[0] = -0.05 * 2 * M_PI * std::sin(a);
    ref.rate[1] = 0.05 * 2 * M_PI * std::cos(a);
    solver.Tick(q, ref, &out);  // noexcept, allocation-free, fixed time
    if (k > 100) worst = std::max(worst, std::hypot(out.error[0], out.error[1]));
    q += out.dq;  // your robot: send q + dq to its joint position interface
    next.tv_nsec += 1000000;
    if (next.tv_nsec >= 1000000000) next.tv_nsec -= 1000000000, ++next.tv_sec;
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
  }
  std::printf(
      "cpp_loop: %d joints, %d ticks, largest tool position error after 0.1 s %.3g m, "
      "sigma-hat %.3f\n",
      n, ticks, worst, out.sigma_hat);
  return worst < 1e-3 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help") {
    std::fprintf(stderr, "usage: %s URDF [SECONDS [BASE_LINK TIP_LINK [Q1 ... QN]]]\n", argv[0]);
    return argc < 2 ? 2 : 0;
  }
  try {
    return Run(argc, argv);
  } catch (const std::exception& e) {  // a URDF, link or task that does not fit: say so
    std::fprintf(stderr, "cpp_loop: error: %s\n", e.what());
    return 1;
  }
}
