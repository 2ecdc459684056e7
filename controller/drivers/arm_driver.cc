#include "controller/drivers/arm_driver.h"

#include <stdexcept>

#include "core/kinematic_chain.h"
#include "controller/drivers/augtask_driver.h"
#include "controller/drivers/drake_iiwa_driver.h"

namespace augtask {

std::unique_ptr<ArmDriver> MakeArmDriver(const Scenario& s, const ControllerOptions& o,
                                         LcmBus& bus) {
  if (s.driver == DriverKind::kDrakeIiwa) {
    const KinematicChain chain = KinematicChain::FromUrdfFile(s.urdf_path, s.base_link, s.tip_link);
    if (chain.num_joints() != DrakeIiwaDriver::kJoints) {
      throw std::runtime_error(s.file + ": key 'driver': drake_iiwa drives a 7-joint iiwa, " +
                               s.urdf_path + " has " + std::to_string(chain.num_joints()));
    }
    double lower[DrakeIiwaDriver::kJoints], upper[DrakeIiwaDriver::kJoints];
    for (int i = 0; i < DrakeIiwaDriver::kJoints; ++i) {
      lower[i] = chain.limits(i).lower;
      upper[i] = chain.limits(i).upper;
    }
    return std::make_unique<DrakeIiwaDriver>(bus, o.channel_prefix, lower, upper,
                                             s.timing.period, o.plant_silence);
  }
  return std::make_unique<AugtaskDriver>(bus, o.channel_prefix);
}

}  // namespace augtask
