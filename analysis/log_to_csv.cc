#include "analysis/log_to_csv.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <stdexcept>

#include "analysis/log_to_csv_iiwa.h"
#include "core/output_file.h"
#include "core/augmented_task_solver.h"
#include "transport/event_log.h"
#include "transport/lcm_bus.h"
#include "transport/messages.h"

namespace augtask {

LogContents ReadRunLog(const Scenario& s, const std::string& prefix, const std::string& log_path,
                       const std::string& states_csv, const std::string& commands_csv,
                       const std::string& plant_status_csv) {
  EventLogReader log(log_path);
  // Outputs under temporary names, renamed only once the whole log has been read.
  std::unique_ptr<OutputFile> states_file, commands_file, plant_file;
  if (!states_csv.empty()) states_file = std::make_unique<OutputFile>(states_csv);
  if (!commands_csv.empty()) commands_file = std::make_unique<OutputFile>(commands_csv);
  if (!plant_status_csv.empty()) plant_file = std::make_unique<OutputFile>(plant_status_csv);
  FILE* const states_out = states_file ? states_file->get() : nullptr;
  FILE* const commands_out = commands_file ? commands_file->get() : nullptr;
  FILE* const plant_out = plant_file ? plant_file->get() : nullptr;
  if (plant_out) {
    std::fprintf(plant_out,
                 "utime_wall,ticks,ticks_on_time,deadline_misses,skipped_cycles,"
                 "rejected_commands,holding\n");
  }
  const Channels ch(prefix);
  AugmentedTaskSolver solver = MakeSolver(s.solver_setup());
  const int n = solver.num_joints();
  const int rows = solver.num_rows();
  if (states_out) {
    std::fprintf(states_out, "t,seq,holding");
    for (int i = 0; i < n; ++i) std::fprintf(states_out, ",q%d", i + 1);
    for (int i = 0; i < n; ++i) std::fprintf(states_out, ",v%d", i + 1);
    std::fprintf(states_out, ",utime_wall,session\n");
  }
  if (commands_out) {
    std::fprintf(commands_out, "seq_answered,utime_wall,hold");
    for (int i = 0; i < n; ++i) std::fprintf(commands_out, ",q%d", i + 1);
    std::fprintf(commands_out, "\n");
  }

  LogContents out;
  // States by (session, seq): the q a status refers to.
  std::map<std::pair<int64_t, int64_t>, VectorQ> q_by_seq;
  std::map<int64_t, int64_t> session_of_seq;  // last session seen for a seq
  std::vector<augtask_msgs::controller_status_t> statuses;
  augtask_msgs::joint_state_t state{};
  augtask_msgs::controller_status_t status{};
  augtask_msgs::joint_command_t command{};
  augtask_msgs::plant_status_t plant{};
  int64_t last_session = 0;
  // driver drake_iiwa: the arm's states are IIWA_STATUS, keyed by utime (log_to_csv_iiwa.h).
  const bool iiwa = s.driver == DriverKind::kDrakeIiwa;
  std::map<int64_t, VectorQ> q_by_utime;
  LogEvent event;
  while (log.Next(&event)) {
    if (iiwa && ReadIiwaEvent(event, n, states_out, commands_out, &q_by_utime, &out)) continue;
    const std::string& channel = event.channel;
    const uint8_t* data = event.data.data();
    const auto size = static_cast<uint32_t>(event.data.size());
    if (channel == ch.state) {
      if (Decode(data, size, &state) != Reject::kNone || CheckState(state, n) != Reject::kNone) {
        ++out.undecodable;
        continue;
      }
      ++out.states;
      last_session = state.session_id;
      VectorQ q(n);
      for (int i = 0; i < n; ++i) q[i] = state.position[i];
      q_by_seq[{state.session_id, state.seq}] = q;
      if (states_out) {
        std::fprintf(states_out, "%.15g,%lld,%d", state.utime_sim * 1e-6,
                     static_cast<long long>(state.seq), state.holding);
        for (int i = 0; i < n; ++i) std::fprintf(states_out, ",%.15g", state.position[i]);
        for (int i = 0; i < n; ++i) std::fprintf(states_out, ",%.15g", state.velocity[i]);
        std::fprintf(states_out, ",%lld,%lld\n", static_cast<long long>(state.utime_wall),
                     static_cast<long long>(state.session_id));
      }
    } else if (channel == ch.controller_status) {
      // (A negative seq would let the seq differences below overflow.)
      if (Decode(data, size, &status) != Reject::kNone || status.num_rows != rows ||
          status.seq_answered < 0) {
        ++out.undecodable;
        continue;
      }
      ++out.statuses;
      statuses.push_back(status);
      session_of_seq[status.seq_answered] = last_session;
    } else if (channel == ch.command) {
      if (Decode(data, size, &command) != Reject::kNone) {
        ++out.undecodable;
        continue;
      }
      ++out.commands;
      if (commands_out) {
        std::fprintf(commands_out, "%lld,%lld,%d", static_cast<long long>(command.seq_answered),
                     static_cast<long long>(command.utime_wall), command.hold);
        for (int i = 0; i < n && i < command.num_joints; ++i) {
          std::fprintf(commands_out, ",%.15g", command.position[i]);
        }
        std::fprintf(commands_out, "\n");
      }
    } else if (channel == ch.plant_status) {
      if (Decode(data, size, &plant) != Reject::kNone) {
        ++out.undecodable;
        continue;
      }
      ++out.plant_statuses;
      if (plant_out) {
        std::fprintf(plant_out, "%lld,%lld,%lld,%lld,%lld,%lld,%d\n",
                     static_cast<long long>(plant.utime_wall), static_cast<long long>(plant.ticks),
                     static_cast<long long>(plant.ticks_on_time),
                     static_cast<long long>(plant.deadline_misses),
                     static_cast<long long>(plant.skipped_cycles),
                     static_cast<long long>(plant.rejected_commands), plant.holding);
      }
    }
  }

  // Pair statuses with states; a status whose state was not logged is skipped.
  MatrixJ J(rows, n);
  bool first = true;
  int64_t seq0 = 0;
  int64_t previous = -1;
  for (const auto& st : statuses) {
    const VectorQ* q = nullptr;
    if (iiwa) {
      const auto it = q_by_utime.find(st.utime_sim);
      if (it != q_by_utime.end()) q = &it->second;
    } else {
      const auto it = q_by_seq.find({session_of_seq[st.seq_answered], st.seq_answered});
      if (it != q_by_seq.end()) q = &it->second;
    }
    if (q == nullptr) continue;
    if (first || st.seq_answered < previous) seq0 = st.seq_answered;  // start or restart
    first = false;
    previous = st.seq_answered;
    RunRecord r;
    r.t = static_cast<double>(st.seq_answered - seq0) * s.timing.period;
    r.q = *q;
    r.x_desired.resize(rows);
    r.x_actual.resize(rows);
    r.error.resize(rows);
    for (int i = 0; i < rows; ++i) {
      r.x_desired[i] = st.x_desired[i];
      r.x_actual[i] = st.x_actual[i];
      r.error[i] = st.error[i];
    }
    solver.CalcTaskJacobian(r.q, &J);
    r.sigma_hat = st.sigma_hat;
    r.sigma_exact = CalcExactSigmaMin(J);
    r.lambda = st.damping;
    r.w = st.w;
    r.status = st.status;
    out.records.push_back(r);
  }
  // The whole log was read: the CSVs appear.
  for (OutputFile* f : {states_file.get(), commands_file.get(), plant_file.get()}) {
    if (f != nullptr) f->Commit();
  }
  return out;
}

}  // namespace augtask
