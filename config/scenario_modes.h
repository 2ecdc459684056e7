#pragma once

#include <string>
#include <vector>

// The scenario's named modes and their spellings, defined once: the loader (timing, plant.servo)
// and the processes' flags (--mode, --servo) parse them with the same functions.

namespace augtask {

/// How the plant paces itself (DESIGN.md "Two timing modes, one code path").
enum class TimingMode {
  kRealtime,  ///< wall-clock 1 kHz, absolute clock_nanosleep
  kLockstep,  ///< the plant waits for the command answering each state; repeatable
};

/// How the plant's joints follow a command.
enum class ServoMode {
  kIdeal,  ///< joints follow the commanded position exactly (the paper's kinematic simulation)
  kPd,     ///< joint PD + gravity compensation through qfrc_applied, MuJoCo dynamics
  kComputedTorque,  ///< the arm's inverse dynamics (M(q), bias) + PD set as a bandwidth
};

/// Spellings: "realtime", "lockstep"; "ideal", "pd", "computed_torque".
const char* ToString(TimingMode mode);
const char* ToString(ServoMode mode);

/// @return false if `text` names no mode (then *out is unchanged).
bool ParseTimingMode(const std::string& text, TimingMode* out);
bool ParseServoMode(const std::string& text, ServoMode* out);

/// Every spelling, in declaration order (for a flag's list of choices).
std::vector<std::string> TimingModeNames();
std::vector<std::string> ServoModeNames();

/// The choices as a message says them: "realtime or lockstep", "ideal, pd or computed_torque".
std::string TimingModeChoices();
std::string ServoModeChoices();

}  // namespace augtask
