// libFuzzer target for the scenario loader (config/scenario): the input is a scenario file,
// written next to a `models` folder so that the shipped relative URDF paths resolve. Every
// input must load or be rejected with a std::runtime_error whose message starts with the file
// name; no other exception (no bare yaml-cpp or std::stod error), crash, leak or UB.
// Built by scripts/fuzz (clang, ASan + UBSan); AUGTASK_FUZZ_DIR names the folder to write in.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "config/scenario.h"
#include "config/scenario_limits.h"

namespace {

std::string ScenarioPath() {
  const char* dir = std::getenv("AUGTASK_FUZZ_DIR");
  return std::string(dir != nullptr ? dir : "/tmp") + "/scenarios/fuzz." +
         std::to_string(getpid()) + ".yaml";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 16384) return 0;  // scenarios are small; keep the runs fast
  static const std::string path = ScenarioPath();
  FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) __builtin_trap();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) __builtin_trap();
  std::fclose(f);
  try {
    const augtask::Scenario s = augtask::LoadScenario(path);
    // What was accepted obeys the documented bounds.
    namespace a = augtask;  // the bounds: config/scenario_limits.h
    const double period = s.timing.period;
    if (!(period >= a::kMinPeriod && period <= a::kMaxPeriod) ||
        !(s.duration > 0 && s.duration <= a::kMaxDuration) ||
        !(s.watchdog >= a::kMinWatchdogPeriods * period && s.watchdog <= a::kMaxWatchdog) ||
        s.initial_q.empty()) {
      __builtin_trap();
    }
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).rfind(path, 0) != 0) {
      std::fprintf(stderr, "message does not start with the file: %s\n", e.what());
      __builtin_trap();
    }
  }
  return 0;
}
