// What the module's binding files share (docs/python.md): the numpy conversions, the scenario
// object Python holds, and one binding function per part of the module.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "pera/model/types.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/scenario/setup.hpp"

namespace pera::python {

using Array = pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>;

/// A vector as a new numpy array (a copy).
Array to_numpy(const Vector& v);

/// A numpy array or a sequence of numbers as a joint vector; `what` names it in errors.
Vector to_vector(const pybind11::handle& value, const char* what);

/// A validated scenario, compiled: the C++ Setup stays inside (immutable, shared by every run
/// and controller made from it), with the text it was parsed from and the overrides applied to
/// it, so that a variation (with_overrides) parses the same text again without reading a file.
struct PyScenario {
  std::shared_ptr<const scenario::Setup> setup;
  const scenario::Scenario* scenario = nullptr;  ///< &setup->scenario()
  std::string text;                              ///< the YAML: the file's bytes, or the text given
  std::vector<scenario::Override> overrides;     ///< applied to `text`, in order
};

/// Parses `text` (named `source` in messages; relative paths are relative to its folder) with
/// the overrides and compiles it; with `previous` (the same text, other overrides) its files
/// and the compiled parts whose inputs are unchanged are reused. Releases the GIL while it
/// compiles.
PyScenario make_scenario(std::string text, const std::string& source,
                         std::vector<scenario::Override> overrides,
                         const PyScenario* previous = nullptr);

/// The robot's joint names: the plant's URDF (the arm that moves), else the controller's, else
/// the PERA's for the paper's model.
std::vector<std::string> joint_names(const scenario::Scenario& s);

/// Whether the calling thread is Python's main thread (the one that runs signal handlers).
bool in_main_thread();

void bind_scenario(pybind11::module_& m);
void bind_run(pybind11::module_& m);
void bind_controller(pybind11::module_& m);
void bind_sweep(pybind11::module_& m);

}  // namespace pera::python
