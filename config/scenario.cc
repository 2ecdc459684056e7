#include "config/scenario.h"

#include <sys/stat.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/kinematic_chain.h"

namespace augtask {
namespace {

// A YAML map being read: knows its file and key path for error messages, and which keys were
// used so that unknown ones are errors.
class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string file, std::string path)
      : node_(node), file_(std::move(file)), path_(std::move(path)) {
    if (!node_.IsMap()) Fail(path_.empty() ? "(top level)" : path_, "must be a map", node_);
  }

  [[noreturn]] void Fail(const std::string& key, const std::string& problem,
                         const YAML::Node& value) const {
    std::string text;
    if (value.IsDefined() && !value.IsNull()) {
      YAML::Emitter out;
      out << YAML::Flow << value;
      text = std::string(" (value '") + Shorten(out.c_str()) + "')";
    }
    throw std::runtime_error(file_ + ": key '" + key + "': " + problem + text);
  }
  [[noreturn]] void Fail(const std::string& key, const std::string& problem) const {
    throw std::runtime_error(file_ + ": key '" + key + "': " + problem);
  }

  std::string Key(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  bool Has(const std::string& key) const { return static_cast<bool>(node_[key]); }

  YAML::Node Get(const std::string& key) {
    used_.insert(key);
    const YAML::Node value = node_[key];
    if (!value) Fail(Key(key), "missing");
    return value;
  }

  MapReader Map(const std::string& key) { return MapReader(Get(key), file_, Key(key)); }

  double Number(const std::string& key) { return ParseNumber(Get(key), Key(key)); }
  double Number(const std::string& key, double fallback) {
    return Has(key) ? Number(key) : (used_.insert(key), fallback);
  }

  std::string String(const std::string& key) {
    const YAML::Node value = Get(key);
    if (!value.IsScalar()) Fail(Key(key), "must be a string", value);
    return value.as<std::string>();
  }
  std::string String(const std::string& key, const std::string& fallback) {
    return Has(key) ? String(key) : (used_.insert(key), fallback);
  }

  std::vector<double> Numbers(const std::string& key) {
    const YAML::Node value = Get(key);
    if (!value.IsSequence()) Fail(Key(key), "must be a list of numbers", value);
    std::vector<double> out;
    for (std::size_t i = 0; i < value.size(); ++i) {
      out.push_back(ParseNumber(value[i], Key(key) + "[" + std::to_string(i) + "]"));
    }
    return out;
  }

  // A number, or an expression "[-][A*]pi[/B]" such as -3*pi/8, for angles.
  double ParseNumber(const YAML::Node& value, const std::string& key) const {
    if (!value.IsScalar()) Fail(key, "must be a number", value);
    const std::string text = value.as<std::string>();
    double number = 0.0;
    if (!ParseDecimal(text, &number)) {
      static const std::regex kPi(
          R"(^\s*(-)?\s*(?:([^*/\s]+)\s*\*\s*)?pi\s*(?:/\s*([^*/\s]+))?\s*$)");
      std::smatch m;
      double a = 1.0, b = 1.0;
      // (The length bound keeps std::regex's recursion shallow: a 100000-character scalar
      // overflowed the stack.)
      if (text.size() > 64 || !std::regex_match(text, m, kPi) ||
          (m[2].matched && !ParseDecimal(m[2].str(), &a)) ||
          (m[3].matched && !ParseDecimal(m[3].str(), &b)) || b == 0.0) {
        Fail(key, "'" + Shorten(text) +
                      "' is not a number or a multiple of pi (must be a number such as " +
                      "0.25 or -3*pi/8)");
      }
      number = (m[1].matched ? -M_PI : M_PI) * a / b;
    }
    if (!std::isfinite(number)) Fail(key, "must be finite", value);
    return number;
  }

  // A value for a message: a long one is cut to 50 characters and its length.
  static std::string Shorten(const std::string& text) {
    return text.size() <= 60
               ? text
               : text.substr(0, 50) + "... (" + std::to_string(text.size()) + " characters)";
  }

  // A whole decimal number ("1e-3", " 2.5"); false for anything else ("", ".", "1x", "nan").
  static bool ParseDecimal(const std::string& text, double* number) {
    const char* begin = text.c_str();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(begin, &end);
    if (end == begin || errno == ERANGE) return false;
    while (*end == ' ' || *end == '\t') ++end;
    if (*end != '\0' || !std::isfinite(v)) return false;
    *number = v;
    return true;
  }

  // Every key present must have been read.
  void CheckNoUnknownKeys() const {
    for (const auto& entry : node_) {
      if (!entry.first.IsScalar()) {
        Fail(path_.empty() ? "(top level)" : path_,
             "has a key that is not a plain name (a complex YAML key)", entry.first);
      }
      const std::string key = entry.first.as<std::string>();
      if (!used_.count(key)) Fail(Key(key), "unknown key", entry.second);
    }
  }

  const std::string& file() const { return file_; }

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> used_;
};

// Bounds of the scenario's numbers (docs/hostile-input-files.md has the table).
constexpr double kMinPeriod = 1e-4;            // s (10 kHz)
constexpr double kMaxPeriod = 0.1;             // s (10 Hz)
constexpr double kMaxDuration = 86400.0;       // s (one day)
constexpr double kMaxWatchdog = 1.0;           // s
constexpr double kMaxLockstepTimeout = 600.0;  // s
constexpr double kMinLockstepTimeout = 0.01;   // s
constexpr double kMaxThreshold = 1.0;          // epsilon, lambda_max
constexpr double kMaxKp = 1e5;                 // N·m/rad (N/m)
constexpr double kMaxKd = 1e4;                 // N·m·s/rad (N·s/m)
constexpr double kMaxArmature = 100.0;         // kg·m² (kg)
constexpr double kMaxReferenceSpeed = 10.0;    // m/s or rad/s
constexpr double kMaxReferenceOffset = 10.0;   // m or rad
constexpr double kMaxCameraDistance = 1000.0;  // m
constexpr std::size_t kMaxChannelPrefix = 46;  // LCM's 63-byte channel limit − "controller_status"

std::string DirName(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

void Require(bool ok, MapReader& map, const std::string& key, const std::string& problem,
             double value) {
  if (!ok) {
    std::ostringstream text;
    text << value;
    map.Fail(map.Key(key), problem + " (value '" + text.str() + "')");
  }
}

// A reference that spans several rows: a circle in the plane of two rows, or a rotation about
// an axis at a rate on the orientation rows. One row carries the numbers ("primary"); the others
// say only {type: circle} or {type: rotation} ("partner").
struct RowGroup {
  std::string kind;  // "", "circle" or "rotation"
  bool primary = false;
  std::string key;                 // the reference's key path, for messages
  std::vector<std::string> plane;  // circle: the two rows' components, e.g. [x, z]
  double radius = 0.0, period = 1.0, phase = 0.0;
  std::vector<double> centre_offset;  // circle: from the start point (empty: start on the circle)
  std::vector<double> axis;           // rotation: unit axis in W (normalised here)
  double rate = 0.0;                  // rotation: rad/s
};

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

// Servo and driver-limit keys of the plant block (docs/plant.md): servo, bandwidth, substeps,
// velocity_limit, acceleration_limit, jerk_limit.
std::vector<double> NumberOrList(MapReader& map, const std::string& key) {
  const YAML::Node value = map.Get(key);
  if (value.IsSequence()) return map.Numbers(key);
  return {map.ParseNumber(value, map.Key(key))};
}

void ReadServoKeys(MapReader& plant, Scenario* s) {
  const std::string servo = plant.String("servo", "ideal");
  if (servo == "pd") {
    s->servo = ServoMode::kPd;
  } else if (servo == "computed_torque") {
    s->servo = ServoMode::kComputedTorque;
  } else if (servo != "ideal") {
    plant.Fail(plant.Key("servo"), "must be ideal, pd or computed_torque (value '" + servo + "')");
  }
  s->servo_bandwidth = plant.Number("bandwidth", s->servo_bandwidth);
  Require(s->servo_bandwidth > 0.0 && s->servo_bandwidth <= 1000.0, plant, "bandwidth",
          "must be in (0, 1000] Hz", s->servo_bandwidth);
  const double substeps = plant.Number("substeps", s->servo_substeps);
  Require(substeps >= 1 && substeps <= 100 && substeps == std::floor(substeps), plant, "substeps",
          "must be a whole number in 1..100", substeps);
  s->servo_substeps = static_cast<int>(substeps);
  const std::string keys[3] = {"velocity_limit", "acceleration_limit", "jerk_limit"};
  std::vector<double>* lists[3] = {&s->velocity_limit, &s->acceleration_limit, &s->jerk_limit};
  for (int k = 0; k < 3; ++k) {
    if (!plant.Has(keys[k])) continue;
    *lists[k] = NumberOrList(plant, keys[k]);
    for (std::size_t i = 0; i < lists[k]->size(); ++i) {
      Require((*lists[k])[i] > 0.0, plant, keys[k] + "[" + std::to_string(i) + "]", "must be > 0",
              (*lists[k])[i]);
    }
  }
}

// Expands the limit lists to one entry per joint; the velocity limit falls back to the URDF's,
// which a moving joint must then have.
void CheckServoLimits(MapReader& top, const KinematicChain& chain, Scenario* s) {
  const int n = chain.num_joints();
  const std::vector<double> defaults[3] = {
      {}, {Scenario::kDefaultAccelerationLimit}, {Scenario::kDefaultJerkLimit}};
  const char* keys[3] = {"plant.velocity_limit", "plant.acceleration_limit", "plant.jerk_limit"};
  std::vector<double>* lists[3] = {&s->velocity_limit, &s->acceleration_limit, &s->jerk_limit};
  for (int k = 0; k < 3; ++k) {
    std::vector<double>& list = *lists[k];
    if (list.empty()) list = defaults[k];
    if (list.size() == 1) list = std::vector<double>(n, list[0]);
    if (!list.empty() && static_cast<int>(list.size()) != n) {
      top.Fail(keys[k], "has " + std::to_string(list.size()) + " entries but " + s->urdf_path +
                            " has " + std::to_string(n) + " joints (give one number or " +
                            std::to_string(n) + ")");
    }
  }
  if (s->velocity_limit.empty()) {
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(chain.limits(i).velocity)) {
        top.Fail("plant.velocity_limit",
                 "missing, and joint " + chain.joint_names()[i] + " of " + s->urdf_path +
                     " has no velocity limit (velocity missing or <= 0): a moving joint needs "
                     "one, in the URDF or here");
      }
      s->velocity_limit.push_back(chain.limits(i).velocity);
    }
  }
  for (int i = 0; i < n; ++i) {
    const double urdf = chain.limits(i).velocity;
    if (std::isfinite(urdf) && s->velocity_limit[i] > urdf) {
      std::ostringstream v;
      v << s->velocity_limit[i];
      top.Fail("plant.velocity_limit[" + std::to_string(i) + "]",
               "above the URDF's velocity limit of " + chain.joint_names()[i] +
                   " (a scenario may only lower it; value '" + v.str() + "')");
    }
  }
}

