// libFuzzer target for the LCM-log reader (transport/event_log): the input is a log file. Every
// input must be read to its end or rejected with a LogFormatError naming event and byte; no
// other exception, crash, leak or UB. Built by scripts/fuzz (clang, ASan + UBSan).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "transport/event_log.h"

namespace {

std::string LogPath() {
  const char* dir = std::getenv("AUGTASK_FUZZ_DIR");
  return std::string(dir != nullptr ? dir : "/tmp") + "/event_log_fuzzer." +
         std::to_string(getpid()) + ".lcm";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = LogPath();
  FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) __builtin_trap();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) __builtin_trap();
  std::fclose(f);
  try {
    augtask::EventLogReader reader(path);
    augtask::LogEvent event;
    int64_t end = 0;
    while (reader.Next(&event)) {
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
  } catch (const augtask::LogFormatError& e) {
    if (std::string(e.what()).rfind(path + ": ", 0) != 0) __builtin_trap();  // names the file
  }
  return 0;
}
