// pera.Controller: the scenario's control law on its own, from a scenario or from a URDF with a
// trajectory section and gains (given, or `gains="auto"`), for a user's own plant or robot.
#include <pybind11/stl.h>

#include <optional>
#include <utility>

#include "bindings.hpp"
#include "pera/control/passivity_controller.hpp"
#include "pera/scenario/kinds.hpp"
#include "pera/sim/true_velocity_controller.hpp"
#include "pera/urdf/robot_description.hpp"
#include "python_overrides.hpp"

namespace py = pybind11;

namespace pera::python {

namespace {

/// A controller on its own: the law, its trajectory and the last tick's output.
class PyController {
 public:
  explicit PyController(const PyScenario& ps)
      : setup_(ps.setup), trajectory_(ps.setup->trajectory()) {
    const scenario::Scenario& s = *ps.scenario;
    controller_ = ps.setup->make_controller();
    if (dynamic_cast<sim::TrueVelocityController*>(controller_.get()) != nullptr) {
      throw py::value_error(s.source + ": controller.type " +
                            std::string(scenario::word_of(s.controller.law)) +
                            " reads the true joint velocity, which only a simulation has; a "
                            "controller on its own takes joint angles only");
    }
  }

  PyController(std::shared_ptr<const scenario::Setup> setup,
               std::unique_ptr<control::Controller> controller)
      : setup_(std::move(setup)),
        trajectory_(setup_->trajectory()),
        controller_(std::move(controller)) {}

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
  /// The law's gains as the controller uses them (designed ones for `gains: auto`).
  py::dict gains() const {
    const scenario::ControllerSpec& c = setup_->scenario().controller;
    py::dict out;
    if (c.is_baseline()) return out;
    const control::PassivityGains& g = c.gains;
    if (g.shaping == control::PotentialShaping::kLinear) {
      out["K_I"] = to_numpy(g.k_i);
    } else {
      out["alpha"] = to_numpy(g.alpha);
      out["beta"] = to_numpy(g.beta);
    }
    out["K_c"] = to_numpy(g.k_c);
    out["R_c"] = to_numpy(g.r_c);
    return out;
  }
  std::vector<std::string> joint_names() const { return python::joint_names(setup_->scenario()); }

