// LoadScenario: the scenario file's top level (name, robot, duration, timing, lcm, render) and
// its sections in the file's order (scenario_sections.h), then the checks against the robot.
#include "config/scenario.h"

#include <yaml-cpp/yaml.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "config/scenario_limits.h"
#include "config/scenario_sections.h"
#include "config/yaml_hygiene.h"
#include "core/bounded_file.h"
#include "core/kinematic_chain.h"

namespace augtask {
namespace {

// The file as YAML, or a message naming it: missing, a folder, unreadable, bad YAML, empty.
YAML::Node LoadYamlFile(const std::string& path) {
  // Bounded (1 MiB) and a regular file before the YAML parser sees a byte (core/bounded_file.h).
  const std::string text = ReadBoundedFile(path, kMaxScenarioBytes, "scenario");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": not valid YAML: " + e.what());
  }
  if (!root.IsDefined() || root.IsNull()) throw std::runtime_error(path + ": the file is empty");
  CheckYamlHygiene(root, path);  // duplicate keys, UTF-8, scalar sizes (yaml_hygiene.h)
  return root;
}

// name, description, claims.
void ReadHeader(MapReader& top, const YAML::Node& root, Scenario* s) {
  s->name = top.String("name");
  if (!IsSafeFileName(s->name)) top.Fail("name", kSafeFileNameRule, root["name"]);
  s->description = top.String("description", "");
  s->claims = top.String("claims", "");
  if (s->claims == "none") s->claims.clear();  // a task of one's own: the generic checks only
  if (!s->claims.empty() && s->claims != "planar_line" && s->claims != "artificial_singularity" &&
      s->claims != "kinematic_singularity") {
    top.Fail("claims",
             "must be none, planar_line, artificial_singularity or kinematic_singularity (value '" +
                 s->claims + "')");
  }
}

// robot: the URDF path relative to the scenario file, and the chain's links.
void ReadRobot(MapReader& top, Scenario* s) {
  MapReader robot = top.Map("robot");
  s->urdf_path = robot.String("urdf");
  if (!s->urdf_path.empty() && s->urdf_path[0] != '/')
    s->urdf_path = DirName(top.file()) + "/" + s->urdf_path;
  s->base_link = robot.String("base_link");
  s->tip_link = robot.String("tip_link");
  if (robot.Has("package_dirs")) {
    // Folders for package://NAME meshes (holding NAME, or named NAME), relative to this file.
    const YAML::Node dirs = robot.Get("package_dirs");
    if (!dirs.IsSequence()) robot.Fail(robot.Key("package_dirs"), "must be a list of folders", dirs);
    for (std::size_t i = 0; i < dirs.size(); ++i) {
      const std::string key = robot.Key("package_dirs") + "[" + std::to_string(i) + "]";
      if (!dirs[i].IsScalar()) robot.Fail(key, "must be a folder", dirs[i]);
      std::string dir = dirs[i].as<std::string>();
      if (!dir.empty() && dir[0] != '/') dir = DirName(top.file()) + "/" + dir;
      struct stat info {};
      if (stat(dir.c_str(), &info) != 0 || !S_ISDIR(info.st_mode)) {
        robot.Fail(key, "no such folder: " + dir, dirs[i]);
      }
      s->package_dirs.push_back(dir);
    }
  }
  if (robot.Has("tool")) {
    // The tool frame: the end effector at xyz (m), rpy (rad, URDF's roll-pitch-yaw) in tip_link.
    MapReader tool = robot.Map("tool");
    const std::vector<double> xyz = tool.Has("xyz") ? tool.Numbers("xyz") : std::vector<double>(3);
    const std::vector<double> rpy = tool.Has("rpy") ? tool.Numbers("rpy") : std::vector<double>(3);
    if (xyz.size() != 3) tool.Fail(tool.Key("xyz"), "must be 3 numbers (m)");
    if (rpy.size() != 3) tool.Fail(tool.Key("rpy"), "must be 3 numbers (rad)");
    for (double v : xyz) Require(std::abs(v) <= 10.0, tool, "xyz", "each in [-10, 10] m", v);
    tool.CheckNoUnknownKeys();
    s->tool = Eigen::Isometry3d::Identity();
    s->tool.translation() = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
    s->tool.linear() = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                        Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                        Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                           .toRotationMatrix();
  }
  robot.CheckNoUnknownKeys();
}

// duration and the timing mode.
void ReadRun(MapReader& top, Scenario* s) {
  s->duration = top.Number("duration");
  Require(s->duration > 0.0 && s->duration <= kMaxDuration, top, "duration", kDurationRange,
          s->duration);
  const std::string timing = top.String("timing", ToString(TimingMode::kLockstep));
  if (!ParseTimingMode(timing, &s->timing.mode)) {
    top.Fail("timing", "must be " + TimingModeChoices() + " (value '" + timing + "')");
  }
}

