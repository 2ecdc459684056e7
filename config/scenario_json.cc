#include "config/scenario_json.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "core/kinematic_chain.h"

namespace augtask {
namespace {

const char* ToString(TrajectoryType t) {
  switch (t) {
    case TrajectoryType::kConstant:
      return "constant";
    case TrajectoryType::kLine:
      return "line";
    case TrajectoryType::kTriangle:
      return "triangle";
    case TrajectoryType::kSine:
      return "sine";
    case TrajectoryType::kWaypoints:
      return "waypoints";
  }
  return "?";
}

}  // namespace

std::string ScenarioToJson(const Scenario& s) {
  using nlohmann::json;
  json tasks = json::array();
  for (const ScenarioTask& t : s.tasks) {
    const TrajectorySpec& r = t.reference;
    tasks.push_back(
        {{"component", t.row.name},
         {"priority", t.row.priority == TaskPriority::kConstraint ? "constraint" : "end_effector"},
         {"joint", t.row.joint},
         {"frame", t.row.tool_frame ? "tool" : "world"},
         {"gain", t.gain},
         {"reference",
          {{"type", ToString(r.type)},
           {"start", r.start_at_initial ? json(nullptr) : json(r.start)},
           {"velocity", r.velocity},
           {"amplitude", r.amplitude},
           {"period", r.period},
           {"phase", r.phase},
           {"offset", r.offset},
           {"times", r.times},
           {"values", r.values}}}});
  }
  json camera = nullptr;
  if (s.camera.set) {
    camera = {{"lookat", {s.camera.lookat[0], s.camera.lookat[1], s.camera.lookat[2]}},
              {"distance", s.camera.distance},
              {"azimuth", s.camera.azimuth},
              {"elevation", s.camera.elevation}};
  }
  json stream = nullptr;
  if (s.reference_stream.enabled) {
    const ReferenceStreamSpec& r = s.reference_stream;
    json rows = json::array();
    for (const int i : r.rows) rows.push_back(s.tasks[i].row.name);
    stream = {{"rows", rows},
              {"row_indices", r.rows},
              {"channel", s.channel_prefix + "reference"},
              {"publisher_id", r.publisher_id},
              {"timeout", r.timeout},
              {"extrapolate", r.extrapolate},
              {"max_rate", r.max_rate},
              {"max_offset", r.max_offset}};
  }
  // The chain's joints with their limits (null where the URDF has none: continuous joints).
  auto finite = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  json joints = json::array();
  const KinematicChain chain =
      s.chain ? *s.chain : KinematicChain::FromUrdfFile(s.urdf_path, s.base_link, s.tip_link);
  for (int i = 0; i < chain.num_joints(); ++i) {
    const JointLimits& lim = chain.limits(i);
    joints.push_back({{"name", chain.joint_names()[i]},
                      {"lower", finite(lim.lower)},
                      {"upper", finite(lim.upper)},
                      {"velocity", finite(lim.velocity)},
                      {"velocity_limit", i < static_cast<int>(s.velocity_limit.size())
                                             ? finite(s.velocity_limit[i])
                                             : json(nullptr)}});
  }
  std::vector<std::vector<double>> tool_rotation(3, std::vector<double>(3));
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) tool_rotation[r][c] = s.tool.linear()(r, c);
  }
  // Unset bounds are null.
  auto bound = [](double v) { return v < 0 ? json(nullptr) : json(v); };
  const json bounds = {{"max_e_pos", bound(s.bounds.max_e_pos)},
                       {"max_e_rot", bound(s.bounds.max_e_rot)},
                       {"max_e_constraint", bound(s.bounds.max_e_constraint)},
                       {"max_joint_speed", bound(s.bounds.max_joint_speed)},
                       {"after", s.bounds.after}};
  const json out = {
      {"file", s.file},
      {"name", s.name},
      {"description", s.description},
      {"claims", s.claims},
      {"robot",
       {{"urdf", s.urdf_path},
        {"base_link", s.base_link},
        {"tip_link", s.tip_link},
        {"tool",
         {{"xyz", {s.tool.translation().x(), s.tool.translation().y(), s.tool.translation().z()}},
          {"rotation", tool_rotation}}},
        {"package_dirs", s.package_dirs},
        {"joints", joints}}},
      {"initial_q", s.initial_q},
      {"tasks", tasks},
      {"solver",
       {{"epsilon", s.solver.schedule.epsilon},
        {"lambda_max", s.solver.schedule.lambda_max},
        {"w_min", s.solver.schedule.w_min},
        {"period", s.timing.period},
        {"estimator_sweeps", s.solver.estimator_sweeps},
        {"position_margin", s.solver.limits.position_margin},
        {"joint_centring", s.solver.joint_centring},
        {"variant", ToString(s.solver.variant)},
        {"sigma_of", ToString(s.solver.sigma_of)}}},
      {"duration", s.duration},
      {"timing", ToString(s.timing.mode)},
      {"plant",
       {{"servo", ToString(s.servo)},
        {"kp", s.kp},
        {"kd", s.kd},
        {"armature", s.armature},
        {"bandwidth", s.servo_bandwidth},
        {"substeps", s.servo_substeps},
        {"velocity_limit", s.velocity_limit},
        {"acceleration_limit", s.acceleration_limit},
        {"jerk_limit", s.jerk_limit},
        {"watchdog", s.watchdog},
        {"lockstep_timeout", s.lockstep_timeout}}},
      {"lcm",
       {{"url", s.lcm_url},
        {"channel_prefix", s.channel_prefix},
        {"auth_key_file", s.auth_key_file}}},
      {"render", {{"camera", camera}}},
      {"reference_stream", stream},
      {"bounds", bounds},
  };
  return out.dump(2);
}

}  // namespace augtask
