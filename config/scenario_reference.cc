// The scenario's references (docs/scenario.md "References"): one row's trajectory, and the
// circles and rotations that span several rows.
#include <cmath>
#include <stdexcept>

#include "config/scenario_limits.h"
#include "config/scenario_sections.h"

namespace augtask {

TrajectorySpec ReadReference(MapReader map, RowGroup* group) {
  TrajectorySpec spec;
  group->key = map.Key("type");
  const std::string type = map.String("type");
  if (type == "constant") {
    spec.type = TrajectoryType::kConstant;
  } else if (type == "line") {
    spec.type = TrajectoryType::kLine;
    spec.velocity = map.Number("velocity");
    Require(std::abs(spec.velocity) <= kMaxReferenceSpeed, map, "velocity",
            "must be in [-10, 10] m/s or rad/s", spec.velocity);
  } else if (type == "triangle") {
    spec.type = TrajectoryType::kTriangle;
    spec.amplitude = map.Number("amplitude");
    Require(std::abs(spec.amplitude) <= kMaxReferenceOffset, map, "amplitude",
            "must be in [-10, 10] m or rad", spec.amplitude);
    spec.period = map.Number("period");
    Require(spec.period > 0.0 && spec.period <= kMaxDuration, map, "period",
            "must be in (0, 86400] s", spec.period);
  } else if (type == "sine") {
    spec.type = TrajectoryType::kSine;
    spec.amplitude = map.Number("amplitude");
    spec.period = map.Number("period");
    Require(spec.period > 0.0 && spec.period <= kMaxDuration, map, "period",
            "must be in (0, 86400] s", spec.period);
    Require(std::abs(spec.amplitude) <= kMaxReferenceOffset, map, "amplitude",
            "must be in [-10, 10] m or rad", spec.amplitude);
    spec.phase = map.Number("phase", 0.0);
    Require(std::abs(spec.phase) <= 2 * M_PI, map, "phase", "must be in [-2 pi, 2 pi] rad",
            spec.phase);
    spec.offset = map.Number("offset", 0.0);
    Require(std::abs(spec.offset) <= kMaxReferenceOffset, map, "offset",
            "must be in [-10, 10] m or rad", spec.offset);
  } else if (type == "waypoints") {
    spec.type = TrajectoryType::kWaypoints;
    spec.times = map.Numbers("times");
    spec.values = map.Numbers("values");
    if (spec.times.size() != spec.values.size()) {
      map.Fail(map.Key("values"),
               "must have as many entries as times (" + std::to_string(spec.times.size()) + ")");
    }
    if (spec.times.size() > static_cast<std::size_t>(kMaxWaypoints)) {
      map.Fail(map.Key("times"), "must have at most " + std::to_string(kMaxWaypoints) + " entries");
    }
    for (std::size_t k = 0; k < spec.times.size(); ++k) {
      Require(spec.times[k] > (k == 0 ? 0.0 : spec.times[k - 1]) && spec.times[k] <= kMaxDuration,
              map, "times[" + std::to_string(k) + "]",
              "must be > 0, later than the one before and <= 86400 s", spec.times[k]);
      Require(std::abs(spec.values[k]) <= kMaxReferenceOffset, map,
              "values[" + std::to_string(k) + "]", "must be in [-10, 10] m or rad", spec.values[k]);
    }
    if (spec.times.empty()) map.Fail(map.Key("times"), "must have at least one entry");
  } else if (type == "circle" || type == "rotation") {
    spec.type = TrajectoryType::kSine;  // circle rows are sines; rotation rows lines (below)
    group->kind = type;
    group->primary = map.Has(type == "circle" ? "radius" : "axis");
    if (group->primary && type == "circle") {
      const YAML::Node plane = map.Get("plane");
      if (!plane.IsSequence() || plane.size() != 2 || !plane[0].IsScalar() ||
          !plane[1].IsScalar()) {
        map.Fail(map.Key("plane"), "must name two task rows, e.g. [x, z]", plane);
      }
      group->plane = {plane[0].as<std::string>(), plane[1].as<std::string>()};
      group->radius = map.Number("radius");
      Require(group->radius > 0.0 && group->radius <= kMaxReferenceOffset, map, "radius",
              "must be in (0, 10] m or rad", group->radius);
      group->period = map.Number("period");
      Require(group->period > 0.0 && group->period <= kMaxDuration, map, "period",
              "must be in (0, 86400] s", group->period);
      group->phase = map.Number("phase", 0.0);
      Require(std::abs(group->phase) <= 2 * M_PI, map, "phase", "must be in [-2 pi, 2 pi] rad",
              group->phase);
      if (map.Has("centre_offset")) {
        group->centre_offset = map.Numbers("centre_offset");
        if (group->centre_offset.size() != 2) {
          map.Fail(map.Key("centre_offset"), "must have 2 entries (one per row of the plane)");
        }
        for (int k = 0; k < 2; ++k) {
          Require(std::abs(group->centre_offset[k]) <= kMaxReferenceOffset, map,
                  "centre_offset[" + std::to_string(k) + "]", "must be in [-10, 10] m or rad",
                  group->centre_offset[k]);
        }
      }
    } else if (group->primary) {
      group->axis = map.Numbers("axis");
      if (group->axis.size() != 3) map.Fail(map.Key("axis"), "must have 3 entries");
      const double norm = std::hypot(group->axis[0], group->axis[1], group->axis[2]);
      Require(norm > 0.0, map, "axis", "must not be zero", norm);
      for (double& a : group->axis) a /= norm;
      group->rate = map.Number("rate");
      Require(std::abs(group->rate) <= kMaxReferenceSpeed, map, "rate",
              "must be in [-10, 10] rad/s", group->rate);
    }
  } else {
    map.Fail(map.Key("type"),
             "must be one of constant, line, triangle, sine, waypoints, circle, rotation (value '" +
                 type + "')");
  }
  if (map.Has("start")) {
    const YAML::Node start = map.Get("start");
    if (start.IsScalar() && start.as<std::string>() == "initial") {
      spec.start_at_initial = true;
    } else {
      spec.start_at_initial = false;
      spec.start = map.ParseNumber(start, map.Key("start"));
      Require(std::abs(spec.start) <= kMaxReferenceOffset, map, "start",
              "must be in [-10, 10] m or rad, or 'initial'", spec.start);
    }
  }
  map.CheckNoUnknownKeys();
  return spec;
}

// Fills in the rows of each circle and rotation from its primary row.
void ExpandRowGroups(const std::string& file, std::vector<ScenarioTask>* tasks,
                     const std::vector<RowGroup>& groups) {
  auto fail = [&](const RowGroup& g, const std::string& problem) {
    throw std::runtime_error(file + ": key '" + g.key + "': " + problem);
  };
  auto row_of = [&](const std::string& name) {
    for (std::size_t i = 0; i < tasks->size(); ++i) {
      if ((*tasks)[i].row.name == name) return static_cast<int>(i);
    }
    return -1;
  };
  std::vector<bool> filled(tasks->size(), false);
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const RowGroup& g = groups[i];
    if (!g.primary) continue;
    if (g.kind == "circle") {
      const int a = row_of(g.plane[0]), b = row_of(g.plane[1]);
      if (a < 0 || b < 0 || a == b) {
        fail(g, "the circle's plane must name two different task rows (got [" + g.plane[0] + ", " +
                    g.plane[1] + "])");
      }
      if (a != static_cast<int>(i) && b != static_cast<int>(i)) {
        fail(g, "the circle's plane must include this row ('" + (*tasks)[i].row.name + "')");
      }
      for (int r : {a, b}) {
        if (r != static_cast<int>(i) && groups[r].kind != "circle") {
          fail(g, "row '" + (*tasks)[r].row.name +
                      "' is on this circle: its reference must be "
                      "{type: circle}");
        }
        if (filled[r]) fail(g, "row '" + (*tasks)[r].row.name + "' is on two circles or rotations");
        filled[r] = true;
      }
      // Point at t: centre + radius (cos(ωt + φ), sin(ωt + φ)); by default the centre is where
      // the circle passes through the start point at t = 0.
      const double ca =
          g.centre_offset.empty() ? -g.radius * std::cos(g.phase) : g.centre_offset[0];
      const double cb =
          g.centre_offset.empty() ? -g.radius * std::sin(g.phase) : g.centre_offset[1];
      for (int k = 0; k < 2; ++k) {
        TrajectorySpec& spec = (*tasks)[k == 0 ? a : b].reference;
        spec.type = TrajectoryType::kSine;
        spec.amplitude = g.radius;
        spec.period = g.period;
        spec.phase = g.phase + (k == 0 ? M_PI / 2 : 0.0);  // cos = sin shifted a quarter turn
        spec.offset = k == 0 ? ca : cb;
      }
    } else {  // rotation: r_d = axis · rate · t on rx, ry, rz (the rotation vector from R_W0)
      const char* names[3] = {"rx", "ry", "rz"};
      for (int c = 0; c < 3; ++c) {
        const int r = row_of(names[c]);
        if (r < 0) {
          if (std::abs(g.axis[c]) > 1e-12) {
            fail(g, std::string("the axis has a component about ") + names[c] +
                        " but the task has no row '" + names[c] + "'");
          }
          continue;
        }
        if (r != static_cast<int>(i) && groups[r].kind != "rotation") {
          fail(g, std::string("row '") + names[c] +
                      "' turns with this rotation: its reference "
                      "must be {type: rotation}");
        }
        if (filled[r])
          fail(g, std::string("row '") + names[c] + "' is on two circles or rotations");
        filled[r] = true;
        TrajectorySpec& spec = (*tasks)[r].reference;
        spec.type = TrajectoryType::kLine;
        spec.velocity = g.axis[c] * g.rate;
      }
    }
  }
  for (std::size_t i = 0; i < groups.size(); ++i) {
    if (!groups[i].kind.empty() && !filled[i]) {
      fail(groups[i], "row '" + (*tasks)[i].row.name + "' says {type: " + groups[i].kind +
                          "} but no row gives the " + groups[i].kind + "'s numbers (" +
                          (groups[i].kind == "circle" ? "radius, period, plane" : "axis, rate") +
                          ")");
    }
    if (groups[i].kind == "rotation" &&
        ((*tasks)[i].row.component < TaskComponent::kOrientationX ||
         (*tasks)[i].row.component > TaskComponent::kOrientationZ)) {
      fail(groups[i], "a rotation reference belongs on orientation rows (rx, ry, rz)");
    }
  }
}

}  // namespace augtask
