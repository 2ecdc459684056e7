#include "config/scenario_modes.h"

namespace augtask {
namespace {

constexpr TimingMode kTimingModes[] = {TimingMode::kRealtime, TimingMode::kLockstep};
constexpr ServoMode kServoModes[] = {ServoMode::kIdeal, ServoMode::kPd, ServoMode::kComputedTorque};

template <typename Mode, std::size_t N>
bool Parse(const Mode (&modes)[N], const std::string& text, Mode* out) {
  for (const Mode m : modes) {
    if (text == ToString(m)) {
      *out = m;
      return true;
    }
  }
  return false;
}

template <typename Mode, std::size_t N>
std::vector<std::string> Names(const Mode (&modes)[N]) {
  std::vector<std::string> names;
  for (const Mode m : modes) names.push_back(ToString(m));
  return names;
}

// "a, b or c".
std::string Choices(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += i + 1 == names.size() ? " or " : ", ";
    text += names[i];
  }
  return text;
}

}  // namespace

const char* ToString(TimingMode mode) {
  return mode == TimingMode::kRealtime ? "realtime" : "lockstep";
}

const char* ToString(ServoMode mode) {
  switch (mode) {
    case ServoMode::kIdeal:
      return "ideal";
    case ServoMode::kPd:
      return "pd";
    case ServoMode::kComputedTorque:
      return "computed_torque";
  }
  return "?";
}

bool ParseTimingMode(const std::string& text, TimingMode* out) {
  return Parse(kTimingModes, text, out);
}
bool ParseServoMode(const std::string& text, ServoMode* out) {
  return Parse(kServoModes, text, out);
}

std::vector<std::string> TimingModeNames() { return Names(kTimingModes); }
std::vector<std::string> ServoModeNames() { return Names(kServoModes); }

std::string TimingModeChoices() { return Choices(TimingModeNames()); }
std::string ServoModeChoices() { return Choices(ServoModeNames()); }

}  // namespace augtask
