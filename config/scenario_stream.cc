// The scenario's reference_stream block (docs/scenario.md "Reference stream").
#include <algorithm>
#include <cmath>

#include "config/scenario_limits.h"
#include "config/scenario_sections.h"

namespace augtask {

// reference_stream (docs/scenario.md "Reference stream"): rows named by their component, each
// once; per-row limits given as one number or one per row.
void ReadReferenceStream(MapReader& top, Scenario* s) {
  if (!top.Has("reference_stream")) return;
  MapReader block = top.Map("reference_stream");
  ReferenceStreamSpec& spec = s->reference_stream;
  spec.enabled = true;
  const YAML::Node rows = block.Get("rows");
  if (!rows.IsSequence() || rows.size() == 0 || rows.size() > 16) {
    block.Fail(block.Key("rows"), "must be a list of 1 to 16 task components", rows);
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::string key = block.Key("rows[" + std::to_string(k) + "]");
    if (!rows[k].IsScalar()) block.Fail(key, "must be a task component", rows[k]);
    const std::string name = rows[k].as<std::string>();
    int found = -1;
    for (std::size_t i = 0; i < s->tasks.size(); ++i) {
      if (s->tasks[i].row.name == name) found = static_cast<int>(i);
    }
    if (found < 0) block.Fail(key, "names no task row of this scenario", rows[k]);
    if (std::find(spec.rows.begin(), spec.rows.end(), found) != spec.rows.end()) {
      block.Fail(key, "names a row twice", rows[k]);
    }
    spec.rows.push_back(found);
  }
  const double id = block.Number("publisher_id", 0.0);
  Require(id >= 0.0 && id <= 9007199254740992.0 && id == std::floor(id), block, "publisher_id",
          "must be a whole number in [0, 2^53] (0: only the plant run's session)", id);
  spec.publisher_id = static_cast<int64_t>(id);
  spec.timeout = block.Number("timeout", spec.timeout);
  Require(spec.timeout >= 2 * s->timing.period && spec.timeout <= 10.0, block, "timeout",
          "must be in [2 periods, 10] s", spec.timeout);
  spec.extrapolate = block.Number("extrapolate", std::min(spec.extrapolate, spec.timeout));
  Require(spec.extrapolate >= 0.0 && spec.extrapolate <= spec.timeout, block, "extrapolate",
          "must be in [0, timeout] s", spec.extrapolate);
  const std::string keys[2] = {"max_rate", "max_offset"};
  std::vector<double>* lists[2] = {&spec.max_rate, &spec.max_offset};
  for (int k = 0; k < 2; ++k) {
    // max_rate is required; max_offset defaults to 1 (m, rad or joint units).
    *lists[k] =
        (k == 0 || block.Has(keys[k])) ? NumberOrList(block, keys[k]) : std::vector<double>{1.0};
    std::vector<double>& list = *lists[k];
    if (list.size() == 1) list.assign(spec.rows.size(), list[0]);
    if (list.size() != spec.rows.size()) {
      block.Fail(block.Key(keys[k]), "has " + std::to_string(list.size()) + " entries for " +
                                         std::to_string(spec.rows.size()) +
                                         " rows (give one number or one per row)");
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      Require(list[i] > 0.0 && list[i] <= (k == 0 ? kMaxReferenceSpeed : kMaxReferenceOffset),
              block, keys[k] + "[" + std::to_string(i) + "]",
              k == 0 ? "must be in (0, 10] units/s" : "must be in (0, 10] units", list[i]);
    }
  }
  block.CheckNoUnknownKeys();
}

}  // namespace augtask
