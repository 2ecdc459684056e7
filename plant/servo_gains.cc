#include "plant/servo_gains.h"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/urdf_shape.h"

namespace augtask {
namespace {

[[noreturn]] void Fail(const Scenario& s, const std::string& key, const std::string& problem,
                       double value) {
  std::ostringstream text;
  text << s.file << ": key '" << key << "': " << problem << " (value '" << value << "')";
  throw std::runtime_error(text.str());
}

// Smallest effective inertia 1/(M⁻¹)ᵢᵢ of each chain joint over the initial q and random
// configurations within the limits (continuous joints: within ±π).
std::vector<double> SmallestEffectiveInertia(const Scenario& s, const mjModel* m, mjData* d,
                                             const std::vector<int>& qpos_adr,
                                             const std::vector<int>& dof_adr) {
  const int n = static_cast<int>(qpos_adr.size());
  std::vector<double> smallest(n, INFINITY), unit(m->nv), column(m->nv);
  std::mt19937 random(12345);
  for (int sample = 0; sample <= 64; ++sample) {
    mj_resetData(m, d);
    for (int i = 0; i < n; ++i) {
      double q = s.initial_q[i];
      if (sample > 0) {
        const int id = m->dof_jntid[dof_adr[i]];
        const bool limited = m->jnt_limited[id];
        const double lo = limited ? m->jnt_range[2 * id] : -M_PI;
        const double hi = limited ? m->jnt_range[2 * id + 1] : M_PI;
        q = std::uniform_real_distribution<double>(lo, hi)(random);
      }
      d->qpos[qpos_adr[i]] = q;
    }
    mj_forward(m, d);
    for (int i = 0; i < n; ++i) {
      std::fill(unit.begin(), unit.end(), 0.0);
      unit[dof_adr[i]] = 1.0;
      mj_solveM(m, d, column.data(), unit.data(), 1);
      smallest[i] = std::min(smallest[i], 1.0 / column[dof_adr[i]]);
    }
  }
  return smallest;
}

}  // namespace

ServoGains MakeServoGains(const Scenario& s, const mjModel* m, mjData* d,
                          const std::vector<int>& qpos_adr, const std::vector<int>& dof_adr) {
  const int n = static_cast<int>(qpos_adr.size());
  const double h = s.timing.period / s.servo_substeps;
  ServoGains g;
  if (s.servo == ServoMode::kComputedTorque) {
    const double omega = 2.0 * M_PI * s.servo_bandwidth;
    if (!(omega * h < kComputedTorqueMaxOmegaH)) {
      std::ostringstream p;
      p << "beyond the stability bound of MuJoCo's Euler step h = period/substeps = " << h * 1e3
        << " ms: 2*pi*bandwidth*h = " << omega * h << " must be < 2(sqrt(2)-1) = 0.828, i.e. "
        << "bandwidth < " << kComputedTorqueMaxOmegaH / (2.0 * M_PI * h)
        << " Hz (raise plant.substeps or lower the bandwidth)";
      Fail(s, "plant.bandwidth", p.str(), s.servo_bandwidth);
    }
    g.kp.assign(n, omega * omega);
    g.kd.assign(n, 2.0 * omega);
    return g;
  }
  g.kp = s.kp;
  g.kd = s.kd;
  if (s.servo != ServoMode::kPd) return g;
  for (int i = 0; i < n; ++i) {
    if (!(g.kp[i] >= 0.0)) Fail(s, "plant.kp[" + std::to_string(i) + "]", "must be >= 0", g.kp[i]);
    if (!(g.kd[i] >= 0.0)) Fail(s, "plant.kd[" + std::to_string(i) + "]", "must be >= 0", g.kd[i]);
  }
  const std::vector<double> inertia = SmallestEffectiveInertia(s, m, d, qpos_adr, dof_adr);
  for (int i = 0; i < n; ++i) {
    const double mi = inertia[i];
    const double kp_term = g.kp[i] * h * h / mi, kd_term = 2.0 * g.kd[i] * h / mi;
    if (kp_term + kd_term < 4.0) continue;
    std::ostringstream p;
    p << "kp " << g.kp[i] << " N*m/rad with kd " << g.kd[i]
      << " N*m*s/rad is beyond the stability bound of MuJoCo's Euler step for joint " << i
      << " (h = period/substeps = " << h * 1e3 << " ms, smallest effective inertia " << mi
      << " kg*m^2): kp*h^2/m + 2*kd*h/m = " << kp_term + kd_term << " must be < 4";
    const bool kd_alone = kd_term >= 4.0;
    Fail(s, std::string(kd_alone ? "plant.kd[" : "plant.kp[") + std::to_string(i) + "]", p.str(),
         kd_alone ? g.kd[i] : g.kp[i]);
  }
  return g;
}

std::vector<double> UrdfEfforts(const std::string& urdf_path,
                                const std::vector<std::string>& joints) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(ReadUrdfFile(urdf_path));
  if (!model) throw std::runtime_error(urdf_path + ": cannot parse the URDF");
  std::vector<double> out;
  for (const std::string& name : joints) {
    const urdf::JointConstSharedPtr joint = model->getJoint(name);
    if (!joint) throw std::runtime_error(urdf_path + ": no joint '" + name + "'");
    const bool given = joint->limits && joint->limits->effort > 0.0;
    out.push_back(given ? joint->limits->effort : INFINITY);
  }
  return out;
}

ServoConfig MakeServoConfig(const Scenario& s, const KinematicChain& chain, const mjModel* m,
                            mjData* d, const std::vector<int>& qpos_adr,
                            const std::vector<int>& dof_adr) {
  ServoConfig c;
  c.mode = s.servo;
  c.qpos_adr = qpos_adr;
  c.dof_adr = dof_adr;
  const ServoGains gains = MakeServoGains(s, m, d, qpos_adr, dof_adr);
  c.kp = gains.kp;
  c.kd = gains.kd;
  const std::vector<double> effort = UrdfEfforts(s.urdf_path, chain.joint_names());
  for (std::size_t i = 0; i < qpos_adr.size(); ++i) {
    const JointLimits& lim = chain.limits(static_cast<int>(i));
    c.limits.push_back({lim.lower, lim.upper, s.velocity_limit.at(i), s.acceleration_limit.at(i),
                        s.jerk_limit.at(i)});
    c.effort.push_back(effort[i]);
  }
  c.period = s.timing.period;
  c.substeps = s.servo == ServoMode::kIdeal ? 1 : s.servo_substeps;
  return c;
}

}  // namespace augtask
