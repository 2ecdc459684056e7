#include "common/scenario.h"

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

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

TrajectorySpec ReadReference(MapReader map) {
  TrajectorySpec spec;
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
  } else {
    map.Fail(map.Key("type"), "must be one of constant, line, triangle (value '" + type + "')");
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

}  // namespace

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
const char* ToString(ServoMode mode) { return mode == ServoMode::kIdeal ? "ideal" : "pd"; }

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
  if (S_ISDIR(info.st_mode)) throw std::runtime_error(path + ": is a directory, not a scenario file");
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
  if (!s.claims.empty() && s.claims != "planar_line" && s.claims != "artificial_singularity" &&
      s.claims != "kinematic_singularity") {
    top.Fail("claims",
             "must be planar_line, artificial_singularity or kinematic_singularity (value '" +
                 s.claims + "')");
  }

  // Robot: URDF path relative to the scenario file.
  MapReader robot = top.Map("robot");
  s.urdf_path = robot.String("urdf");
  if (!s.urdf_path.empty() && s.urdf_path[0] != '/') s.urdf_path = DirName(path) + "/" + s.urdf_path;
  s.base_link = robot.String("base_link");
  s.tip_link = robot.String("tip_link");
  robot.CheckNoUnknownKeys();

  s.initial_q = top.Numbers("initial_q");

  // Tasks.
  const YAML::Node tasks = top.Get("tasks");
  if (!tasks.IsSequence() || tasks.size() == 0) top.Fail("tasks", "must be a non-empty list", tasks);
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
    task.reference = ReadReference(t.Map("reference"));
    t.Number("gain", 0.0);  // read (and checked) with the solver section below
    t.CheckNoUnknownKeys();
    s.tasks.push_back(task);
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
    const std::string servo = plant.String("servo", "ideal");
    if (servo == "pd") {
      s.servo = ServoMode::kPd;
    } else if (servo != "ideal") {
      plant.Fail(plant.Key("servo"), "must be ideal or pd (value '" + servo + "')");
    }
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
  top.CheckNoUnknownKeys();

  // Cross-checks against the robot.
  const AugmentedTaskSolver solver_check = [&] {
    try {
      return MakeSolver(s);
    } catch (const std::runtime_error& e) {
      // The URDF's own errors name the URDF: say which scenario and key led there.
      if (std::string(e.what()).rfind(path + ":", 0) == 0) throw;
      throw std::runtime_error(path + ": key 'robot': " + e.what());
    }
  }();
  const int n = solver_check.num_joints();
  if (static_cast<int>(s.initial_q.size()) != n) {
    top.Fail("initial_q", "has " + std::to_string(s.initial_q.size()) + " entries but " +
                              s.urdf_path + " has " + std::to_string(n) + " joints");
  }
  for (int i = 0; i < n; ++i) {
    const JointLimits& lim = solver_check.chain().limits(i);
    if (s.initial_q[i] < lim.lower || s.initial_q[i] > lim.upper) {
      std::ostringstream v;
      v << s.initial_q[i];
      top.Fail("initial_q[" + std::to_string(i) + "]",
               "outside the joint limits of " + solver_check.chain().joint_names()[i] +
                   " (value '" + v.str() + "')");
    }
  }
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

AugmentedTaskSolver MakeSolver(const Scenario& s) {
  KinematicChain chain = KinematicChain::FromUrdfFile(s.urdf_path, s.base_link, s.tip_link);
  const int n = chain.num_joints();
  try {
    AugmentedTask task(s.TaskRows(), n);
    return AugmentedTaskSolver(std::move(chain), std::move(task), s.solver);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(s.file + ": " + e.what());
  }
}

}  // namespace augtask