 private:
  std::shared_ptr<const scenario::Setup> setup_;
  std::shared_ptr<const planning::Trajectory> trajectory_;
  std::unique_ptr<control::Controller> controller_;
  const control::ControlOutput* last_ = nullptr;
};

/// `key: value` into a flow mapping's text, when the value is given.
void put(std::string& yaml, const char* key, const py::object& value) {
  if (value.is_none()) return;
  yaml += std::string(", ") + key + ": " + yaml_flow(value);
}

// The scenario that from_urdf stands for: a model plant and controller on the URDF, the
// trajectory section as given, the start on the desired trajectory (or q0), the gains given or
// designed. Parsed and compiled as a file would be: every trajectory type, the loader's checks
// and messages, `gains: auto`.
std::string from_urdf_yaml(const std::string& urdf, const py::dict& trajectory,
                           const py::object& gains, const py::dict& law, double duration,
                           const py::object& control_period, const py::object& torque_limits,
                           const std::string& initial_state) {
  const std::string model = "model: urdf, urdf: " + yaml_flow(py::str(urdf));
  std::string controller =
      "{type: " + std::string(law.contains("K_I") ? "unsaturated" : "saturated") + ", " + model;
  for (const auto& [key, value] : law)
    put(controller, py::str(key).cast<std::string>().c_str(),
        py::reinterpret_borrow<py::object>(value));
  if (!gains.is_none()) {
    if (!py::isinstance<py::str>(gains) || gains.cast<std::string>() != "auto") {
      throw py::value_error("gains: expected 'auto' (or None: the gains are given)");
    }
    controller += ", gains: auto";
  }
  controller += "}";
  std::string yaml = "{duration: " + yaml_flow(py::float_(duration));
  put(yaml, "control_period", control_period);
  yaml += ", plant: {type: model, " + model + "}, controller: " + controller;
  yaml += ", trajectory: " + yaml_flow(trajectory);
  yaml += ", initial_state: " + initial_state;
  put(yaml, "torque_limits", torque_limits);
  return yaml + ", metrics: {settle_time: 0, certificate: off}}\n";
}

PyController controller_from_urdf(const py::object& urdf_path, const py::dict& trajectory,
                                  const py::object& gains, const py::object& alpha,
                                  const py::object& beta, const py::object& K_I,
                                  const py::object& K_c, const py::object& R_c,
                                  const py::object& bandwidth, const py::object& torque_limits,
                                  const py::object& x_c0, const py::object& q0,
                                  const py::object& control_period, double duration,
                                  double gravity) {
  const std::string urdf = py::str(py::module_::import("os").attr("fspath")(urdf_path));
  if (!K_I.is_none() && (!alpha.is_none() || !beta.is_none())) {
    throw py::value_error(
        "give alpha and beta (the saturated law) or K_I (the unsaturated law), not both");
  }
  py::dict law;
  const std::pair<const char*, const py::object*> given[] = {
      {"alpha", &alpha}, {"beta", &beta},          {"K_I", &K_I}, {"K_c", &K_c}, {"R_c", &R_c},
      {"x_c0", &x_c0},   {"bandwidth", &bandwidth}};
  for (const auto& [key, value] : given) {
    if (!value->is_none()) law[key] = *value;
  }
  std::string start = "{q: " + (q0.is_none() ? std::string() : yaml_flow(q0)) + "}";
  if (q0.is_none()) {  // on the desired trajectory at t = 0: a zero offset, one entry a joint
    int n = 0;
    try {
      n = urdf::RobotDescription::load(urdf).dof();
    } catch (const std::exception& e) {
      throw py::value_error(e.what());
    }
    start = "{q_offset_from_desired: [";
    for (int i = 0; i < n; ++i) start += i ? ", 0" : "0";
    start += "]}";
  }
  const std::string yaml =
      from_urdf_yaml(urdf, trajectory, gains, law, duration, control_period, torque_limits, start);
  std::shared_ptr<const scenario::Setup> setup;
  {
    py::gil_scoped_release release;
    scenario::Scenario spec = scenario::parse_spec(yaml, "Controller.from_urdf");
    spec.plant.model.paper.g = gravity;
    spec.controller.model.paper.g = gravity;
    setup = scenario::compile(spec);
  }
  const scenario::Scenario& s = setup->scenario();
  control::PassivityOptions options;
  if (!control_period.is_none()) options.nominal_period = s.control_period;
  // The constructor checks the gains' sizes and signs, the limits and the options
  // (std::invalid_argument: a ValueError in Python).
  auto controller = std::make_unique<control::PassivityController>(
      setup->controller_model(), setup->trajectory(), s.controller.gains, s.torque_limits,
      s.controller.x_c0, options);
  return PyController(std::move(setup), std::move(controller));
}

}  // namespace

void bind_controller(py::module_& m) {
  py::class_<PyController>(m, "Controller",
                           "The scenario's control law on its own: update(t, q) -> (torque, "
                           "status) for a user's own plant or robot")
      .def(py::init<const PyScenario&>(), py::arg("scenario"),
           "The scenario's law, model, desired trajectory and limits (a late tick is reported "
           "against its control_period)")
      .def_static(
          "from_urdf", &controller_from_urdf, py::arg("urdf"), py::kw_only(), py::arg("trajectory"),
          py::arg("gains") = py::none(), py::arg("alpha") = py::none(),
          py::arg("beta") = py::none(), py::arg("K_I") = py::none(), py::arg("K_c") = py::none(),
          py::arg("R_c") = py::none(), py::arg("bandwidth") = py::none(),
          py::arg("torque_limits") = py::none(), py::arg("x_c0") = py::none(),
          py::arg("q0") = py::none(), py::arg("control_period") = py::none(),
          py::arg("duration") = 10.0, py::arg("gravity") = pera::scenario::ModelSpec{}.paper.g,
          "The paper's law on a URDF robot's rigid-body model. trajectory: a scenario's "
          "trajectory section, any type ({'type': 'hold', 'q': [...]}, 'circle', "
          "'waypoints', 'csv', 'cartesian_circle', 'cartesian_waypoints'); the gains: "
          "alpha and beta (saturated) or K_I (unsaturated), with K_c and R_c, or "
          "gains='auto' to design those not given (at `bandwidth`) over `duration` "
          "seconds of the trajectory; torque_limits default to the URDF's efforts; q0 "
          "(default: on the trajectory at t = 0) is where the approach starts when "
          "trajectory.approach_duration is given; control_period enables late-tick "
          "detection. ValueError with the loader's message for a bad value.")
      .def("update", &PyController::update, py::arg("t"), py::arg("q"),
           "One tick: time t [s], measured joint angles q [rad] -> (torque [N m] as a numpy "
           "array, status: ok, clamped, late or a latched fault's name)")
      .def("reset", &PyController::reset, "Back to the initial state; clears a fault")
      .def_property_readonly("dof", &PyController::dof)
      .def_property_readonly("joint_names", &PyController::joint_names,
                             "the robot's joint names, joint 0 first")
      .def_property_readonly("gains", &PyController::gains,
                             "the law's gains as used (designed ones with gains='auto'): "
                             "alpha, beta (or K_I), K_c, R_c as numpy arrays")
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

}  // namespace pera::python
