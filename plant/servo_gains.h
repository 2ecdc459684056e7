#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "config/scenario.h"
#include "core/kinematic_chain.h"
#include "plant/joint_servo.h"

namespace augtask {

/// A physics servo's gains per joint, as JointServo takes them.
struct ServoGains {
  std::vector<double> kp, kd;  ///< kPd: N·m/rad, N·m·s/rad; kComputedTorque: 1/s², 1/s
};

/// The largest ω·h for which the computed-torque error dynamics ë + 2ω ė + ω² e = 0, stepped
/// with MuJoCo's semi-implicit Euler at h, is stable: 2(√2 − 1) (docs/plant.md).
constexpr double kComputedTorqueMaxOmegaH = 0.82842712474619;

/// The scenario's servo gains, checked against the discrete-time stability bound of MuJoCo's
/// semi-implicit Euler step h = period / substeps (docs/plant.md derives it): for a joint of
/// effective inertia m (1/(M⁻¹)ᵢᵢ, the smallest over the initial q and 64 random configurations
/// within the limits, with armature), PD: kp·h²/m + 2·kd·h/m < 4; computed torque (Kp = ω²,
/// Kd = 2ω, ω = 2π·bandwidth): ω·h < 2(√2 − 1). `m`/`d` are the plant's model and data (d's
/// state is changed; set it afterwards). kIdeal: the scenario's kp/kd, unchecked (unused).
/// @throws std::runtime_error "FILE: key 'plant.kp[i]': ... (value 'V')" (or plant.kd[i],
///   plant.bandwidth) when a gain is negative or beyond the bound.
ServoGains MakeServoGains(const Scenario& s, const mjModel* m, mjData* d,
                          const std::vector<int>& qpos_adr, const std::vector<int>& dof_adr);

/// The URDF's effort limit of each named joint (N·m or N); +infinity where it gives none or
/// one <= 0. @throws std::runtime_error when the file does not parse or lacks a joint.
std::vector<double> UrdfEfforts(const std::string& urdf_path,
                                const std::vector<std::string>& joints);

/// The plant's servo for a scenario: mode, gains (MakeServoGains), the driver's limits (the
/// chain's URDF position limits and the URDF's effort; velocity, acceleration and jerk as
/// LoadScenario resolved them), period and substeps (1 for kIdeal).
/// @throws std::runtime_error as MakeServoGains and UrdfEfforts.
ServoConfig MakeServoConfig(const Scenario& s, const KinematicChain& chain, const mjModel* m,
                            mjData* d, const std::vector<int>& qpos_adr,
                            const std::vector<int>& dof_adr);

}  // namespace augtask
