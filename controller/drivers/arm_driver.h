#pragma once

#include <memory>
#include <string>

#include "config/scenario.h"
#include "controller/controller_node.h"
#include "transport/lcm_bus.h"

namespace augtask {

/// How the controller talks to one kind of arm (the scenario's `driver`, docs/real-arm.md): the
/// node's ControllerIo (its clock, and how a joint_command_t leaves: translated into the arm's
/// own command), plus the subscription that turns the arm's own state message into the node's
/// joint_state_t. The node, its solver and its rules do not know which arm it is. A new arm
/// (ros2_control, libfranka, UR RTDE) is a new ArmDriver in its own files here, made by
/// MakeArmDriver; nothing else in the controller changes.
///
/// Every ControllerIo method is called on the real-time path (noexcept, no allocation); so are
/// the subscription's handlers.
class ArmDriver : public ControllerIo {
 public:
  /// Set-up: subscribes to the arm's states on the bus given at construction and hands each
  /// to `node` (HandleState, or HandleDecodedState after translating).
  virtual void Attach(ControllerNode* node) = 0;
  /// One line for the start-up message: the protocol and its channels.
  virtual std::string Describe() const = 0;
};

/// The scenario's driver on `bus` (channels with the options' prefix).
/// @throws std::runtime_error naming the problem (e.g. a drake_iiwa scenario whose chain is not
///   7 joints, or a key file with a protocol that carries no tag).
std::unique_ptr<ArmDriver> MakeArmDriver(const Scenario& scenario,
                                         const ControllerOptions& options, LcmBus& bus);

}  // namespace augtask
