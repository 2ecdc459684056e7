// libFuzzer target for the LCM-log reader (transport/event_log): the input is a log file. Every
// input must be read to its end or rejected with a LogFormatError naming event and byte; no
// other exception, crash, leak or UB. The events read are written again (EventLogWriter,
// augtask-logger's writer) and must read back the same. Built by scripts/fuzz (clang, ASan +
// UBSan).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "transport/event_log.h"
#include "transport/event_log_writer.h"

namespace {

std::string LogPath(const char* suffix) {
  const char* dir = std::getenv("AUGTASK_FUZZ_DIR");
  return std::string(dir != nullptr ? dir : "/tmp") + "/event_log_fuzzer." +
         std::to_string(getpid()) + suffix;
}

// The events written again read back the same (numbered 0, 1, ...); those larger than the
// writer's buffer are refused and counted.
void CheckRewrite(const std::vector<augtask::LogEvent>& events) {
  static const std::string path = LogPath(".rewritten.lcm");
  std::vector<const augtask::LogEvent*> kept;
  {
    augtask::EventLogWriter writer(path);
    for (const augtask::LogEvent& e : events) {
      if (writer.Append(e.channel.data(), static_cast<int>(e.channel.size()), e.data.data(),
                        static_cast<int>(e.data.size()), e.utime)) {
        kept.push_back(&e);
      }
    }
    if (!writer.Close() ||
        writer.too_large() != static_cast<int64_t>(events.size() - kept.size())) {
      __builtin_trap();
    }
  }
  augtask::EventLogReader reader(path);
  augtask::LogEvent back;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    if (!reader.Next(&back) || back.event_number != static_cast<int64_t>(i) ||
        back.channel != kept[i]->channel || back.data != kept[i]->data ||
        back.utime != kept[i]->utime) {
      __builtin_trap();
    }
  }
  if (reader.Next(&back)) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = LogPath(".lcm");
  FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) __builtin_trap();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) __builtin_trap();
  std::fclose(f);
  try {
    augtask::EventLogReader reader(path);
    augtask::LogEvent event;
    std::vector<augtask::LogEvent> events;
    int64_t end = 0;
    while (reader.Next(&event)) {
      events.push_back(event);
      // What was accepted obeys the documented bounds, and events tile the file.
      if (event.offset != end || event.channel.empty() ||
          event.channel.size() > augtask::kMaxLogChannelLength ||
          event.data.size() > augtask::kMaxLogDataLength || event.utime < 0 ||
          event.event_number < 0) {
        __builtin_trap();
      }
      end = event.offset + augtask::kLogHeaderSize +
            static_cast<int64_t>(event.channel.size() + event.data.size());
    }
    if (end != static_cast<int64_t>(size)) __builtin_trap();  // a clean end is the file's end
    CheckRewrite(events);
  } catch (const augtask::LogFormatError& e) {
    if (std::string(e.what()).rfind(path + ": ", 0) != 0) __builtin_trap();  // names the file
  }
  return 0;
}