// solver.variant, solver.sigma_of (ablations, docs/claims.md) and the paper's rule w > λ.
void ReadSolverVariant(MapReader& solver, Scenario* s) {
  const std::string variant = solver.String("variant", "wdls");
  const std::string sigma_of = solver.String("sigma_of", "J");
  try {
    SetSolverVariant(variant, sigma_of, s);
  } catch (const std::invalid_argument& e) {
    solver.Fail(
        solver.Key(ParseSolverVariant(variant, &s->solver.variant) ? "sigma_of" : "variant"),
        e.what());
  }
  // §3: "the region inside which the manipulator is treated as singular is established by λ;
  // choosing a much too low value of w would unnecessarily enlarge the region where damping is
  // active. Therefore, it is convenient to choose w > λ." w ≥ w_min and λ ≤ λ_max.
  const ScheduleParams& p = s->solver.schedule;
  if (!(p.w_min > p.lambda_max)) {
    std::ostringstream text;
    text << "w_min " << p.w_min << " <= lambda_max " << p.lambda_max
         << ": the paper (§3) says \"it is convenient to choose w > lambda\" (a much too low w "
            "would unnecessarily enlarge the region where damping is active); choose "
            "w_min > lambda_max";
    solver.Fail(solver.Key("w_min"), text.str());
  }
}

