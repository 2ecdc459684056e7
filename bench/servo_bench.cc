// servo_bench: how faithfully the plant's physics servos track a known joint trajectory, as
// figures. It drives the plant's JointServo alone (MuJoCo, no LCM, no controller), set up from a
// scenario exactly as augtask-plant sets it up (MakeServoConfig), with commands that arrive every
// period as the controller's do (target q_{k+1}, feed-forward (q_{k+1} − q_k)/δt), for
//   - chirp:  every joint q_i(t) = q0_i + A sin(φ(t)), A = 0.02 rad, frequency rising linearly
//             from 0.1 Hz to 2 Hz over 5 s (peak acceleration 3.2 rad/s², within the efforts);
//   - the case studies' commands: the q sequence of the ideal run of puma7_artificial and
//     puma7_kinematic (RunIdeal, which the lockstep ideal plant reproduces bit for bit).
// For each servo (pd with the scenario's kp/kd, computed_torque with its bandwidth) it prints per
// joint the largest and RMS tracking error |q_cmd − q| at the end of each period, the lag τ that
// best explains the error as q(t) ≈ q_cmd(t − τ) (least squares, τ = Σ e·v / Σ v²), ticks with
// the torque clipped to the URDF effort, and the mean cost of one Step(); and per joint the peak
// torque that the commanded motion itself needs (MuJoCo's inverse dynamics along it), beside the
// URDF's effort: where it is above, no servo can follow the commands.
//
// Usage: servo_bench [--bandwidth HZ] [--substeps N] [--armature KGM2]  (defaults: the
// scenario's)
#include <time.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "config/scenario.h"
#include "controller/ideal_run.h"
#include "core/kinematic_chain.h"
#include "plant/joint_servo.h"
#include "plant/servo_gains.h"
#include "sim/mujoco_model.h"

