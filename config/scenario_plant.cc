// The scenario's plant block (docs/plant.md): the servo and its settings, the driver's limits,
// the watchdog; and the per-joint checks of these against the chain.
#include <cmath>
#include <sstream>

#include "config/scenario_limits.h"
#include "config/scenario_sections.h"

namespace augtask {
namespace {

// Servo and driver-limit keys of the plant block: servo, bandwidth, substeps, velocity_limit,
// acceleration_limit, jerk_limit.
void ReadServoKeys(MapReader& plant, Scenario* s) {
  const std::string servo = plant.String("servo", ToString(ServoMode::kIdeal));
  if (!ParseServoMode(servo, &s->servo)) {
    plant.Fail(plant.Key("servo"), "must be " + ServoModeChoices() + " (value '" + servo + "')");
  }
  s->servo_bandwidth = plant.Number("bandwidth", s->servo_bandwidth);
  Require(s->servo_bandwidth > 0.0 && s->servo_bandwidth <= 1000.0, plant, "bandwidth",
          "must be in (0, 1000] Hz", s->servo_bandwidth);
  const double substeps = plant.Number("substeps", s->servo_substeps);
  Require(substeps >= 1 && substeps <= 100 && substeps == std::floor(substeps), plant, "substeps",
          "must be a whole number in 1..100", substeps);
  s->servo_substeps = static_cast<int>(substeps);
  const std::string keys[3] = {"velocity_limit", "acceleration_limit", "jerk_limit"};
  std::vector<double>* lists[3] = {&s->velocity_limit, &s->acceleration_limit, &s->jerk_limit};
  for (int k = 0; k < 3; ++k) {
    if (!plant.Has(keys[k])) continue;
    *lists[k] = NumberOrList(plant, keys[k]);
    for (std::size_t i = 0; i < lists[k]->size(); ++i) {
      Require((*lists[k])[i] > 0.0, plant, keys[k] + "[" + std::to_string(i) + "]", "must be > 0",
              (*lists[k])[i]);
    }
  }
}

// Expands the limit lists to one entry per joint; the velocity limit falls back to the URDF's,
// which a moving joint must then have.
void CheckServoLimits(MapReader& top, const KinematicChain& chain, Scenario* s) {
  const int n = chain.num_joints();
  const std::vector<double> defaults[3] = {
      {}, {Scenario::kDefaultAccelerationLimit}, {Scenario::kDefaultJerkLimit}};
  const char* keys[3] = {"plant.velocity_limit", "plant.acceleration_limit", "plant.jerk_limit"};
  std::vector<double>* lists[3] = {&s->velocity_limit, &s->acceleration_limit, &s->jerk_limit};
  for (int k = 0; k < 3; ++k) {
    std::vector<double>& list = *lists[k];
    if (list.empty()) list = defaults[k];
    if (list.size() == 1) list = std::vector<double>(n, list[0]);
    if (!list.empty() && static_cast<int>(list.size()) != n) {
      top.Fail(keys[k], "has " + std::to_string(list.size()) + " entries but " + s->urdf_path +
                            " has " + std::to_string(n) + " joints (give one number or " +
                            std::to_string(n) + ")");
    }
  }
  if (s->velocity_limit.empty()) {
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(chain.limits(i).velocity)) {
        top.Fail("plant.velocity_limit",
                 "missing, and joint " + chain.joint_names()[i] + " of " + s->urdf_path +
                     " has no velocity limit (velocity missing or <= 0): a moving joint needs "
                     "one, in the URDF or here");
      }
      s->velocity_limit.push_back(chain.limits(i).velocity);
    }
  }
  for (int i = 0; i < n; ++i) {
    const double urdf = chain.limits(i).velocity;
    if (std::isfinite(urdf) && s->velocity_limit[i] > urdf) {
      std::ostringstream v;
      v << s->velocity_limit[i];
      top.Fail("plant.velocity_limit[" + std::to_string(i) + "]",
               "above the URDF's velocity limit of " + chain.joint_names()[i] +
                   " (a scenario may only lower it; value '" + v.str() + "')");
    }
  }
}

}  // namespace

void ReadPlant(MapReader& top, Scenario* s) {
  if (!top.Has("plant")) return;
  MapReader plant = top.Map("plant");
  ReadServoKeys(plant, s);
  if (plant.Has("kp")) s->kp = plant.Numbers("kp");
  if (plant.Has("kd")) s->kd = plant.Numbers("kd");
  for (std::size_t i = 0; i < s->kp.size(); ++i) {
    Require(s->kp[i] >= 0.0 && s->kp[i] <= kMaxKp, plant, "kp[" + std::to_string(i) + "]",
            "must be in [0, 1e5] N·m/rad", s->kp[i]);
  }
  for (std::size_t i = 0; i < s->kd.size(); ++i) {
    Require(s->kd[i] >= 0.0 && s->kd[i] <= kMaxKd, plant, "kd[" + std::to_string(i) + "]",
            "must be in [0, 1e4] N·m·s/rad", s->kd[i]);
  }
  s->armature = plant.Number("armature", s->armature);
  Require(s->armature >= 0.0 && s->armature <= kMaxArmature, plant, "armature",
          "must be in [0, 100] kg·m²", s->armature);
  s->watchdog = plant.Number("watchdog", s->watchdog);
  Require(s->watchdog >= kMinWatchdogPeriods * s->timing.period && s->watchdog <= kMaxWatchdog,
          plant, "watchdog", "must be in [2 periods, 1] s", s->watchdog);
  s->lockstep_timeout = plant.Number("lockstep_timeout", s->lockstep_timeout);
  Require(s->lockstep_timeout >= kMinLockstepTimeout && s->lockstep_timeout <= kMaxLockstepTimeout,
          plant, "lockstep_timeout", kLockstepTimeoutRange, s->lockstep_timeout);
  plant.CheckNoUnknownKeys();
}

void CheckPlantOnChain(MapReader& top, const KinematicChain& chain, Scenario* s) {
  const int n = chain.num_joints();
  CheckServoLimits(top, chain, s);
  if (s->kp.empty()) s->kp.assign(n, 0.0);
  if (s->kd.empty()) s->kd.assign(n, 0.0);
  if (static_cast<int>(s->kp.size()) != n) top.Fail("plant.kp", "must have one entry per joint");
  if (static_cast<int>(s->kd.size()) != n) top.Fail("plant.kd", "must have one entry per joint");
}

}  // namespace augtask
