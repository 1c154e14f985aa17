// The Python module `pera` (docs/python.md), compiled as pera._pera: load a scenario (a file, YAML
// text or a mapping) with overrides and vary it, run it with the GIL released (threads run
// scenarios in parallel), get the trajectory as numpy arrays keyed by trajectory.csv's column
// names (or a pandas DataFrame) and the summary as the dict summary.yaml holds; sweep a grid of
// values; the controller on its own, from a scenario or from a URDF, for a user's own robot.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "pera/io/run_output.hpp"
#include "pera/io/trajectory_npy.hpp"
#include "pera/scenario/run_setup.hpp"
#include "signal_poll.hpp"
#include "summary_to_python.hpp"

namespace py = pybind11;

namespace pera::python {

namespace {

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

/// What pera.run returns.
struct PyRun {
  py::dict trajectory;  ///< column name -> numpy array, trajectory.csv's columns in its order
  py::dict summary;     ///< summary.yaml as Python objects, from the typed summary
  std::string summary_yaml;
  std::string status;  ///< completed | failed | interrupted
  double wall_time_s = 0.0;
  std::vector<std::string> joint_names;
};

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
  out.joint_names = python::joint_names(s);
  return out;
}

/// The trajectory as a pandas DataFrame: one column per recorded column (copied into pandas'
/// own blocks), the joint names in attrs.
py::object to_pandas(const PyRun& r) {
  const py::object pandas = py::module_::import("pandas");
  py::object frame = pandas.attr("DataFrame")(r.trajectory);
  frame.attr("attrs")["joint_names"] = r.joint_names;
  return frame;
}

}  // namespace

void bind_run(py::module_& m) {
  py::class_<PyRun>(m, "Run", "What pera.run returns")
      .def_readonly("trajectory", &PyRun::trajectory,
                    "dict: trajectory.csv's column name -> numpy array of the recorded rows "
                    "(joints numbered from 1 in the names, as in the paper: q1..qn)")
      .def_readonly("summary", &PyRun::summary,
                    "dict: summary.yaml (per-joint lists indexed from 0, joint_names' order)")
      .def_readonly("summary_yaml", &PyRun::summary_yaml, "summary.yaml's text")
      .def_readonly("status", &PyRun::status, "completed, failed or interrupted")
      .def_readonly("wall_time_s", &PyRun::wall_time_s, "the closed loop's wall time [s]")
      .def_readonly("joint_names", &PyRun::joint_names,
                    "the robot's joint names: joint i is column q{i+1}_rad and list entry [i]")
      .def("to_pandas", &to_pandas,
           "The trajectory as a pandas.DataFrame (python3-pandas), its columns trajectory's "
           "keys in order; attrs['joint_names'] holds the joint names.")
      .def("__repr__", [](const PyRun& r) { return "<pera.Run " + r.status + ">"; });

  m.def(
      "read_trajectory",
      [](const py::object& path_like) {
        const std::string path = py::str(py::module_::import("os").attr("fspath")(path_like));
        sim::RecordedTable table;
        try {
          table = io::read_trajectory_file(path);
        } catch (const std::runtime_error& e) {
          throw py::value_error(e.what());
        }
        return columns_of(std::move(table));
      },
      py::arg("path"),
      "Reads a run folder's trajectory.csv or trajectory.npy (by the extension; str or "
      "os.PathLike) into the dict pera.run's trajectory is: column name -> numpy array. "
      "ValueError naming the file for one pera could not have written.");
  m.def("run", &run, py::arg("scenario"),
        "Runs the scenario in memory, the GIL released (threads run in parallel). Writes no "
        "file. Ctrl-C in the main thread stops the run and raises KeyboardInterrupt.");
}

}  // namespace pera::python

PYBIND11_MODULE(_pera, m) {
  using namespace pera::python;
  m.doc() = "The PERA tracking bench's compiled part; import it as `pera` (docs/python.md)";
  m.attr("__version__") = PERA_VERSION;
  // numpy now, with the module: pybind11 imports it on the first array it makes, which was
  // inside the first pera.run's hand-over (about 100 ms of CPU here, five times the run's own
  // hand-over and summary; docs/python.md, the overhead's measurement).
  py::module_::import("numpy");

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
  bind_sweep(m);
}
