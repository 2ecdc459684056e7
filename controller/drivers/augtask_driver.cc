#include "controller/drivers/augtask_driver.h"

#include "transport/timing_stats.h"
#include "transport/udpm_receiver.h"

namespace augtask {

AugtaskDriver::AugtaskDriver(LcmBus& bus, const std::string& channel_prefix)
    : bus_(bus), channels_(channel_prefix), publisher_(bus) {}

void AugtaskDriver::Attach(ControllerNode* node) {
  node_ = node;
  publisher_.set_auth(node->auth());  // commands signed with the node's key (or none)
  bus_.Subscribe(channels_.state, &AugtaskDriver::OnState, this);
}

std::string AugtaskDriver::Describe() const {
  return "driver augtask (augtask-plant: " + channels_.state + " in, " + channels_.command +
         " out)";
}

int64_t AugtaskDriver::NowNs() noexcept { return MonotonicNs(); }

void AugtaskDriver::PublishCommand(const augtask_msgs::joint_command_t& msg) noexcept {
  publisher_.Signed(channels_.command, msg);
}

void AugtaskDriver::PublishStatus(const augtask_msgs::controller_status_t& msg) noexcept {
  publisher_.Unsigned(channels_.controller_status, msg);
}

void AugtaskDriver::OnState(const lcm_recv_buf_t* rbuf, const char*, void* user) {
  auto* self = static_cast<AugtaskDriver*>(user);
  self->node_->HandleState(rbuf->data, rbuf->data_size,
                           ArrivalMonotonicNs(rbuf->recv_utime, self->NowNs()));
}

}  // namespace augtask
