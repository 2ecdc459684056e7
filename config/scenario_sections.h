#pragma once

// The scenario loader's sections (internal to config/): LoadScenario (scenario.cc) reads the
// top level and calls these in the file's order, so that the first problem found is the one
// reported. Each throws std::runtime_error "FILE: key 'K': PROBLEM (value 'V')".

#include <string>
#include <vector>

#include "config/scenario.h"
#include "config/yaml_reader.h"
#include "core/kinematic_chain.h"

namespace augtask {

/// A reference that spans several rows: a circle in the plane of two rows, or a rotation about
/// an axis at a rate on the orientation rows. One row carries the numbers ("primary"); the others
/// say only {type: circle} or {type: rotation} ("partner").
struct RowGroup {
  std::string kind;  ///< "", "circle" or "rotation"
  bool primary = false;
  std::string key;                 ///< the reference's key path, for messages
  std::vector<std::string> plane;  ///< circle: the two rows' components, e.g. [x, z]
  double radius = 0.0, period = 1.0, phase = 0.0;
  std::vector<double> centre_offset;  ///< circle: from the start point (empty: on the circle)
  std::vector<double> axis;           ///< rotation: unit axis in W (normalised here)
  double rate = 0.0;                  ///< rotation: rad/s
};

// scenario_reference.cc: one row's reference; a circle or rotation is left to ExpandRowGroups.
TrajectorySpec ReadReference(MapReader map, RowGroup* group);
/// Fills in the rows of each circle and rotation from its primary row.
void ExpandRowGroups(const std::string& file, std::vector<ScenarioTask>* tasks,
                     const std::vector<RowGroup>& groups);

// scenario_tasks.cc: tasks (rows and references; each row's gain is read with the solver).
void ReadTasks(MapReader& top, Scenario* s);
/// The checks of the rows that come after the robot's (orientation rows start at 0).
void CheckTasksAfterRobot(MapReader& top, const Scenario& s);

// scenario_solver.cc: solver, with the rows' gains.
void ReadSolver(MapReader& top, Scenario* s);
/// The chain of the scenario's URDF, after checking that the task and the solver parameters
/// fit it (what MakeSolver(s.solver_setup()) checks, without building the solver).
KinematicChain CheckedChain(const Scenario& s);

// scenario_feasibility.cc: what would make the first ticks fully damped or failed (more rows
// than joints, fewer without damping: errors; fewer rows than joints, a singular start, a start
// inside the limits' margin: warnings into s->warnings; docs/scenario.md "Feasibility at load").
/// σ below this (m or rad per rad) at initial_q: the start is singular for the task.
inline constexpr double kSingularStart = 1e-6;
void CheckFeasibility(MapReader& top, const KinematicChain& chain, Scenario* s);

// scenario_plant.cc: plant (servo, gains, driver limits, watchdog); the per-joint checks
// against the chain.
void ReadPlant(MapReader& top, Scenario* s);
void CheckPlantOnChain(MapReader& top, const KinematicChain& chain, Scenario* s);

// scenario_stream.cc: reference_stream.
void ReadReferenceStream(MapReader& top, Scenario* s);

// scenario_driver.cc: driver (before the solver: its period is solver.period's default), and
// the check that solver.period is the driver's.
void ReadDriver(MapReader& top, Scenario* s);
void CheckDriverPeriod(MapReader& top, const Scenario& s);

// scenario_bounds.cc: bounds.
void ReadBounds(MapReader& top, Scenario* s);

}  // namespace augtask
