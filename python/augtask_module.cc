// Python bindings of augtask::core: the chain from a URDF, the augmented task, the references,
// the tick (eq. 12 with eqs. 19-20), and the pieces for a Jacobian of your own (σ̂ estimator,
// schedule, WDLS solve). numpy arrays in and out; the numbers are the C++ tick's, bit for bit.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "augtask/augtask.h"
#ifdef AUGTASK_PYTHON_SCENARIO
#include "config/scenario.h"
#endif

namespace py = pybind11;

namespace augtask {
namespace {

// Checks a numpy vector's size against what the solver expects (a Python error, not a crash).
void CheckSize(const char* what, Eigen::Index got, Eigen::Index want) {
  if (got != want) {
    throw py::value_error(std::string(what) + ": size " + std::to_string(got) + ", expected " +
                          std::to_string(want));
  }
}

// Rows given as names: end-effector rows first ("x", "rz", ...), then constraint rows ("q3").
std::vector<TaskRow> MakeRows(const std::vector<std::string>& end_effector,
                              const std::vector<std::string>& constraint) {
  std::vector<TaskRow> rows;
  for (const std::string& c : end_effector)
    rows.push_back(ParseTaskRow(c, TaskPriority::kEndEffector));
  for (const std::string& c : constraint)
    rows.push_back(ParseTaskRow(c, TaskPriority::kConstraint));
  return rows;
}

// One tick's result as Python sees it: numpy vectors and numbers.
py::dict ToDict(const TickResult& r) {
  py::dict d;
  d["dq"] = Eigen::VectorXd(r.dq);
  d["x_desired"] = Eigen::VectorXd(r.x_desired);
  d["x_actual"] = Eigen::VectorXd(r.x_actual);
  d["error"] = Eigen::VectorXd(r.error);
  d["sigma_hat"] = r.sigma_hat;
  d["lambda_"] = r.lambda;
  d["w"] = r.w;
  d["status"] = static_cast<int>(r.status);  // 2: limited (a joint limit bound)
  d["limit_stage"] = r.limit.stage;           // 0 none, 1 constraint rows gave way, 2 saturated
  d["limit_joint"] = r.limit.joint;           // 0-based, -1 none
  d["beta"] = r.limit.beta;
  d["alpha"] = r.limit.alpha;
  return d;
}

/// The solver with its reference and the buffers of one tick, for a Python loop.
class PySolver {
 public:
  PySolver(const KinematicChain& chain, const AugmentedTask& task, double epsilon,
           double lambda_max, double w_min, std::vector<double> gain, double period, int sweeps)
      : solver_(chain, task, MakeParams(epsilon, lambda_max, w_min, std::move(gain), sweeps),
                period),
        result_(solver_.MakeResult()) {
    sample_.value.resize(solver_.num_rows());
    sample_.rate.resize(solver_.num_rows());
  }

  Eigen::VectorXd Reset(const Eigen::VectorXd& q, bool set_orientation_origin) {
    CheckSize("q", q.size(), solver_.num_joints());
    VectorX x0;
    solver_.Reset(VectorQ(q), set_orientation_origin, &x0);
    return x0;
  }

  py::dict Tick(const Eigen::VectorXd& q, const Eigen::VectorXd& x_desired,
                const Eigen::VectorXd& xdot_desired) {
    CheckSize("q", q.size(), solver_.num_joints());
    CheckSize("x_desired", x_desired.size(), solver_.num_rows());
    CheckSize("xdot_desired", xdot_desired.size(), solver_.num_rows());
    sample_.value = x_desired;
    sample_.rate = xdot_desired;
    solver_.Tick(VectorQ(q), sample_, &result_);
    return ToDict(result_);
  }

  Eigen::MatrixXd jacobian() const { return solver_.jacobian(); }
  int num_joints() const { return solver_.num_joints(); }
  int num_rows() const { return solver_.num_rows(); }

 private:
  static SolverParams MakeParams(double epsilon, double lambda_max, double w_min,
                                 std::vector<double> gain, int sweeps) {
    SolverParams p;
    p.schedule = {epsilon, lambda_max, w_min};
    p.gain = std::move(gain);
    p.estimator_sweeps = sweeps;
    return p;
  }

