// Your own kinematics, augtask's redundancy resolution: any rows x n Jacobian you compute (here a
// three-link planar arm by hand), σ̂ from the incremental estimator, λ and w from eqs. (19)-(20),
// and the weighted damped least-squares step of eq. (12). Drives the arm through its stretched
// (singular) pose and back; prints how close it came and how much it damped.
#include <augtask/augtask.h>

#include <cmath>
#include <cstdio>

using namespace augtask;

// Tool position (x, y) and angle of a planar arm with links l, and its 3x3 Jacobian.
static void Kinematics(const VectorQ& q, const double l[3], VectorX* x, MatrixJ* J) {
  double a = 0, px = 0, py = 0;
  double cx[3], cy[3];
  for (int i = 0; i < 3; ++i) a += q[i], px += l[i] * std::cos(a), py += l[i] * std::sin(a);
  (*x) << px, py, a;
  a = 0;
  double sx = px, sy = py;  // tip minus joint i's position
  for (int i = 0; i < 3; ++i) {
    cx[i] = -sy, cy[i] = sx;
    a += q[i];
    sx -= l[i] * std::cos(a), sy -= l[i] * std::sin(a);
  }
  for (int i = 0; i < 3; ++i) (*J)(0, i) = cx[i], (*J)(1, i) = cy[i], (*J)(2, i) = 1.0;
}

int main() {
  const double l[3] = {0.5, 0.4, 0.3}, dt = 0.001, K = 100.0;
  const ScheduleParams schedule{/*epsilon=*/0.05, /*lambda_max=*/0.05, /*w_min=*/0.1};
  SigmaEstimator estimator(3, 3);
  WdlsSolver wdls(3, 3);
  VectorX is_constraint(3);
  is_constraint << 0, 0, 1;  // rows x, y: end effector; the tool angle: constraint
  VectorQ q(3), dq(3);
  q << 0.2, 0.9, 0.9;
  VectorX x(3), xd(3), dx(3);
  MatrixJ J(3, 3);
  Kinematics(q, l, &x, &J);
  estimator.Reset(J);
  const VectorX x0 = x;
  double min_sigma = 1e9, max_lambda = 0;
  for (int k = 0; k < 5000; ++k) {
    // Out along x to 1.25 m (beyond the 1.2 m reach) and back, 2 s each way, then 1 s still.
    const double s = k < 2000 ? k / 2000.0 : k < 4000 ? (4000 - k) / 2000.0 : 0.0;
    xd << x0[0] + s * (1.25 - x0[0]), x0[1] * (1 - s), x0[2];
    Kinematics(q, l, &x, &J);
    const double sigma_hat = estimator.Update(J);
    const Schedule sw = CalcSchedule(sigma_hat, schedule);
    dx = K * dt * (xd - x);  // closed-loop increment (the reference's rate is left out here)
    if (!wdls.Solve(J, is_constraint, dx, sw.lambda, sw.w, &dq)) return 1;
    q += dq;
    min_sigma = std::min(min_sigma, sigma_hat), max_lambda = std::max(max_lambda, sw.lambda);
  }
  Kinematics(q, l, &x, &J);
  const double err = (x - x0).head(2).norm();
  std::printf("own_jacobian: min sigma-hat %.4f, max lambda %.4f, back at the start to %.2g m\n",
              min_sigma, max_lambda, err);
  return min_sigma < schedule.epsilon && max_lambda > 0 && err < 1e-3 ? 0 : 1;
}
