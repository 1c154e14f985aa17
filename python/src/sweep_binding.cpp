// The runs of pera.sweep (python/pera/__init__.py makes the grid and the table): variations of a
// scenario, each compiled against it (what the values do not change is shared: a sweep over a
// gain solves the inverse kinematics once) and run in memory on a pool of threads, the GIL
// released; their status and flattened summary, as `pera sweep` records them for runs.csv.
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <utility>

#include "bindings.hpp"
#include "pera/io/run_summary.hpp"
#include "pera/scenario/run_setup.hpp"
#include "python_overrides.hpp"

namespace py = pybind11;

namespace pera::python {

namespace {

struct Record {
  std::string status;  ///< completed | failed | invalid | interrupted (pera sweep's words)
  std::vector<std::pair<std::string, io::SummaryValue>> metrics;
};

Record run_variation(const PyScenario& base, const std::vector<scenario::Override>& set,
                     const std::atomic<bool>* stop) {
  Record r;
  try {
    const scenario::Scenario spec =
        scenario::parse_variation(base.text, base.scenario->source, set, *base.scenario);
    const std::shared_ptr<const scenario::Setup> setup = scenario::compile(spec, base.setup.get());
    scenario::RunParts parts = setup->make_parts();
    sim::RunSettings settings = scenario::run_settings(setup->scenario());
    settings.keep_rows = false;
    settings.stop = stop;
    const sim::Result result = scenario::run_scenario(*setup, parts, settings);
    if (result.status.interrupted) {
      r.status = "interrupted";
      return r;
    }
    r.status = result.status.completed ? "completed" : "failed";
    r.metrics = io::flatten(io::run_summary(setup->scenario(), result));
  } catch (const scenario::ScenarioError& e) {
    // The values make no valid scenario: a run that could not start (pera sweep's "invalid").
    r.status = "invalid";
    r.metrics = {{"failure", io::SummaryValue::of_text(e.what())}};
  } catch (const std::exception& e) {
    r.status = "failed";
    r.metrics = {{"failure", io::SummaryValue::of_text(e.what())}};
  }
  return r;
}

py::object value_of(const io::SummaryValue& v) {
  using K = io::SummaryValue::Kind;
  switch (v.kind) {
    case K::kNumber:
      return py::float_(v.number);
    case K::kCount:
      return py::int_(static_cast<long long>(v.number));
    case K::kBool:
      return py::bool_(v.number != 0.0);
    case K::kWord:
    case K::kText:
      return py::str(v.text);
    case K::kNull:
      break;
  }
  return py::none();
}

/// Runs every variation (a list of override dicts) on `threads` threads (0: every core).
/// Returns [(status, {metric: value})] in the variations' order. Ctrl-C in the main thread
/// stops the runs and raises KeyboardInterrupt.
py::list run_variations(const PyScenario& base, const py::list& variations, int threads) {
  std::vector<std::vector<scenario::Override>> sets;
  for (const py::handle v : variations) {
    std::vector<scenario::Override> set = base.overrides;
    for (scenario::Override& o : overrides_from(v.cast<py::dict>())) set.push_back(std::move(o));
    sets.push_back(std::move(set));
  }
  std::vector<Record> records(sets.size());
  std::atomic<bool> stop{false};
  std::atomic<std::size_t> next{0}, done{0};
  const bool main_thread = in_main_thread();
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const int n = std::max(1, std::min(threads > 0 ? threads : hardware,
                                       static_cast<int>(std::max<std::size_t>(1, sets.size()))));
    std::vector<std::thread> pool;
    for (int t = 0; t < n; ++t) {
      pool.emplace_back([&] {
        while (!stop.load()) {
          const std::size_t k = next.fetch_add(1);
          if (k >= sets.size()) return;
          records[k] = run_variation(base, sets[k], &stop);
          ++done;
        }
      });
    }
    // The waiting thread runs Python's signal handlers now and then (Ctrl-C stops the sweep).
    while (main_thread && done.load() < sets.size() && !stop.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) {
        interrupted = true;
        stop = true;
      }
    }
    for (std::thread& t : pool) t.join();
  }
  if (interrupted) throw py::error_already_set();
  py::list out;
  for (const Record& r : records) {
    py::dict metrics;
    for (const auto& [key, value] : r.metrics) metrics[py::str(key)] = value_of(value);
    out.append(py::make_tuple(r.status, metrics));
  }
  return out;
}

}  // namespace

void bind_sweep(py::module_& m) {
  m.def("_run_variations", &run_variations, py::arg("base"), py::arg("variations"),
        py::arg("threads") = 0,
        "pera.sweep's runs: [(status, flattened summary)] for each override dict, in order");
}

}  // namespace pera::python