// The chain from the scenario's URDF, after checking that the task and the solver parameters
// fit it (what MakeSolver(s.solver_setup()) checks, without building the solver).
// Throws std::runtime_error as MakeSolver.
KinematicChain CheckedChain(const Scenario& s) {
  KinematicChain chain = KinematicChain::FromUrdfFile(s.urdf_path, s.base_link, s.tip_link);
  try {
    AugmentedTask task(s.TaskRows(), chain.num_joints());
    task.BindLinks(chain);
    CheckSolverParams(s.solver, task);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(s.file + ": " + e.what());
  }
  return chain;
}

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
  Require(spec.timeout >= 2 * s->solver.period && spec.timeout <= 10.0, block, "timeout",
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

}  // namespace

void SetSolverVariant(const std::string& variant, const std::string& sigma_of, Scenario* s) {
  SolverVariant v;
  SigmaOf o;
  if (!ParseSolverVariant(variant, &v)) {
    throw std::invalid_argument("must be wdls, dls, task_priority or pinv (value '" + variant +
                                "')");
  }
  if (!ParseSigmaOf(sigma_of, &o)) {
    throw std::invalid_argument("must be J or WJ (value '" + sigma_of + "')");
  }
  s->solver.variant = v;
  s->solver.sigma_of = o;
}