  AugmentedTaskSolver solver_;
  TickResult result_;
  ReferenceSample sample_;
};

// One row's reference from a dict: type (constant|line|triangle|sine|waypoints) and its numbers.
TrajectorySpec MakeSpec(const py::dict& r) {
  auto number = [&](const char* key, double fallback) {
    return r.contains(key) ? r[key].cast<double>() : fallback;
  };
  TrajectorySpec s;
  const std::string type = r.contains("type") ? r["type"].cast<std::string>() : "constant";
  if (type == "constant") {
    s.type = TrajectoryType::kConstant;
  } else if (type == "line") {
    s.type = TrajectoryType::kLine;
  } else if (type == "triangle") {
    s.type = TrajectoryType::kTriangle;
  } else if (type == "sine") {
    s.type = TrajectoryType::kSine;
  } else if (type == "waypoints") {
    s.type = TrajectoryType::kWaypoints;
  } else {
    throw py::value_error("reference type '" + type +
                          "': expected constant, line, triangle, sine or waypoints");
  }
  s.velocity = number("velocity", 0.0);
  s.amplitude = number("amplitude", 0.0);
  s.period = number("period", 1.0);
  s.phase = number("phase", 0.0);
  s.offset = number("offset", 0.0);
  if (r.contains("times")) s.times = r["times"].cast<std::vector<double>>();
  if (r.contains("values")) s.values = r["values"].cast<std::vector<double>>();
  s.start_at_initial = !r.contains("start") || r["start"].is_none();
  if (!s.start_at_initial) s.start = r["start"].cast<double>();
  try {
    ValidateTrajectorySpec(s);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
  return s;
}

#ifdef AUGTASK_PYTHON_SCENARIO
/// A scenario file's solver and references, built as the controller builds them: everything a
/// scenario's task accepts (rows on other links, every reference type), its parameters and its
/// start; the caller's loop supplies q and the time.
class PyScenarioSolver {
 public:
  explicit PyScenarioSolver(const std::string& path)
      : scenario_(LoadScenario(path)),
        solver_(MakeSolver(scenario_.solver_setup())),
        reference_(scenario_.TrajectorySpecs()),
        result_(solver_.MakeResult()) {
    sample_.value.resize(solver_.num_rows());
    sample_.rate.resize(solver_.num_rows());
    // The load's warnings (docs/scenario.md "Feasibility at load") as Python warnings.
    for (const std::string& w : scenario_.warnings) {
      if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1) != 0) throw py::error_already_set();
    }
  }

  Eigen::VectorXd initial_q() const {
    return Eigen::Map<const Eigen::VectorXd>(scenario_.initial_q.data(),
                                             static_cast<Eigen::Index>(scenario_.initial_q.size()));
  }

  // Exact start at q; the references start from the task values there (as the controller does).
  Eigen::VectorXd Reset(const Eigen::VectorXd& q) {
    CheckSize("q", q.size(), solver_.num_joints());
    VectorX x0;
    solver_.Reset(VectorQ(q), true, &x0);
    reference_.SetInitialValues(x0);
    return x0;
  }

  py::dict Tick(const Eigen::VectorXd& q, double t) {
    CheckSize("q", q.size(), solver_.num_joints());
    reference_.Sample(t, &sample_);
    solver_.Tick(VectorQ(q), sample_, &result_);
    return ToDict(result_);
  }

  const Scenario& scenario() const { return scenario_; }
  int num_joints() const { return solver_.num_joints(); }
  int num_rows() const { return solver_.num_rows(); }
  Eigen::MatrixXd jacobian() const { return solver_.jacobian(); }

 private:
  Scenario scenario_;
  AugmentedTaskSolver solver_;
  Reference reference_;
  TickResult result_;
  ReferenceSample sample_;
};
#endif

}  // namespace
}  // namespace augtask

