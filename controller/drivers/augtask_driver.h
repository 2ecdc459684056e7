#pragma once

#include <string>

#include "controller/drivers/arm_driver.h"
#include "transport/loop_publisher.h"

namespace augtask {

/// The project's own protocol with augtask-plant: joint_state_t in, joint_command_t out (signed
/// with the key), controller_status_t beside, on `<prefix>state`, `<prefix>command`,
/// `<prefix>controller_status`; CLOCK_MONOTONIC.
class AugtaskDriver final : public ArmDriver {
 public:
  AugtaskDriver(LcmBus& bus, const std::string& channel_prefix);

  void Attach(ControllerNode* node) override;
  std::string Describe() const override;

  int64_t NowNs() noexcept override;
  void PublishCommand(const augtask_msgs::joint_command_t& msg) noexcept override;
  void PublishStatus(const augtask_msgs::controller_status_t& msg) noexcept override;

 private:
  static void OnState(const lcm_recv_buf_t* rbuf, const char*, void* user);

  LcmBus& bus_;
  Channels channels_;
  LoopPublisher publisher_;
  ControllerNode* node_ = nullptr;
};

}  // namespace augtask
