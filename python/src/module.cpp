// The Python module `pera` (docs/python.md): load a scenario with overrides, run it with the GIL
// released (threads run scenarios in parallel), get the trajectory as numpy arrays keyed by
// trajectory.csv's column names and the summary as the dict summary.yaml holds; the controller
// on its own, from a scenario or from a URDF and gains, for a user's own plant or robot.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "pera/control/passivity_controller.hpp"
#include "pera/io/run_output.hpp"
#include "pera/io/trajectory_npy.hpp"
#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/scenario/scenario_setup.hpp"
#include "pera/sim/true_velocity_controller.hpp"
#include "pera/urdf/robot_description.hpp"
#include "python_overrides.hpp"
#include "signal_poll.hpp"
#include "summary_to_python.hpp"

namespace py = pybind11;

namespace pera::python {

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// A vector as a new numpy array (a copy).
Array to_numpy(const Vector& v) {
  Array a(static_cast<py::ssize_t>(v.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) a.mutable_at(i) = v(i);
  return a;
}

/// A numpy array or a sequence of numbers as a joint vector; `what` names it in errors.
Vector to_vector(const py::handle& value, const char* what) {
  const Array a = Array::ensure(value);
  if (!a || a.ndim() != 1) {
    throw py::value_error(std::string(what) + ": expected a 1-D sequence of numbers");
  }
  if (a.size() > kMaxDof) {
    throw py::value_error(std::string(what) + ": " + std::to_string(a.size()) +
                          " values, more than the " + std::to_string(kMaxDof) +
                          " joints a robot may have");
  }
  Vector v(a.size());
  for (py::ssize_t i = 0; i < a.size(); ++i) v(i) = a.at(i);
  return v;
}

/// The recorded table handed to numpy without a copy: a (rows, cols) array that owns the table,
/// and one view a column (strided: the table is row-major, as the runner records it).
py::dict columns_of(sim::RecordedTable&& recorded) {
  auto* table = new sim::RecordedTable(std::move(recorded));
  py::capsule owner(table, [](void* p) { delete static_cast<sim::RecordedTable*>(p); });
  const auto rows = static_cast<py::ssize_t>(table->rows());
  const auto cols = static_cast<py::ssize_t>(table->cols());
  constexpr auto size = static_cast<py::ssize_t>(sizeof(double));
  static const double no_rows = 0.0;  // a valid pointer for a table without rows
  const double* data = rows > 0 ? table->row(0) : &no_rows;
  const py::array_t<double> all({rows, cols}, {cols * size, size}, data, owner);
  py::dict out;
  for (py::ssize_t c = 0; c < cols; ++c) {
    out[py::str(table->columns()[static_cast<std::size_t>(c)])] =
        py::array_t<double>({rows}, {cols * size}, data + c, all);
  }
  return out;
}

bool in_main_thread() {
  const py::module_ threading = py::module_::import("threading");
  return threading.attr("current_thread")().is(threading.attr("main_thread")());
}

/// A validated scenario, compiled: the C++ Setup stays inside (immutable, shared by every run
/// and controller made from it).
struct PyScenario {
  std::shared_ptr<const scenario::Setup> setup;
  const scenario::Scenario* scenario;  ///< &setup->scenario()
};

/// What pera.run returns.
struct PyRun {
  py::dict trajectory;  ///< column name -> numpy array, trajectory.csv's columns in its order
  py::dict summary;     ///< summary.yaml as Python objects, from the typed summary
  std::string summary_yaml;
  std::string status;  ///< completed | failed | interrupted
  double wall_time_s = 0.0;
};

PyScenario load(const std::string& path, const std::optional<py::dict>& overrides) {
  const std::vector<scenario::Override> set =
      overrides ? overrides_from(*overrides) : std::vector<scenario::Override>{};
  std::shared_ptr<const scenario::Setup> setup = scenario::load_setup(path, set);
  const scenario::Scenario* scenario = &setup->scenario();
  return {std::move(setup), scenario};
}

PyRun run(const PyScenario& ps) {
  const scenario::Scenario& s = *ps.scenario;
  std::atomic<bool> stop{false};
  // The clock read about every 32 ticks, whatever the recording's decimation.
  SignalPoll poll(in_main_thread(), &stop,
                  static_cast<unsigned>(std::max(1, 32 / s.output.decimation)));
  sim::Result result;
  {
    // Nothing below touches Python objects (the poll takes the GIL back for its signal check).
    py::gil_scoped_release release;
    scenario::RunParts parts = ps.setup->make_parts();
    sim::RunSettings settings = scenario::run_settings(s);
    settings.keep_rows = true;  // the rows go to numpy as the runner recorded them
    settings.rows = &poll;
    settings.stop = &stop;
    result = scenario::run_scenario(*ps.setup, parts, settings);
  }
  if (poll.raised()) {
    poll.restore_error();
    throw py::error_already_set();
  }
  PyRun out;
  out.trajectory = columns_of(std::move(result.trajectory));
  const io::RunSummary summary = io::run_summary(s, result);
  out.summary_yaml = io::format_summary_yaml(summary);
  out.summary = summary_to_python(summary);
  out.status = result.status.completed     ? "completed"
               : result.status.interrupted ? "interrupted"
                                           : "failed";
  out.wall_time_s = result.wall_time_s;
  return out;
}

/// A controller on its own: the law, its trajectory and the last tick's output.
class PyController {
 public:
  explicit PyController(const PyScenario& ps) {
    const scenario::Scenario& s = *ps.scenario;
    trajectory_ = ps.setup->trajectory();
    controller_ = ps.setup->make_controller();
    if (dynamic_cast<sim::TrueVelocityController*>(controller_.get()) != nullptr) {
      throw py::value_error(s.source + ": controller.type " +
                            std::string(scenario::word_of(s.controller.law)) +
                            " reads the true joint velocity, which only a simulation has; a "
                            "controller on its own takes joint angles only");
    }
  }

  PyController(std::shared_ptr<const planning::Trajectory> trajectory,
               std::unique_ptr<control::Controller> controller)
      : trajectory_(std::move(trajectory)), controller_(std::move(controller)) {}

  py::tuple update(double t, const py::handle& q) {
    last_ = &controller_->update(t, to_vector(q, "q"));
    return py::make_tuple(to_numpy(last_->torque), control::to_string(last_->status));
  }
  void reset() {
    controller_->reset();
    last_ = nullptr;
  }
  int dof() const { return controller_->dof(); }
  const control::ControlOutput& last() const {
    if (last_ == nullptr)
      throw py::value_error("no update() since the controller was made or reset");
    return *last_;
  }
  Array x_c() const { return to_numpy(controller_->internal_state()); }
  py::dict desired(double t) const {
    const planning::TrajectorySample d = trajectory_->sample(t);
    py::dict out;
    out["q"] = to_numpy(d.q);
    out["q_dot"] = to_numpy(d.q_dot);
    out["q_ddot"] = to_numpy(d.q_ddot);
    return out;
  }

 private:
  std::shared_ptr<const planning::Trajectory> trajectory_;
  std::unique_ptr<control::Controller> controller_;
  const control::ControlOutput* last_ = nullptr;
};

std::optional<Vector> optional_vector(const py::object& value, const char* what) {
  if (value.is_none()) return std::nullopt;
  return to_vector(value, what);
}

PyController controller_from_urdf(const std::string& urdf, const py::dict& trajectory,
                                  const py::object& alpha, const py::object& beta,
                                  const py::object& K_I, const py::object& K_c,
                                  const py::object& R_c, const py::object& torque_limits,
                                  const py::object& x_c0, const py::object& control_period,
                                  double gravity) {
  scenario::ModelSpec model;
  model.kind = scenario::ModelKind::kUrdf;
  model.urdf = urdf;
  model.paper.g = gravity;
  try {
    model.description =
        std::make_shared<const urdf::RobotDescription>(urdf::RobotDescription::load(urdf));
  } catch (const std::exception& e) {
    throw py::value_error(e.what());
  }
  const int n = model.description->dof();

  scenario::TrajectorySpec spec;
  const std::string type = trajectory.contains("type") ? py::str(trajectory["type"]) : py::str("");
  for (const auto& item : trajectory) {
    const std::string key = py::str(item.first);
    if (key != "type" && key != "q" && key != "radius" && key != "period") {
      throw py::value_error("trajectory: unknown key '" + key +
                            "' (expected type, and q for hold or radius and period for circle)");
    }
  }
  if (type == "hold") {
    if (!trajectory.contains("q")) throw py::value_error("trajectory: a hold needs q");
    spec.kind = scenario::TrajectoryKind::kHold;
    spec.hold_q = to_vector(trajectory["q"], "trajectory.q");
  } else if (type == "circle") {
    if (!trajectory.contains("radius") || !trajectory.contains("period")) {
      throw py::value_error("trajectory: a circle needs radius and period");
    }
    spec.kind = scenario::TrajectoryKind::kCircle;
    spec.radius = trajectory["radius"].cast<double>();
    spec.period = trajectory["period"].cast<double>();
  } else {
    throw py::value_error("trajectory.type: expected hold or circle, not '" + type + "'");
  }

  control::PassivityGains gains;
  if (!K_I.is_none()) {
    if (!alpha.is_none() || !beta.is_none()) {
      throw py::value_error(
          "give alpha and beta (the saturated law) or K_I (the unsaturated "
          "law), not both");
    }
    gains.shaping = control::PotentialShaping::kLinear;
    gains.k_i = to_vector(K_I, "K_I");
  } else {
    if (alpha.is_none() || beta.is_none()) {
      throw py::value_error("the saturated law needs alpha and beta (or K_I for the unsaturated)");
    }
    gains.alpha = to_vector(alpha, "alpha");
    gains.beta = to_vector(beta, "beta");
  }
  gains.k_c = to_vector(K_c, "K_c");
  gains.r_c = to_vector(R_c, "R_c");
  const Vector limits =
      optional_vector(torque_limits, "torque_limits").value_or(model.description->effort_limits());
  const Vector x0 = optional_vector(x_c0, "x_c0").value_or(Vector::Zero(n));
  control::PassivityOptions options;
  if (!control_period.is_none()) options.nominal_period = control_period.cast<double>();

  std::shared_ptr<const planning::Trajectory> target =
      scenario::make_target_trajectory(spec, model);
  // The constructor checks the gains' sizes and signs, the limits and the options
  // (std::invalid_argument: a ValueError in Python).
  auto controller = std::make_unique<control::PassivityController>(
      scenario::make_robot_model(model), target, gains, limits, x0, options);
  return PyController(std::move(target), std::move(controller));
}

// The module's classes and functions, one binding function each (PYBIND11_MODULE calls them).
void bind_scenario(py::module_& m) {
  py::class_<PyScenario>(m, "Scenario", "A validated scenario (pera.load_scenario)")
      .def_property_readonly("name", [](const PyScenario& s) { return s.scenario->name; })
      .def_property_readonly("source", [](const PyScenario& s) { return s.scenario->source; })
      .def_property_readonly("duration", [](const PyScenario& s) { return s.scenario->duration; })
      .def_property_readonly("control_period",
                             [](const PyScenario& s) { return s.scenario->control_period; })
      .def_property_readonly("dof", [](const PyScenario& s) { return s.scenario->dof(); })
      .def_property_readonly("ticks", [](const PyScenario& s) { return s.scenario->periods() + 1; })
      .def_property_readonly("decimation",
                             [](const PyScenario& s) { return s.scenario->output.decimation; })
      .def_property_readonly("settle_time",
                             [](const PyScenario& s) { return s.scenario->settle_time; })
      .def_property_readonly(
          "torque_limits", [](const PyScenario& s) { return to_numpy(s.scenario->torque_limits); })
      .def_property_readonly("q0", [](const PyScenario& s) { return to_numpy(s.scenario->q0); })
      .def_property_readonly("plant_type",
                             [](const PyScenario& s) {
                               return std::string(pera::scenario::word_of(s.scenario->plant.kind));
                             })
      .def_property_readonly(
          "controller_type",
          [](const PyScenario& s) {
            return std::string(pera::scenario::word_of(s.scenario->controller.law));
          })
      .def_property_readonly(
          "columns",
          [](const PyScenario& s) {
            return pera::sim::trajectory_columns(s.scenario->dof(), s.scenario->output.columns);
          },
          "trajectory.csv's column names, in order (the groups output.columns chooses)")
      .def_property_readonly(
          "yaml", [](const PyScenario& s) { return s.scenario->resolved_yaml; },
          "the scenario as run (scenario.yaml of a run folder)")
      .def("__repr__", [](const PyScenario& s) {
        return "<pera.Scenario '" + s.scenario->name + "' from " + s.scenario->source + ">";
      });

  m.def("load_scenario", &load, py::arg("path"), py::arg("overrides") = py::none(),
        "Loads and validates a scenario file; overrides: {'key.path': value}, applied in order "
        "as `pera run --set` would. ValueError with the loader's message for a bad scenario.");
}

void bind_run(py::module_& m) {
  py::class_<PyRun>(m, "Run", "What pera.run returns")
      .def_readonly("trajectory", &PyRun::trajectory,
                    "dict: trajectory.csv's column name -> numpy array of the recorded rows")
      .def_readonly("summary", &PyRun::summary, "dict: summary.yaml")
      .def_readonly("summary_yaml", &PyRun::summary_yaml, "summary.yaml's text")
      .def_readonly("status", &PyRun::status, "completed, failed or interrupted")
      .def_readonly("wall_time_s", &PyRun::wall_time_s, "the closed loop's wall time [s]")
      .def("__repr__", [](const PyRun& r) { return "<pera.Run " + r.status + ">"; });

  m.def(
      "read_trajectory",
      [](const std::string& path) {
        sim::RecordedTable table;
        try {
          table = io::read_trajectory_file(path);
        } catch (const std::runtime_error& e) {
          throw py::value_error(e.what());
        }
        return columns_of(std::move(table));
      },
      py::arg("path"),
      "Reads a run folder's trajectory.csv or trajectory.npy (by the extension) into the dict "
      "pera.run's trajectory is: column name -> numpy array. ValueError naming the file for one "
      "pera could not have written.");
  m.def("run", &run, py::arg("scenario"),
        "Runs the scenario in memory, the GIL released (threads run in parallel). Writes no "
        "file. Ctrl-C in the main thread stops the run and raises KeyboardInterrupt.");
}

void bind_controller(py::module_& m) {
  py::class_<PyController>(m, "Controller",
                           "The scenario's control law on its own: update(t, q) -> (torque, "
                           "status) for a user's own plant or robot")
      .def(py::init<const PyScenario&>(), py::arg("scenario"))
      .def_static("from_urdf", &controller_from_urdf, py::arg("urdf"), py::kw_only(),
                  py::arg("trajectory"), py::arg("alpha") = py::none(),
                  py::arg("beta") = py::none(), py::arg("K_I") = py::none(), py::arg("K_c"),
                  py::arg("R_c"), py::arg("torque_limits") = py::none(),
                  py::arg("x_c0") = py::none(), py::arg("control_period") = py::none(),
                  py::arg("gravity") = pera::scenario::ModelSpec{}.paper.g,
                  "The paper's law on a URDF robot's rigid-body model: alpha and beta "
                  "(saturated) or K_I (unsaturated), K_c, R_c; trajectory {'type': 'hold', 'q': "
                  "[...]} or {'type': 'circle', 'radius': r, 'period': T}; torque_limits default "
                  "to the URDF's efforts; control_period enables late-tick detection")
      .def("update", &PyController::update, py::arg("t"), py::arg("q"),
           "One tick: time t [s], measured joint angles q [rad] -> (torque [N m] as a numpy "
           "array, status: ok, clamped, late or a latched fault's name)")
      .def("reset", &PyController::reset, "Back to the initial state; clears a fault")
      .def_property_readonly("dof", &PyController::dof)
      .def_property_readonly("x_c", &PyController::x_c, "the controller state at the last tick")
      .def_property_readonly(
          "command", [](const PyController& c) { return to_numpy(c.last().command); },
          "the last tick's torque before clamping [N m]")
      .def_property_readonly(
          "error", [](const PyController& c) { return to_numpy(c.last().error); },
          "the last tick's q - q_d [rad]")
      .def_property_readonly(
          "clamped",
          [](const PyController& c) {
            std::vector<bool> out(static_cast<std::size_t>(c.dof()));
            for (int i = 0; i < c.dof(); ++i)
              out[static_cast<std::size_t>(i)] = (c.last().clamped_joints >> i) & 1u;
            return out;
          },
          "per joint: clamped at the last tick")
      .def_property_readonly(
          "fault", [](const PyController& c) { return pera::control::is_fault(c.last().status); },
          "the last tick's status is a (latched) fault")
      .def("desired", &PyController::desired, py::arg("t"),
           "the trajectory at t: {'q', 'q_dot', 'q_ddot'}");
}

}  // namespace

}  // namespace pera::python

PYBIND11_MODULE(pera, m) {
  using namespace pera::python;
  m.doc() =
      "The PERA tracking bench: scenarios, runs and the passivity-based controller "
      "(docs/python.md)";

  // The loader's one-line messages (file:line:col or the --set override, the key path, what was
  // expected) become ValueError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const pera::scenario::ScenarioError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  bind_scenario(m);
  bind_run(m);
  bind_controller(m);
}
