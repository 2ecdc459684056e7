#pragma once

#include <string>

namespace augtask {

/// Which arm the controller drives, i.e. which protocol it speaks (scenario key `driver`; the
/// controller's --driver overrides it). docs/real-arm.md.
enum class DriverKind {
  kAugtask,    ///< augtask-plant: joint_state_t / joint_command_t at the scenario's period
  kDrakeIiwa,  ///< a KUKA LBR iiwa through drake-iiwa-driver (or Drake's simulated iiwa):
               ///< lcmt_iiwa_status on IIWA_STATUS, lcmt_iiwa_command on IIWA_COMMAND, 200 Hz
};

/// Spellings: "augtask", "drake_iiwa".
const char* ToString(DriverKind kind);
/// @return false if `text` names no driver (then *out is unchanged).
bool ParseDriverKind(const std::string& text, DriverKind* out);
/// "augtask or drake_iiwa", for messages.
std::string DriverKindChoices();
/// The tick period the driver imposes (s): its status period (drake_iiwa: 0.005, drake-iiwa-
/// driver's time_step and Drake's kIiwaLcmStatusPeriod); 0 for none (the scenario's own).
double DriverPeriod(DriverKind kind);

}  // namespace augtask
