#include "core/solver_params.h"

#include <stdexcept>

#include "core/task_priority.h"

namespace augtask {

const char* ToString(SolverVariant variant) {
  switch (variant) {
    case SolverVariant::kWdls:
      return "wdls";
    case SolverVariant::kDls:
      return "dls";
    case SolverVariant::kTaskPriority:
      return "task_priority";
    case SolverVariant::kPinv:
      return "pinv";
  }
  return "?";
}

const char* ToString(SigmaOf sigma_of) { return sigma_of == SigmaOf::kJ ? "J" : "WJ"; }

bool ParseSolverVariant(const std::string& text, SolverVariant* out) {
  for (SolverVariant v : {SolverVariant::kWdls, SolverVariant::kDls, SolverVariant::kTaskPriority,
                          SolverVariant::kPinv}) {
    if (text == ToString(v)) {
      *out = v;
      return true;
    }
  }
  return false;
}

bool ParseSigmaOf(const std::string& text, SigmaOf* out) {
  if (text == "J") {
    *out = SigmaOf::kJ;
  } else if (text == "WJ") {
    *out = SigmaOf::kWeightedJ;
  } else {
    return false;
  }
  return true;
}

void CheckSolverParams(const SolverParams& params, double period, const AugmentedTask& task) {
  const ScheduleParams& s = params.schedule;
  if (!(s.epsilon > 0.0)) throw std::invalid_argument("epsilon must be > 0");
  if (!(s.lambda_max >= 0.0)) throw std::invalid_argument("lambda_max must be >= 0");
  if (!(s.w_min > 0.0 && s.w_min <= 1.0)) throw std::invalid_argument("w_min must be in (0, 1]");
  if (!(period > 0.0)) throw std::invalid_argument("period must be > 0");
  if (static_cast<int>(params.gain.size()) != task.num_rows()) {
    throw std::invalid_argument("the gain K needs one entry per task row");
  }
  for (int i = 0; i < task.num_rows(); ++i) {
    const double k = params.gain[static_cast<std::size_t>(i)];
    if (!(k >= 0.0 && k * period < 1.0)) {
      throw std::invalid_argument("gain K of row '" + task.row(i).name +
                                  "' must satisfy 0 <= K * period < 1");
    }
  }
  if (!(params.joint_centring >= 0.0 && params.joint_centring * period < 1.0)) {
    throw std::invalid_argument("joint_centring must satisfy 0 <= joint_centring * period < 1");
  }
  const StepLimitParams& lim = params.limits;
  if (!(lim.position_margin >= 0.0 && lim.position_margin <= 1.0)) {
    throw std::invalid_argument("limits: position_margin must be in [0, 1]");
  }
  const std::vector<double>* lists[2] = {&lim.velocity, &lim.acceleration};
  const char* names[2] = {"velocity", "acceleration"};
  for (int k = 0; k < 2; ++k) {
    const auto size = static_cast<int>(lists[k]->size());
    if (size != 0 && size != task.num_joints()) {
      throw std::invalid_argument(std::string("limits: ") + names[k] +
                                  " needs none or one entry per joint");
    }
    for (double v : *lists[k]) {
      if (!(v > 0.0)) throw std::invalid_argument(std::string("limits: ") + names[k] +
                                                  " must be > 0 on every joint");
    }
  }
  // The task-priority step (eq. 6) checks its rows when built: build one to ask it.
  if (params.variant == SolverVariant::kTaskPriority) {
    const TaskPrioritySolver check(task.constraint_mask(), task.num_joints());
  }
}

}  // namespace augtask