// lcm: URL, channel prefix, the authentication key's file.
void ReadLcm(MapReader& top, Scenario* s) {
  if (!top.Has("lcm")) return;
  MapReader lcm = top.Map("lcm");
  s->lcm_url = lcm.String("url", s->lcm_url);
  s->channel_prefix = lcm.String("channel_prefix", s->channel_prefix);
  if (s->lcm_url.empty()) lcm.Fail(lcm.Key("url"), "must not be empty");
  bool printable = s->channel_prefix.size() <= kMaxChannelPrefix;
  for (const char c : s->channel_prefix) printable = printable && c > ' ' && c < 0x7F;
  if (!printable) {
    lcm.Fail(lcm.Key("channel_prefix"),
             "must be at most 46 printable characters without spaces (value '" +
                 MapReader::Shorten(s->channel_prefix) + "')");
  }
  // Authentication key (docs/security.md): a path, relative to this file's folder. The file
  // itself is read (and checked) by plant and controller at start.
  s->auth_key_file = lcm.String("auth_key_file", "");
  if (!s->auth_key_file.empty() && s->auth_key_file[0] != '/') {
    s->auth_key_file = DirName(top.file()) + "/" + s->auth_key_file;
  }
  lcm.CheckNoUnknownKeys();
}

// render: the camera.
void ReadRender(MapReader& top, Scenario* s) {
  if (!top.Has("render")) return;
  MapReader render = top.Map("render");
  if (render.Has("camera")) {
    MapReader camera = render.Map("camera");
    const std::vector<double> lookat = camera.Numbers("lookat");
    if (lookat.size() != 3) camera.Fail(camera.Key("lookat"), "must have 3 entries");
    for (int i = 0; i < 3; ++i) {
      Require(std::abs(lookat[i]) <= kMaxCameraDistance, camera,
              "lookat[" + std::to_string(i) + "]", "must be in [-1000, 1000] m", lookat[i]);
      s->camera.lookat[i] = lookat[i];
    }
    s->camera.distance = camera.Number("distance");
    Require(s->camera.distance > 0.0 && s->camera.distance <= kMaxCameraDistance, camera,
            "distance", "must be in (0, 1000] m", s->camera.distance);
    s->camera.azimuth = camera.Number("azimuth");
    Require(std::abs(s->camera.azimuth) <= 360.0, camera, "azimuth", "must be in [-360, 360] deg",
            s->camera.azimuth);
    s->camera.elevation = camera.Number("elevation");
    Require(std::abs(s->camera.elevation) <= 90.0, camera, "elevation", "must be in [-90, 90] deg",
            s->camera.elevation);
    s->camera.set = true;
    camera.CheckNoUnknownKeys();
  }
  render.CheckNoUnknownKeys();
}

// The checks against the robot: the chain fits the task and solver, initial_q has one entry
// per joint within its limits, the plant's per-joint settings fit.
void CheckOnRobot(MapReader& top, Scenario* s) {
  const std::string& path = top.file();
  s->chain.reset();  // a reloaded scenario's URDF may have changed
  s->chain = std::make_shared<const KinematicChain>([&] {
    try {
      return CheckedChain(*s);
    } catch (const std::runtime_error& e) {
      // The URDF's own errors name the URDF: say which scenario and key led there.
      if (std::string(e.what()).rfind(path + ":", 0) == 0) throw;
      throw std::runtime_error(path + ": key 'robot': " + e.what());
    }
  }());
  const KinematicChain& chain = *s->chain;
  const int n = chain.num_joints();
  if (static_cast<int>(s->initial_q.size()) != n) {
    top.Fail("initial_q", "has " + std::to_string(s->initial_q.size()) + " entries but " +
                              s->urdf_path + " has " + std::to_string(n) + " joints");
  }
  for (int i = 0; i < n; ++i) {
    const JointLimits& lim = chain.limits(i);
    if (s->initial_q[i] < lim.lower || s->initial_q[i] > lim.upper) {
      std::ostringstream v;
      v << s->initial_q[i];
      top.Fail(
          "initial_q[" + std::to_string(i) + "]",
          "outside the joint limits of " + chain.joint_names()[i] + " (value '" + v.str() + "')");
    }
  }
  CheckPlantOnChain(top, chain, s);
  CheckFeasibility(top, chain, s);
}

Scenario ReadScenarioFile(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  Scenario s;
  s.file = path;
  MapReader top(root, path, "");
  ReadHeader(top, root, &s);
  ReadRobot(top, &s);
  s.initial_q = top.Numbers("initial_q");
  ReadTasks(top, &s);
  ReadDriver(top, &s);
  ReadSolver(top, &s);
  CheckDriverPeriod(top, s);
  ReadRun(top, &s);
  ReadPlant(top, &s);
  ReadLcm(top, &s);
  ReadRender(top, &s);
  ReadReferenceStream(top, &s);
  ReadBounds(top, &s);
  top.CheckNoUnknownKeys();
  CheckOnRobot(top, &s);
  CheckTasksAfterRobot(top, s);
  return s;
}

}  // namespace

Scenario LoadScenario(const std::string& path) {
  // Every check names its key; a yaml-cpp exception that escapes them still names the file.
  try {
    return ReadScenarioFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": cannot read the scenario: " + e.what());
  }
}

void PrintScenarioWarnings(const char* name, const Scenario& s) {
  for (const std::string& w : s.warnings) std::fprintf(stderr, "%s: warning: %s\n", name, w.c_str());
}

long Scenario::num_ticks() const { return std::lround(duration / timing.period); }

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

}  // namespace augtask