namespace augtask {
namespace {

using Trajectory = std::vector<std::vector<double>>;  // q per tick

double NowS() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

Trajectory Chirp(const std::vector<double>& q0, double period) {
  const double duration = 5.0, f0 = 0.1, f1 = 2.0, amplitude = 0.02;
  Trajectory out;
  for (int k = 0; k * period <= duration; ++k) {
    const double t = k * period;
    const double phase = 2 * M_PI * (f0 * t + 0.5 * (f1 - f0) / duration * t * t);
    std::vector<double> q = q0;
    for (double& qi : q) qi += amplitude * std::sin(phase);
    out.push_back(q);
  }
  return out;
}

void Track(const Scenario& base, ServoMode mode, const Trajectory& cmd, const char* name,
           double bandwidth, int substeps, double armature) {
  Scenario s = base;
  if (armature >= 0) s.armature = armature;
  s.servo = mode;
  if (bandwidth > 0) s.servo_bandwidth = bandwidth;
  if (substeps > 0) s.servo_substeps = substeps;
  const KinematicChain chain = KinematicChain::FromUrdfFile(s.urdf_path, s.base_link, s.tip_link);
  const int n = chain.num_joints();
  MjModelPtr model = LoadMujocoModel(s.urdf_path);
  MjDataPtr data = MakeMujocoData(model.get());
  const std::vector<int> qpos = JointQposAddresses(model.get(), chain.joint_names(), s.urdf_path);
  std::vector<int> dof;
  for (int i = 0; i < n; ++i) {
    dof.push_back(
        model->jnt_dofadr[mj_name2id(model.get(), mjOBJ_JOINT, chain.joint_names()[i].c_str())]);
    model->dof_armature[dof.back()] = s.armature;
  }
  JointServo servo(model.get(), data.get(),
                   MakeServoConfig(s, chain, model.get(), data.get(), qpos, dof));
  const double dt = s.timing.period;
  // The torque the commanded motion needs: inverse dynamics along it (central differences).
  std::vector<double> needed(n, 0.0);
  MjDataPtr inverse = MakeMujocoData(model.get());
  for (std::size_t k = 1; k + 1 < cmd.size(); ++k) {
    for (int i = 0; i < n; ++i) {
      inverse->qpos[qpos[i]] = cmd[k][i];
      inverse->qvel[dof[i]] = (cmd[k + 1][i] - cmd[k - 1][i]) / (2 * dt);
      inverse->qacc[dof[i]] = (cmd[k + 1][i] - 2 * cmd[k][i] + cmd[k - 1][i]) / (dt * dt);
    }
    mj_inverse(model.get(), inverse.get());
    for (int i = 0; i < n; ++i) {
      needed[i] = std::max(needed[i], std::abs(inverse->qfrc_inverse[dof[i]]));
    }
  }
  const std::vector<double> effort = UrdfEfforts(s.urdf_path, chain.joint_names());
  servo.SetPositions(cmd[0].data());
  std::vector<double> max_e(n, 0.0), sum_e2(n, 0.0), sum_ev(n, 0.0), sum_v2(n, 0.0);
  std::vector<double> v(n), q(n), qd(n);
  double step_time = 0.0;
  const int ticks = static_cast<int>(cmd.size()) - 1;
  for (int k = 0; k < ticks; ++k) {
    for (int i = 0; i < n; ++i) v[i] = (cmd[k + 1][i] - cmd[k][i]) / dt;
    servo.SetTarget(cmd[k + 1].data(), v.data());
    const double t0 = NowS();
    servo.Step();
    step_time += NowS() - t0;
    servo.GetState(q.data(), qd.data());
    for (int i = 0; i < n; ++i) {
      const double e = cmd[k + 1][i] - q[i];
      max_e[i] = std::max(max_e[i], std::abs(e));
      sum_e2[i] += e * e;
      sum_ev[i] += e * v[i];
      sum_v2[i] += v[i] * v[i];
    }
  }
  std::printf("%-18s %-16s", name, ToString(mode));
  if (mode == ServoMode::kComputedTorque) {
    std::printf(" (%.0f Hz, %d substeps)", s.servo_bandwidth, s.servo_substeps);
  } else {
    std::printf(" (scenario kp/kd, %d substeps)", s.servo_substeps);
  }
  std::printf(": step %.1f us, torque clipped in %lld of %d ticks%s\n", 1e6 * step_time / ticks,
              static_cast<long long>(servo.saturated_steps_any()), ticks,
              servo.faulted() ? ", SIMULATION FAULTED" : "");
  std::printf("  joint         ");
  for (int i = 0; i < n; ++i) std::printf("%10d", i + 1);
  std::printf("\n  max |e| mrad  ");
  for (int i = 0; i < n; ++i) std::printf("%10.4f", 1e3 * max_e[i]);
  std::printf("\n  rms |e| mrad  ");
  for (int i = 0; i < n; ++i) std::printf("%10.4f", 1e3 * std::sqrt(sum_e2[i] / ticks));
  std::printf("\n  lag ms        ");
  for (int i = 0; i < n; ++i) {
    if (sum_v2[i] > 0) {
      std::printf("%10.3f", 1e3 * sum_ev[i] / sum_v2[i]);
    } else {
      std::printf("%10s", "-");
    }
  }
  std::printf("\n  needed |tau|  ");
  for (int i = 0; i < n; ++i) std::printf("%10.0f", needed[i]);
  std::printf("   N*m: peak of the commands' inverse dynamics (armature %g)\n  URDF effort   ",
              s.armature);
  for (int i = 0; i < n; ++i) std::printf("%10.0f", effort[i]);
  std::printf("\n");
}

}  // namespace
}  // namespace augtask

int main(int argc, char** argv) {
  using namespace augtask;
  double bandwidth = 0, armature = -1;
  int substeps = 0;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--bandwidth") && i + 1 < argc) {
      bandwidth = std::atof(argv[++i]);
    } else if (!std::strcmp(argv[i], "--substeps") && i + 1 < argc) {
      substeps = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--armature") && i + 1 < argc) {
      armature = std::atof(argv[++i]);
    } else {
      std::fprintf(stderr,
                   "usage: servo_bench [--bandwidth HZ] [--substeps N] [--armature KGM2]\n");
      return 2;
    }
  }
  try {
    const std::string dir = std::string(AUGTASK_SOURCE_DIR) + "/scenarios/";
    const Scenario artificial = LoadScenario(dir + "puma7_artificial.yaml");
    const Scenario kinematic = LoadScenario(dir + "puma7_kinematic.yaml");
    struct Case {
      const char* name;
      const Scenario* s;
      Trajectory cmd;
    };
    std::vector<Case> cases;
    cases.push_back({"chirp 0.1-2 Hz", &artificial, Chirp(artificial.initial_q, 0.001)});
    for (const Scenario* s : {&artificial, &kinematic}) {
      Trajectory cmd;
      for (const RunRecord& r : RunIdeal(*s)) {
        cmd.emplace_back(r.q.data(), r.q.data() + r.q.size());
      }
      cases.push_back({s == &artificial ? "puma7_artificial" : "puma7_kinematic", s, cmd});
    }
    for (const Case& c : cases) {
      for (ServoMode mode : {ServoMode::kPd, ServoMode::kComputedTorque}) {
        Track(*c.s, mode, c.cmd, c.name, bandwidth, substeps, armature);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "servo_bench: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
