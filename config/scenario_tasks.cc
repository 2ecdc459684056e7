// The scenario's tasks (docs/scenario.md "Tasks"): the rows of the augmented task, each with its
// priority, component (optionally on another link) and reference.
#include <stdexcept>

#include "config/scenario_sections.h"

namespace augtask {
namespace {

// tasks[i] but its reference and gain: the row.
TaskRow ReadRow(MapReader& t) {
  const std::string priority = t.String("priority");
  TaskPriority p = TaskPriority::kEndEffector;
  if (priority == "constraint") {
    p = TaskPriority::kConstraint;
  } else if (priority != "end_effector") {
    t.Fail(t.Key("priority"), "must be end_effector or constraint (value '" + priority + "')");
  }
  TaskRow row;
  const std::string component = t.String("component");
  try {
    row = ParseTaskRow(component, p);
  } catch (const std::invalid_argument& e) {
    t.Fail(t.Key("component"), e.what());
  }
  if (t.Has("link")) {
    // A point on another link of the chain (its frame's origin): x, y or z in W.
    row.link = t.String("link");
    if (row.component != TaskComponent::kPositionX && row.component != TaskComponent::kPositionY &&
        row.component != TaskComponent::kPositionZ) {
      t.Fail(t.Key("link"),
             "a row on another link must be x, y or z (component '" + component + "')");
    }
    row.name = row.link + "." + component;
  }
  const std::string frame = t.String("frame", "world");
  if (frame != "world" && frame != "tool") {
    t.Fail(t.Key("frame"), "must be world or tool (value '" + frame + "')");
  }
  const bool orientation = row.component >= TaskComponent::kOrientationX &&
                           row.component <= TaskComponent::kOrientationZ;
  if (frame == "tool" && !orientation) {
    t.Fail(t.Key("frame"), "only orientation rows (rx, ry, rz) can be in the tool frame "
                           "(component '" + component + "')");
  }
  row.tool_frame = frame == "tool";
  return row;
}

}  // namespace

void ReadTasks(MapReader& top, Scenario* s) {
  const std::string& path = top.file();
  const YAML::Node tasks = top.Get("tasks");
  if (!tasks.IsSequence() || tasks.size() == 0)
    top.Fail("tasks", "must be a non-empty list", tasks);
  std::vector<RowGroup> groups;  // per row: its part in a circle or rotation, if any
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    MapReader t(tasks[i], path, "tasks[" + std::to_string(i) + "]");
    ScenarioTask task;
    task.row = ReadRow(t);
    groups.emplace_back();
    task.reference = ReadReference(t.Map("reference"), &groups.back());
    t.Number("gain", 0.0);  // read (and checked) with the solver section (ReadSolver)
    t.CheckNoUnknownKeys();
    s->tasks.push_back(task);
  }
  ExpandRowGroups(path, &s->tasks, groups);
  for (std::size_t i = 0; i < s->tasks.size(); ++i) {
    try {
      ValidateTrajectorySpec(s->tasks[i].reference);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(path + ": key 'tasks[" + std::to_string(i) +
                               "].reference': " + e.what());
    }
  }
}

void CheckTasksAfterRobot(MapReader& top, const Scenario& s) {
  for (const ScenarioTask& t : s.tasks) {
    const bool orientation = t.row.component >= TaskComponent::kOrientationX &&
                             t.row.component <= TaskComponent::kOrientationZ;
    if (orientation && !t.reference.start_at_initial && t.reference.start != 0.0) {
      top.Fail("tasks", "orientation row '" + t.row.name +
                            "' is relative to the initial orientation: its start must be 0");
    }
  }
}

}  // namespace augtask
