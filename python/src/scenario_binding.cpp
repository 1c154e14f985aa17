// pera.Scenario and the functions that make one: from a file (str or os.PathLike), from YAML
// text, from a mapping, and from another scenario with more overrides (with_overrides: no file
// read again, only what the overrides change compiled again).
#include <pybind11/stl.h>

#include <utility>

#include "bindings.hpp"
#include "pera/common/bounded_file.hpp"
#include "pera/common/resource_paths.hpp"
#include "pera/scenario/scenario_setup.hpp"
#include "pera/sim/trajectory_columns.hpp"
#include "pera/urdf/robot_description.hpp"
#include "python_overrides.hpp"

namespace py = pybind11;

namespace pera::python {

Array to_numpy(const Vector& v) {
  Array a(static_cast<py::ssize_t>(v.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) a.mutable_at(i) = v(i);
  return a;
}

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

bool in_main_thread() {
  const py::module_ threading = py::module_::import("threading");
  return threading.attr("current_thread")().is(threading.attr("main_thread")());
}

std::vector<std::string> joint_names(const scenario::Scenario& s) {
  return scenario::joint_names(s);  // summary.yaml's rule (scenario_setup.hpp)
}

PyScenario make_scenario(std::string text, const std::string& source,
                         std::vector<scenario::Override> overrides, const PyScenario* previous) {
  std::shared_ptr<const scenario::Setup> setup;
  {
    py::gil_scoped_release release;
    const scenario::Scenario spec =
        previous ? scenario::parse_variation(text, source, overrides, *previous->scenario)
                 : scenario::parse_spec(text, source, overrides);
    setup = scenario::compile(spec, previous ? previous->setup.get() : nullptr);
  }
  const scenario::Scenario* s = &setup->scenario();
  return {std::move(setup), s, std::move(text), std::move(overrides)};
}

namespace {

std::vector<scenario::Override> overrides_of(const std::optional<py::dict>& overrides) {
  return overrides ? overrides_from(*overrides) : std::vector<scenario::Override>{};
}

PyScenario load(const py::object& path_like, const std::optional<py::dict>& overrides) {
  const py::object fspath = py::module_::import("os").attr("fspath")(path_like);
  if (!py::isinstance<py::str>(fspath)) {
    throw py::type_error("load_scenario: expected a str or os.PathLike path, not bytes");
  }
  const std::string path = fspath.cast<std::string>();
  std::vector<scenario::Override> set = overrides_of(overrides);
  std::string text;
  if (common::read_bounded_file(path, scenario::kMaxScenarioBytes, text) !=
      common::BoundedRead::kOk) {
    // The loader's own reading says why, with its words (a folder, not found, too large).
    py::gil_scoped_release release;
    scenario::load_spec(path, set);
  }
  return make_scenario(std::move(text), path, std::move(set));
}

PyScenario load_text(std::string text, const std::optional<py::dict>& overrides,
                     const std::string& source) {
  return make_scenario(std::move(text), source, overrides_of(overrides));
}

PyScenario load_mapping(const py::handle& mapping, const std::optional<py::dict>& overrides,
                        const std::string& source) {
  if (!py::isinstance<py::dict>(mapping)) {
    const py::object abc = py::module_::import("collections.abc");
    if (!py::isinstance(mapping, abc.attr("Mapping"))) {
      throw py::type_error("load_scenario_mapping: expected a mapping of keys to values, not " +
                           std::string(py::str(mapping.get_type().attr("__name__"))));
    }
  }
  // One flow mapping, the same YAML a file would hold; each key's errors name its path.
  return make_scenario(yaml_flow(py::dict(py::reinterpret_borrow<py::object>(mapping))) + "\n",
                       source, overrides_of(overrides));
}

PyScenario with_overrides(const PyScenario& base, const py::dict& overrides) {
  std::vector<scenario::Override> set = base.overrides;
  for (scenario::Override& o : overrides_from(overrides)) set.push_back(std::move(o));
  return make_scenario(base.text, base.scenario->source, std::move(set), &base);
}

py::dict build_counts() {
  const scenario::BuildCounts& c = scenario::build_counts();
  py::dict out;
  out["robot_models"] = c.robot_models.load();
  out["target_trajectories"] = c.target_trajectories.load();
  out["inverse_kinematics"] = c.inverse_kinematics.load();
  out["gain_designs"] = c.gain_designs.load();
  out["certificates"] = c.certificates.load();
  return out;
}

void bind_properties(py::class_<PyScenario>& c) {
  using S = const PyScenario&;
  c.def_property_readonly("name", [](S s) { return s.scenario->name; })
      .def_property_readonly(
          "source", [](S s) { return s.scenario->source; },
          "the file it was read from, or the name given to its text")
      .def_property_readonly("duration", [](S s) { return s.scenario->duration; })
      .def_property_readonly("control_period", [](S s) { return s.scenario->control_period; })
      .def_property_readonly("dof", [](S s) { return s.scenario->dof(); })
      .def_property_readonly("ticks", [](S s) { return s.scenario->periods() + 1; })
      .def_property_readonly("decimation", [](S s) { return s.scenario->output.decimation; })
      .def_property_readonly("settle_time", [](S s) { return s.scenario->settle_time; })
      .def_property_readonly("torque_limits",
                             [](S s) { return to_numpy(s.scenario->torque_limits); })
      .def_property_readonly("q0", [](S s) { return to_numpy(s.scenario->q0); })
      .def_property_readonly(
          "joint_names", [](S s) { return python::joint_names(*s.scenario); },
          "the robot's joint names, joint 0 first (the URDF's; the PERA's "
          "for the paper's model)")
      .def_property_readonly(
          "plant_type", [](S s) { return std::string(scenario::word_of(s.scenario->plant.kind)); })
      .def_property_readonly(
          "controller_type",
          [](S s) { return std::string(scenario::word_of(s.scenario->controller.law)); })
      .def_property_readonly(
          "columns",
          [](S s) {
            return sim::trajectory_columns(s.scenario->dof(), s.scenario->output.columns);
          },
          "trajectory.csv's column names, in order (the groups output.columns chooses)")
      .def_property_readonly(
          "overrides",
          [](S s) {
            std::vector<std::string> out;
            for (const scenario::Override& o : s.overrides) out.push_back(o.text);
            return out;
          },
          "the overrides applied to the file or text, in order, as `pera run --set` text")
      .def_property_readonly(
          "yaml", [](S s) { return s.scenario->resolved_yaml; },
          "the scenario as run (scenario.yaml of a run folder)");
}

}  // namespace

void bind_scenario(py::module_& m) {
  py::class_<PyScenario> c(m, "Scenario",
                           "A validated, compiled scenario (pera.load_scenario and friends)");
  bind_properties(c);
  c.def("with_overrides", &with_overrides, py::arg("overrides"),
        "A new Scenario: this one's file or text with these overrides applied after its own. "
        "No file is read again and only what the overrides change is compiled again (a gain "
        "keeps the trajectory and its inverse kinematics). ValueError as load_scenario.")
      .def("__repr__", [](const PyScenario& s) {
        return "<pera.Scenario '" + s.scenario->name + "' from " + s.scenario->source + ">";
      });

  m.def("load_scenario", &load, py::arg("path"), py::arg("overrides") = py::none(),
        "Loads, validates and compiles a scenario file (str or os.PathLike); overrides: "
        "{'key.path': value}, applied in order as `pera run --set` would. ValueError with the "
        "loader's message for a bad scenario.");
  m.def("load_scenario_text", &load_text, py::arg("text"), py::arg("overrides") = py::none(),
        py::arg("source") = "<text>",
        "A scenario from YAML text, as load_scenario; `source` names it in messages, and "
        "relative paths (plant.urdf) are looked for from the working directory.");
  m.def("load_scenario_mapping", &load_mapping, py::arg("mapping"),
        py::arg("overrides") = py::none(), py::arg("source") = "<mapping>",
        "A scenario from a mapping of sections, as a file holds them ({'duration': 3, 'plant': "
        "{...}, ...}), validated as load_scenario; values as for overrides.");
  m.def(
      "data_dir", [] { return common::data_dir(); },
      "The folder of the data the module reads (assets/pera: the PERA's URDF; configs/: the "
      "example scenarios): the package's share/pera when pip installed it, <prefix>/share/pera "
      "after cmake --install, the source tree for the build folder's module.");
  m.def("build_counts", &build_counts,
        "The expensive builds this process has made (robot_models, target_trajectories, "
        "inverse_kinematics, gain_designs, certificates): what compile-once reuses, for tests "
        "and profiling.");
}

}  // namespace pera::python