PYBIND11_MODULE(augtask, m) {
  using namespace augtask;
  m.doc() =
      "augtask: weighted damped least-squares in the augmented task space (Chiaverini, Egeland, "
      "Sagli, Siciliano), eq. (12) with damping and weight from an incremental estimate of the "
      "smallest singular value (eqs. 19-20). SI units; 6-vectors linear first.";

  py::class_<KinematicChain>(m, "KinematicChain")
      .def_static("from_urdf", &KinematicChain::FromUrdfFile, py::arg("urdf_path"),
                  py::arg("base_link"), py::arg("tip_link"),
                  "Serial chain base_link -> tip_link of a URDF file (raises RuntimeError).")
      .def_property_readonly("num_joints", &KinematicChain::num_joints)
      .def_property_readonly("joint_names", &KinematicChain::joint_names)
      .def(
          "pose_and_jacobian",
          [](const KinematicChain& c, const Eigen::VectorXd& q) {
            CheckSize("q", q.size(), c.num_joints());
            Eigen::Isometry3d X_WE;
            Jacobian6 J_WE(6, c.num_joints());
            c.CalcPoseAndJacobian(VectorQ(q), &X_WE, &J_WE);
            return std::make_pair(Eigen::Matrix4d(X_WE.matrix()), Eigen::MatrixXd(J_WE));
          },
          py::arg("q"), "(X_WE 4x4, J_WE 6xn geometric Jacobian in the base frame, linear first)");

  py::class_<AugmentedTask>(m, "AugmentedTask")
      .def(py::init([](const std::vector<std::string>& ee, const std::vector<std::string>& c,
                       int n) { return AugmentedTask(MakeRows(ee, c), n); }),
           py::arg("end_effector"), py::arg("constraint"), py::arg("num_joints"),
           "Rows by name: end-effector rows (x y z rx ry rz) then constraint rows (q1.. or x..).")
      .def_property_readonly("num_rows", &AugmentedTask::num_rows)
      .def_property_readonly("constraint_mask", [](const AugmentedTask& t) {
        return Eigen::VectorXd(t.constraint_mask());
      });

  py::class_<Reference>(m, "Reference")
      .def(py::init([](const std::vector<py::dict>& rows) {
             std::vector<TrajectorySpec> specs;
             for (const py::dict& r : rows) specs.push_back(MakeSpec(r));
             return Reference(std::move(specs));
           }),
           py::arg("rows"),
           "One dict per task row: type (constant|line|triangle|sine|waypoints) with velocity, "
           "amplitude, period, phase, offset, times, values as the type needs; start (omit: the "
           "row's value at the initial q). Raises ValueError on a bad reference.")
      .def("set_initial_values",
           [](Reference& r, const Eigen::VectorXd& x0) {
             CheckSize("x0", x0.size(), r.num_rows());
             r.SetInitialValues(VectorX(x0));
           })
      .def("sample", [](const Reference& r, double t) {
        ReferenceSample s;
        s.value.resize(r.num_rows());
        s.rate.resize(r.num_rows());
        r.Sample(t, &s);
        return std::make_pair(Eigen::VectorXd(s.value), Eigen::VectorXd(s.rate));
      });

  py::class_<PySolver>(m, "Solver")
      .def(py::init<const KinematicChain&, const AugmentedTask&, double, double, double,
                    std::vector<double>, double, int>(),
           py::arg("chain"), py::arg("task"), py::arg("epsilon"), py::arg("lambda_max"),
           py::arg("w_min"), py::arg("gain"), py::arg("period") = 0.001, py::arg("sweeps") = 1,
           "The fixed-time tick; gain K (1/s) per task row; raises ValueError on bad parameters.")
      .def("reset", &PySolver::Reset, py::arg("q"), py::arg("set_orientation_origin") = true,
           "Exact start at q; returns the task values x0 there.")
      .def("tick", &PySolver::Tick, py::arg("q"), py::arg("x_desired"), py::arg("xdot_desired"),
           "One tick: dict with dq, x_desired, x_actual, error, sigma_hat, lambda_, w, status.")
      .def_property_readonly("jacobian", &PySolver::jacobian)
      .def_property_readonly("num_joints", &PySolver::num_joints)
      .def_property_readonly("num_rows", &PySolver::num_rows);

#ifdef AUGTASK_PYTHON_SCENARIO
  py::class_<PyScenarioSolver>(m, "ScenarioSolver")
      .def(py::init<const std::string&>(), py::arg("scenario_path"),
           "The solver and references of a scenario file (docs/scenario.md), as the controller "
           "builds them; raises RuntimeError naming the file, key and value on a bad scenario.")
      .def_property_readonly("initial_q", &PyScenarioSolver::initial_q)
      .def_property_readonly(
          "period", [](const PyScenarioSolver& s) { return s.scenario().timing.period; },
          "The tick period (s), from the scenario's timing.")
      .def_property_readonly("duration",
                             [](const PyScenarioSolver& s) { return s.scenario().duration; })
      .def_property_readonly("name", [](const PyScenarioSolver& s) { return s.scenario().name; })
      .def_property_readonly("warnings",
                             [](const PyScenarioSolver& s) { return s.scenario().warnings; })
      .def_property_readonly("num_joints", &PyScenarioSolver::num_joints)
      .def_property_readonly("num_rows", &PyScenarioSolver::num_rows)
      .def_property_readonly("jacobian", &PyScenarioSolver::jacobian)
      .def("reset", &PyScenarioSolver::Reset, py::arg("q"),
           "Exact start at q; the references start there. Returns the task values x0.")
      .def("tick", &PyScenarioSolver::Tick, py::arg("q"), py::arg("t"),
           "One tick at scenario time t (s): dict with dq, x_desired, x_actual, error, "
           "sigma_hat, lambda_, w, status.");
#endif

  struct PySigma {
    int rows, cols;
    SigmaEstimator estimator;
    MatrixJ Checked(const Eigen::MatrixXd& J) const {
      CheckSize("J rows", J.rows(), rows);
      CheckSize("J cols", J.cols(), cols);
      return MatrixJ(J);
    }
  };
  py::class_<PySigma>(m, "SigmaEstimator")
      .def(py::init([](int rows, int cols, int sweeps) {
             return PySigma{rows, cols, SigmaEstimator(rows, cols, sweeps)};
           }),
           py::arg("rows"), py::arg("cols"), py::arg("sweeps") = 1)
      .def(
          "reset",
          [](PySigma& e, const Eigen::MatrixXd& J) { return e.estimator.Reset(e.Checked(J)); },
          "Exact start on J; returns sigma_min.")
      .def(
          "update",
          [](PySigma& e, const Eigen::MatrixXd& J) { return e.estimator.Update(e.Checked(J)); },
          "One warm-started fixed-work sweep on J; returns sigma-hat.");

  m.def(
      "calc_schedule",
      [](double sigma_hat, double epsilon, double lambda_max, double w_min) {
        const Schedule s = CalcSchedule(sigma_hat, {epsilon, lambda_max, w_min});
        return std::make_pair(s.lambda, s.w);
      },
      py::arg("sigma_hat"), py::arg("epsilon"), py::arg("lambda_max"), py::arg("w_min"),
      "Eqs. (19)-(20): (lambda, w).");

  // WdlsSolver with the sizes it was built for, so that numpy input of another size is a
  // ValueError instead of a mismatch inside the solve.
  struct PyWdls {
    int rows, cols;
    WdlsSolver solver;
  };
  py::class_<PyWdls>(m, "WdlsSolver")
      .def(py::init([](int rows, int cols) {
             return PyWdls{rows, cols, WdlsSolver(rows, cols)};
           }),
           py::arg("rows"), py::arg("cols"))
      .def(
          "solve",
          [](PyWdls& s, const Eigen::MatrixXd& J, const Eigen::VectorXd& is_constraint,
             const Eigen::VectorXd& dx, double lambda, double w) {
            CheckSize("J rows", J.rows(), s.rows);
            CheckSize("J cols", J.cols(), s.cols);
            CheckSize("is_constraint", is_constraint.size(), s.rows);
            CheckSize("dx", dx.size(), s.rows);
            VectorQ dq(s.cols);
            const bool ok =
                s.solver.Solve(MatrixJ(J), VectorX(is_constraint), VectorX(dx), lambda, w, &dq);
            return std::make_pair(Eigen::VectorXd(dq), ok);
          },
          py::arg("J"), py::arg("is_constraint"), py::arg("dx"), py::arg("lambda_"), py::arg("w"),
          "Eq. (12): (dq, ok).");
}
