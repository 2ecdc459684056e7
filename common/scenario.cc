#include "common/scenario.h"

#include <sys/stat.h>

#include <cmath>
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
      text = std::string(" (value '") + out.c_str() + "')";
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
    std::size_t used = 0;
    try {
      number = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != text.size() || used == 0) {
      static const std::regex kPi(R"(^\s*(-)?\s*(?:([0-9.]+)\s*\*\s*)?pi\s*(?:/\s*([0-9.]+))?\s*$)");
      std::smatch m;
      if (!std::regex_match(text, m, kPi)) Fail(key, "must be a number (or like -3*pi/8)", value);
      number = M_PI;
      if (m[2].matched) number *= std::stod(m[2].str());
      if (m[3].matched) number /= std::stod(m[3].str());
      if (m[1].matched) number = -number;
    }
    if (!std::isfinite(number)) Fail(key, "must be finite", value);
    return number;
  }

  // Every key present must have been read.
  void CheckNoUnknownKeys() const {
    for (const auto& entry : node_) {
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
  } else if (type == "triangle") {
    spec.type = TrajectoryType::kTriangle;
    spec.amplitude = map.Number("amplitude");
    spec.period = map.Number("period");
    Require(spec.period > 0.0, map, "period", "must be > 0", spec.period);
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
    }
  }
  map.CheckNoUnknownKeys();
  return spec;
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
  s.solver.schedule.lambda_max = solver.Number("lambda_max");
  Require(s.solver.schedule.lambda_max >= 0.0, solver, "lambda_max", "must be >= 0",
          s.solver.schedule.lambda_max);
  s.solver.schedule.w_min = solver.Number("w_min");
  Require(s.solver.schedule.w_min > 0.0 && s.solver.schedule.w_min <= 1.0, solver, "w_min",
          "must be in (0, 1]", s.solver.schedule.w_min);
  s.solver.period = solver.Number("period", 0.001);
  Require(s.solver.period > 0.0 && s.solver.period <= 0.1, solver, "period",
          "must be in (0, 0.1] s", s.solver.period);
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
  Require(s.duration > 0.0 && s.duration <= 3600.0, top, "duration", "must be in (0, 3600] s",
          s.duration);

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
    s.armature = plant.Number("armature", s.armature);
    Require(s.armature >= 0.0, plant, "armature", "must be >= 0", s.armature);
    s.watchdog = plant.Number("watchdog", s.watchdog);
    Require(s.watchdog >= 2 * s.solver.period && s.watchdog <= 10.0, plant, "watchdog",
            "must be in [2 periods, 10] s", s.watchdog);
    s.lockstep_timeout = plant.Number("lockstep_timeout", s.lockstep_timeout);
    Require(s.lockstep_timeout > 0.0 && s.lockstep_timeout <= 600.0, plant, "lockstep_timeout",
            "must be in (0, 600] s", s.lockstep_timeout);
    plant.CheckNoUnknownKeys();
  }

  if (top.Has("lcm")) {
    MapReader lcm = top.Map("lcm");
    s.lcm_url = lcm.String("url", s.lcm_url);
    s.channel_prefix = lcm.String("channel_prefix", s.channel_prefix);
    lcm.CheckNoUnknownKeys();
  }

  if (top.Has("render")) {
    MapReader render = top.Map("render");
    if (render.Has("camera")) {
      MapReader camera = render.Map("camera");
      const std::vector<double> lookat = camera.Numbers("lookat");
      if (lookat.size() != 3) camera.Fail(camera.Key("lookat"), "must have 3 entries");
      for (int i = 0; i < 3; ++i) s.camera.lookat[i] = lookat[i];
      s.camera.distance = camera.Number("distance");
      Require(s.camera.distance > 0.0, camera, "distance", "must be > 0", s.camera.distance);
      s.camera.azimuth = camera.Number("azimuth");
      s.camera.elevation = camera.Number("elevation");
      s.camera.set = true;
      camera.CheckNoUnknownKeys();
    }
    render.CheckNoUnknownKeys();
  }
  top.CheckNoUnknownKeys();

  // Cross-checks against the robot.
  const AugmentedTaskSolver solver_check = MakeSolver(s);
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
