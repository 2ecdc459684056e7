// The augtask solver inside your own 1 kHz loop: your robot's URDF, your task (tool x, y; the
// tool's angle as the constraint), a circle to follow, q += dq standing in for your robot.
// usage: cpp_loop URDF [SECONDS]
#include <augtask/augtask.h>
#include <time.h>

#include <cmath>
#include <cstdio>
#include <string>

int main(int argc, char** argv) {
  if (argc < 2) return std::fprintf(stderr, "usage: %s URDF [SECONDS]\n", argv[0]), 2;
  using namespace augtask;
  KinematicChain chain = KinematicChain::FromUrdfFile(argv[1], "base", "tool");
  AugmentedTask task(
      {ParseTaskRow("x", TaskPriority::kEndEffector), ParseTaskRow("y", TaskPriority::kEndEffector),
       ParseTaskRow("rz", TaskPriority::kConstraint)},
      chain.num_joints());
  SolverParams params;
  params.schedule = {/*epsilon=*/0.05, /*lambda_max=*/0.05, /*w_min=*/0.1};
  params.gain = {200.0, 200.0, 20.0};  // K (1/s) per row
  const double dt = 0.001;             // s: the loop's period, the solver's δt (1 kHz)
  AugmentedTaskSolver solver(chain, task, params, dt);

  VectorQ q(3);
  q << 0.3, 1.2, 0.8;
  VectorX x0;
  solver.Reset(q, true, &x0);  // set-up: the only call that may be slow
  TickResult out = solver.MakeResult();
  ReferenceSample ref{VectorX::Zero(3), VectorX::Zero(3)};
  const int ticks = static_cast<int>((argc > 2 ? std::stod(argv[2]) : 2.0) / dt);
  double worst = 0.0;
  timespec next;
  clock_gettime(CLOCK_MONOTONIC, &next);
  for (int k = 0; k < ticks; ++k) {
    // Your reference: a 5 cm circle around the start, one turn per second; the tool angle held.
    const double t = k * dt, a = 2 * M_PI * t;
    ref.value << x0[0] + 0.05 * (std::cos(a) - 1), x0[1] + 0.05 * std::sin(a), x0[2];
    ref.rate << -0.05 * 2 * M_PI * std::sin(a), 0.05 * 2 * M_PI * std::cos(a), 0.0;
    solver.Tick(q, ref, &out);  // noexcept, allocation-free, fixed time
    if (k > 100) worst = std::max(worst, std::hypot(out.error[0], out.error[1]));
    q += out.dq;  // your robot: send q + dq to its joint position interface
    next.tv_nsec += 1000000;
    if (next.tv_nsec >= 1000000000) next.tv_nsec -= 1000000000, ++next.tv_sec;
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
  }
  std::printf(
      "cpp_loop: %d ticks, largest tool position error after 0.1 s %.3g m, sigma-hat %.3f\n", ticks,
      worst, out.sigma_hat);
  return worst < 1e-3 ? 0 : 1;
}
