#include "transport/loop_publisher.h"

namespace augtask {

LoopPublisher::LoopPublisher(LcmBus& bus) : bus_(bus) {}

void LoopPublisher::set_auth(const MessageAuth& auth) { auth_ = auth; }

}  // namespace augtask