Scenario ReadScenarioFile(const std::string& path);

long Scenario::num_ticks() const { return std::lround(duration / solver.period); }

std::vector<TaskRow> Scenario::TaskRows() const {
  std::vector<TaskRow> rows;
  for (const ScenarioTask& t : tasks) rows.push_back(t.row);
  return rows;
}

std::vector<TrajectorySpec> Scenario::TrajectorySpecs() const {
  std::vector<TrajectorySpec> specs;
  for (const ScenarioTask& t : tasks) specs.push_back(t.reference);
  return specs;
}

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

Scenario LoadScenario(const std::string& path) {
  // Every check above names its key; a yaml-cpp exception that escapes them still names the file.
  try {
    return ReadScenarioFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": cannot read the scenario: " + e.what());
  }
}

Scenario ReadScenarioFile(const std::string& path) {
  struct stat info {};
  if (stat(path.c_str(), &info) != 0) throw std::runtime_error(path + ": no such scenario file");
  if (S_ISDIR(info.st_mode))
    throw std::runtime_error(path + ": is a directory, not a scenario file");
  std::ifstream file(path);
  if (!file) throw std::runtime_error(path + ": cannot open the scenario file for reading");
  YAML::Node root;
  try {
    root = YAML::Load(file);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": not valid YAML: " + e.what());
  }
  if (!root.IsDefined() || root.IsNull()) throw std::runtime_error(path + ": the file is empty");

  Scenario s;
  s.file = path;
  MapReader top(root, path, "");
  s.name = top.String("name");
  if (s.name.empty() || s.name.find_first_of("/ \t") != std::string::npos) {
    top.Fail("name", "must be a non-empty word without '/' or spaces", root["name"]);
  }
  s.description = top.String("description", "");
  s.claims = top.String("claims", "");
  if (s.claims == "none") s.claims.clear();  // a task of one's own: the generic checks only
  if (!s.claims.empty() && s.claims != "planar_line" && s.claims != "artificial_singularity" &&
      s.claims != "kinematic_singularity") {
    top.Fail("claims",
             "must be none, planar_line, artificial_singularity or kinematic_singularity (value '" +
                 s.claims + "')");
  }

  // Robot: URDF path relative to the scenario file.
  MapReader robot = top.Map("robot");
  s.urdf_path = robot.String("urdf");
  if (!s.urdf_path.empty() && s.urdf_path[0] != '/')
    s.urdf_path = DirName(path) + "/" + s.urdf_path;
  s.base_link = robot.String("base_link");
  s.tip_link = robot.String("tip_link");
  robot.CheckNoUnknownKeys();

  s.initial_q = top.Numbers("initial_q");

  // Tasks.
  const YAML::Node tasks = top.Get("tasks");
  if (!tasks.IsSequence() || tasks.size() == 0)
    top.Fail("tasks", "must be a non-empty list", tasks);
  std::vector<RowGroup> groups;  // per row: its part in a circle or rotation, if any
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    MapReader t(tasks[i], path, "tasks[" + std::to_string(i) + "]");
    const std::string priority = t.String("priority");
    TaskPriority p = TaskPriority::kEndEffector;
    if (priority == "constraint") {
      p = TaskPriority::kConstraint;
    } else if (priority != "end_effector") {
      t.Fail(t.Key("priority"), "must be end_effector or constraint (value '" + priority + "')");
    }
    ScenarioTask task;
    const std::string component = t.String("component");
    try {
      task.row = ParseTaskRow(component, p);
    } catch (const std::invalid_argument& e) {
      t.Fail(t.Key("component"), e.what());
    }
    if (t.Has("link")) {
      // A point on another link of the chain (its frame's origin): x, y or z in W.
      task.row.link = t.String("link");
      if (task.row.component != TaskComponent::kPositionX &&
          task.row.component != TaskComponent::kPositionY &&
          task.row.component != TaskComponent::kPositionZ) {
        t.Fail(t.Key("link"),
               "a row on another link must be x, y or z (component '" + component + "')");
      }
      task.row.name = task.row.link + "." + component;
    }
    groups.emplace_back();
    task.reference = ReadReference(t.Map("reference"), &groups.back());
    t.Number("gain", 0.0);  // read (and checked) with the solver section below
    t.CheckNoUnknownKeys();
    s.tasks.push_back(task);
  }
  ExpandRowGroups(path, &s.tasks, groups);
  for (std::size_t i = 0; i < s.tasks.size(); ++i) {
    try {
      ValidateTrajectorySpec(s.tasks[i].reference);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(path + ": key 'tasks[" + std::to_string(i) +
                               "].reference': " + e.what());
    }
  }

  // Solver.
  MapReader solver = top.Map("solver");
  s.solver.schedule.epsilon = solver.Number("epsilon");
  Require(s.solver.schedule.epsilon > 0.0, solver, "epsilon", "must be > 0",
          s.solver.schedule.epsilon);
  Require(s.solver.schedule.epsilon <= kMaxThreshold, solver, "epsilon", "must be <= 1",
          s.solver.schedule.epsilon);
  s.solver.schedule.lambda_max = solver.Number("lambda_max");
  Require(s.solver.schedule.lambda_max >= 0.0, solver, "lambda_max", "must be >= 0",
          s.solver.schedule.lambda_max);
  Require(s.solver.schedule.lambda_max <= kMaxThreshold, solver, "lambda_max", "must be <= 1",
          s.solver.schedule.lambda_max);
  s.solver.schedule.w_min = solver.Number("w_min");
  Require(s.solver.schedule.w_min > 0.0 && s.solver.schedule.w_min <= 1.0, solver, "w_min",
          "must be in (0, 1]", s.solver.schedule.w_min);
  s.solver.period = solver.Number("period", 0.001);
  Require(s.solver.period >= kMinPeriod && s.solver.period <= kMaxPeriod, solver, "period",
          "must be in [0.0001, 0.1] s (0.1 to 100 ms)", s.solver.period);
  const double gain = solver.Number("gain");
  Require(gain >= 0.0 && gain * s.solver.period < 1.0, solver, "gain",
          "must satisfy 0 <= gain * period < 1", gain);
  for (std::size_t i = 0; i < s.tasks.size(); ++i) {
    MapReader t(tasks[i], path, "tasks[" + std::to_string(i) + "]");
    s.tasks[i].gain = t.Number("gain", gain);
    Require(s.tasks[i].gain >= 0.0 && s.tasks[i].gain * s.solver.period < 1.0, t, "gain",
            "must satisfy 0 <= gain * period < 1", s.tasks[i].gain);
    s.solver.gain.push_back(s.tasks[i].gain);
  }
  const double sweeps = solver.Number("estimator_sweeps", 1);
  Require(sweeps >= 1 && sweeps <= 10 && sweeps == std::floor(sweeps), solver, "estimator_sweeps",
          "must be a whole number in 1..10", sweeps);
  s.solver.estimator_sweeps = static_cast<int>(sweeps);
  ReadSolverVariant(solver, &s);
  solver.CheckNoUnknownKeys();

  s.duration = top.Number("duration");
  Require(s.duration > 0.0 && s.duration <= kMaxDuration, top, "duration",
          "must be in (0, 86400] s (one day)", s.duration);

  const std::string timing = top.String("timing", "lockstep");
  if (timing == "realtime") {
    s.timing = TimingMode::kRealtime;
  } else if (timing != "lockstep") {
    top.Fail("timing", "must be realtime or lockstep (value '" + timing + "')");
  }

  // Plant.
  if (top.Has("plant")) {
    MapReader plant = top.Map("plant");
    ReadServoKeys(plant, &s);
    if (plant.Has("kp")) s.kp = plant.Numbers("kp");
    if (plant.Has("kd")) s.kd = plant.Numbers("kd");
    for (std::size_t i = 0; i < s.kp.size(); ++i) {
      Require(s.kp[i] >= 0.0 && s.kp[i] <= kMaxKp, plant, "kp[" + std::to_string(i) + "]",
              "must be in [0, 1e5] N·m/rad", s.kp[i]);
    }
    for (std::size_t i = 0; i < s.kd.size(); ++i) {
      Require(s.kd[i] >= 0.0 && s.kd[i] <= kMaxKd, plant, "kd[" + std::to_string(i) + "]",
              "must be in [0, 1e4] N·m·s/rad", s.kd[i]);
    }
    s.armature = plant.Number("armature", s.armature);
    Require(s.armature >= 0.0 && s.armature <= kMaxArmature, plant, "armature",
            "must be in [0, 100] kg·m²", s.armature);
    s.watchdog = plant.Number("watchdog", s.watchdog);
    Require(s.watchdog >= 2 * s.solver.period && s.watchdog <= kMaxWatchdog, plant, "watchdog",
            "must be in [2 periods, 1] s", s.watchdog);
    s.lockstep_timeout = plant.Number("lockstep_timeout", s.lockstep_timeout);
    Require(s.lockstep_timeout >= kMinLockstepTimeout && s.lockstep_timeout <= kMaxLockstepTimeout,
            plant, "lockstep_timeout", "must be in [0.01, 600] s", s.lockstep_timeout);
    plant.CheckNoUnknownKeys();
  }

  if (top.Has("lcm")) {
    MapReader lcm = top.Map("lcm");
    s.lcm_url = lcm.String("url", s.lcm_url);
    s.channel_prefix = lcm.String("channel_prefix", s.channel_prefix);
    if (s.lcm_url.empty()) lcm.Fail(lcm.Key("url"), "must not be empty");
    bool printable = s.channel_prefix.size() <= kMaxChannelPrefix;
    for (const char c : s.channel_prefix) printable = printable && c > ' ' && c < 0x7F;
    if (!printable) {
      lcm.Fail(lcm.Key("channel_prefix"),
               "must be at most 46 printable characters without spaces (value '" +
                   MapReader::Shorten(s.channel_prefix) + "')");
    }
    // Authentication key (docs/security.md): a path, relative to this file's folder. The file
    // itself is read (and checked) by plant and controller at start.
    s.auth_key_file = lcm.String("auth_key_file", "");
    if (!s.auth_key_file.empty() && s.auth_key_file[0] != '/') {
      s.auth_key_file = DirName(path) + "/" + s.auth_key_file;
    }
    lcm.CheckNoUnknownKeys();
  }

  if (top.Has("render")) {
    MapReader render = top.Map("render");
    if (render.Has("camera")) {
      MapReader camera = render.Map("camera");
      const std::vector<double> lookat = camera.Numbers("lookat");
      if (lookat.size() != 3) camera.Fail(camera.Key("lookat"), "must have 3 entries");
      for (int i = 0; i < 3; ++i) {
        Require(std::abs(lookat[i]) <= kMaxCameraDistance, camera,
                "lookat[" + std::to_string(i) + "]", "must be in [-1000, 1000] m", lookat[i]);
        s.camera.lookat[i] = lookat[i];
      }
      s.camera.distance = camera.Number("distance");
      Require(s.camera.distance > 0.0 && s.camera.distance <= kMaxCameraDistance, camera,
              "distance", "must be in (0, 1000] m", s.camera.distance);
      s.camera.azimuth = camera.Number("azimuth");
      Require(std::abs(s.camera.azimuth) <= 360.0, camera, "azimuth", "must be in [-360, 360] deg",
              s.camera.azimuth);
      s.camera.elevation = camera.Number("elevation");
      Require(std::abs(s.camera.elevation) <= 90.0, camera, "elevation", "must be in [-90, 90] deg",
              s.camera.elevation);
      s.camera.set = true;
      camera.CheckNoUnknownKeys();
    }
    render.CheckNoUnknownKeys();
  }
  ReadReferenceStream(top, &s);
  ReadBounds(top, &s);
  top.CheckNoUnknownKeys();

  // Cross-checks against the robot.
  const KinematicChain chain = [&] {
    try {
      return CheckedChain(s);
    } catch (const std::runtime_error& e) {
      // The URDF's own errors name the URDF: say which scenario and key led there.
      if (std::string(e.what()).rfind(path + ":", 0) == 0) throw;
      throw std::runtime_error(path + ": key 'robot': " + e.what());
    }
  }();
  const int n = chain.num_joints();
  if (static_cast<int>(s.initial_q.size()) != n) {
    top.Fail("initial_q", "has " + std::to_string(s.initial_q.size()) + " entries but " +
                              s.urdf_path + " has " + std::to_string(n) + " joints");
  }
  for (int i = 0; i < n; ++i) {
    const JointLimits& lim = chain.limits(i);
    if (s.initial_q[i] < lim.lower || s.initial_q[i] > lim.upper) {
      std::ostringstream v;
      v << s.initial_q[i];
      top.Fail(
          "initial_q[" + std::to_string(i) + "]",
          "outside the joint limits of " + chain.joint_names()[i] + " (value '" + v.str() + "')");
    }
  }
  CheckServoLimits(top, chain, &s);
  if (s.kp.empty()) s.kp.assign(n, 0.0);
  if (s.kd.empty()) s.kd.assign(n, 0.0);
  if (static_cast<int>(s.kp.size()) != n) top.Fail("plant.kp", "must have one entry per joint");
  if (static_cast<int>(s.kd.size()) != n) top.Fail("plant.kd", "must have one entry per joint");
  for (const ScenarioTask& t : s.tasks) {
    const bool orientation = t.row.component >= TaskComponent::kOrientationX &&
                             t.row.component <= TaskComponent::kOrientationZ;
    if (orientation && !t.reference.start_at_initial && t.reference.start != 0.0) {
      top.Fail("tasks", "orientation row '" + t.row.name +
                            "' is relative to the initial orientation: its start must be 0");
    }
  }
  return s;
}

void CheckSolverSetup(const Scenario& s) { CheckedChain(s); }

SolverSetup Scenario::solver_setup() const {
  SolverSetup setup;
  setup.urdf_path = urdf_path;
  setup.base_link = base_link;
  setup.tip_link = tip_link;
  setup.rows = TaskRows();
  setup.params = solver;
  setup.source = file;
  return setup;
}

}  // namespace augtask
