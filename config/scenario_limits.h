#pragma once

#include <cstddef>

// Bounds of the scenario's numbers (docs/scenario.md has the table), defined once:
// the scenario loader checks its keys against them and the processes' flags (--duration,
// --watchdog, --lockstep-timeout) against the same ones.

namespace augtask {

constexpr double kMinPeriod = 1e-4;            ///< s (10 kHz): timing.period
constexpr double kMaxPeriod = 0.1;             ///< s (10 Hz)
constexpr double kMaxDuration = 86400.0;       ///< s (one day): duration, --duration
constexpr double kMinWatchdogPeriods = 2.0;    ///< periods: plant.watchdog, --watchdog
constexpr double kMaxWatchdog = 1.0;           ///< s
constexpr double kMinLockstepTimeout = 0.01;   ///< s: plant.lockstep_timeout, --lockstep-timeout
constexpr double kMaxLockstepTimeout = 600.0;  ///< s
constexpr double kMaxThreshold = 1.0;          ///< epsilon, lambda_max
constexpr double kMaxKp = 1e5;                 ///< N·m/rad (N/m)
constexpr double kMaxKd = 1e4;                 ///< N·m·s/rad (N·s/m)
constexpr double kMaxArmature = 100.0;         ///< kg·m² (kg)
constexpr double kMaxReferenceSpeed = 10.0;    ///< m/s or rad/s
constexpr double kMaxReferenceOffset = 10.0;   ///< m or rad
constexpr double kMaxCameraDistance = 1000.0;  ///< m
/// LCM's 63-byte channel limit − "controller_status"
constexpr std::size_t kMaxChannelPrefix = 46;

// The ranges as the messages spell them (a scenario key and its flag say the same).
constexpr const char* kDurationRange = "must be in (0, 86400] s (one day)";
constexpr const char* kLockstepTimeoutRange = "must be in [0.01, 600] s";

}  // namespace augtask
