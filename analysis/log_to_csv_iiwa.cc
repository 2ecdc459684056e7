#include "analysis/log_to_csv_iiwa.h"

#include <drake/lcmt_iiwa_command.hpp>
#include <drake/lcmt_iiwa_status.hpp>

#include "transport/iiwa_messages.h"

namespace augtask {

bool ReadIiwaEvent(const LogEvent& event, int n, std::FILE* states_out, std::FILE* commands_out,
                   std::map<int64_t, VectorQ>* q_by_utime, LogContents* out) {
  const uint8_t* data = event.data.data();
  const auto size = static_cast<uint32_t>(event.data.size());
  const auto ll = [](int64_t v) { return static_cast<long long>(v); };
  if (event.channel == "IIWA_STATUS") {
    drake::lcmt_iiwa_status st;
    if (!DecodeIiwa(data, size, n, &st)) {
      ++out->undecodable;
      return true;
    }
    ++out->states;
    VectorQ q(n);
    for (int i = 0; i < n; ++i) q[i] = st.joint_position_measured[i];
    (*q_by_utime)[st.utime] = q;
    if (states_out) {
      std::fprintf(states_out, "%.15g,%lld,0", st.utime * 1e-6, ll(st.utime));
      for (int i = 0; i < n; ++i) std::fprintf(states_out, ",%.15g", st.joint_position_measured[i]);
      for (int i = 0; i < n; ++i) std::fprintf(states_out, ",%.15g", st.joint_velocity_estimated[i]);
      std::fprintf(states_out, ",%lld,0\n", ll(event.utime));
    }
    return true;
  }
  if (event.channel == "IIWA_COMMAND") {
    drake::lcmt_iiwa_command cmd;
    if (!DecodeIiwa(data, size, n, &cmd)) {
      ++out->undecodable;
      return true;
    }
    ++out->commands;
    if (commands_out) {
      std::fprintf(commands_out, "%lld,%lld,0", ll(cmd.utime), ll(event.utime));
      for (int i = 0; i < n; ++i) std::fprintf(commands_out, ",%.15g", cmd.joint_position[i]);
      std::fprintf(commands_out, "\n");
    }
    return true;
  }
  return false;
}

}  // namespace augtask
