// The scenario's `driver` key: which arm the controller drives (scenario_driver.h), and the
// period that driver imposes on the loop.
#include "config/scenario_driver.h"

#include <cmath>

#include "config/scenario_sections.h"

namespace augtask {

const char* ToString(DriverKind kind) {
  return kind == DriverKind::kDrakeIiwa ? "drake_iiwa" : "augtask";
}

bool ParseDriverKind(const std::string& text, DriverKind* out) {
  for (const DriverKind k : {DriverKind::kAugtask, DriverKind::kDrakeIiwa}) {
    if (text == ToString(k)) {
      *out = k;
      return true;
    }
  }
  return false;
}

std::string DriverKindChoices() { return "augtask or drake_iiwa"; }

double DriverPeriod(DriverKind kind) { return kind == DriverKind::kDrakeIiwa ? 0.005 : 0.0; }

// Before the solver block: the driver's period becomes solver.period's default.
void ReadDriver(MapReader& top, Scenario* s) {
  const std::string text = top.String("driver", ToString(DriverKind::kAugtask));
  if (!ParseDriverKind(text, &s->driver)) {
    top.Fail("driver", "must be " + DriverKindChoices() + " (value '" + text + "')");
  }
  if (DriverPeriod(s->driver) > 0.0) s->timing.period = DriverPeriod(s->driver);
}

// After the solver block: a period written in the file must be the driver's.
void CheckDriverPeriod(MapReader& top, const Scenario& s) {
  const double period = DriverPeriod(s.driver);
  if (period > 0.0 && std::abs(s.timing.period - period) > 1e-12) {
    top.Fail("solver.period", "must be the driver's status period " + std::to_string(period) +
                                  " s with driver " + ToString(s.driver) + " (value '" +
                                  std::to_string(s.timing.period) + "')");
  }
}

}  // namespace augtask
