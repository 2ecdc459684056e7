// The scenario's bounds block (docs/scenario.md "Bounds"), checked by augtask-report.
#include "config/scenario_sections.h"

namespace augtask {

// bounds (docs/scenario.md "Bounds"): each optional, in [0, 1000]; at least one.
void ReadBounds(MapReader& top, Scenario* s) {
  if (!top.Has("bounds")) return;
  MapReader block = top.Map("bounds");
  const char* keys[4] = {"max_e_pos", "max_e_rot", "max_e_constraint", "max_joint_speed"};
  double* values[4] = {&s->bounds.max_e_pos, &s->bounds.max_e_rot, &s->bounds.max_e_constraint,
                       &s->bounds.max_joint_speed};
  for (int k = 0; k < 4; ++k) {
    if (!block.Has(keys[k])) continue;
    *values[k] = block.Number(keys[k]);
    Require(*values[k] >= 0.0 && *values[k] <= 1e3, block, keys[k], "must be in [0, 1000]",
            *values[k]);
  }
  s->bounds.after = block.Number("after", 0.0);
  Require(s->bounds.after >= 0.0 && s->bounds.after < s->duration, block, "after",
          "must be in [0, duration) s", s->bounds.after);
  block.CheckNoUnknownKeys();
  if (!s->bounds.any()) {
    top.Fail("bounds", "sets no bound (max_e_pos, max_e_rot, max_e_constraint, max_joint_speed)");
  }
}

}  // namespace augtask
