#include "render/log_scan.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "render/frame_clock.h"
#include "render/render_messages.h"
#include "transport/event_log.h"

namespace augtask {

LogScan ScanLog(const std::string& path, const std::string& state_channel, int num_joints,
                int fps) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw std::runtime_error("log '" + path + "' does not exist or is not a file");
  }
  EventLogReader log(path);
  const FrameClock clock(fps);
  LogScan scan;
  std::vector<std::string> channels;
  StateSample sample;
  int64_t last = -1;
  LogEvent event;
  while (log.Next(&event)) {
    if (event.channel == state_channel) {
      if (!DecodeState(event.data.data(), static_cast<int>(event.data.size()), num_joints,
                       &sample) ||
          sample.utime_sim <= last) {
        continue;
      }
      // Times the frame clock could not count, and spans that would be a loop of frames.
      if (sample.utime_sim > kMaxRenderUtime) {
        log.Fail(event, "state sim time " + std::to_string(sample.utime_sim) +
                            " us is beyond the renderer's range (0.." +
                            std::to_string(kMaxRenderUtime) + " us)");
      }
      if (scan.states == 0) scan.first_utime = sample.utime_sim;
      if (sample.utime_sim - scan.first_utime > kMaxRenderSpanSeconds * 1000000) {
        const int64_t slots = clock.CountSlots(scan.first_utime, sample.utime_sim);
        log.Fail(event, "state sim time " + std::to_string(sample.utime_sim) + " us is " +
                            std::to_string((sample.utime_sim - scan.first_utime) / 1000000) +
                            " s after the first state's: " + std::to_string(slots) + " frames at " +
                            std::to_string(fps) + " fps, beyond the cap of " +
                            std::to_string(kMaxRenderSpanSeconds) + " s of sim time (" +
                            std::to_string(kMaxRenderSpanSeconds * fps) + " frames)");
      }
      scan.last_utime = last = sample.utime_sim;
      ++scan.states;
    } else if (channels.size() < 8 &&
               std::find(channels.begin(), channels.end(), event.channel) == channels.end()) {
      channels.push_back(event.channel);
    }
  }
  scan.events = static_cast<long>(log.events());
  if (scan.states == 0) {
    std::string seen;
    for (const std::string& c : channels) seen += (seen.empty() ? "" : ", ") + c;
    throw std::runtime_error("log '" + path + "' has no valid joint_state_t (" +
                             std::to_string(num_joints) + " joints) on channel '" + state_channel +
                             "' (" + std::to_string(scan.events) +
                             " events; other channels: " + (seen.empty() ? "none" : seen) + ")");
  }
  scan.slots = clock.CountSlots(scan.first_utime, scan.last_utime);
  return scan;
}

}  // namespace augtask
