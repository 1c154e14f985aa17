// Scenario overrides from Python: {"key.path": value} turned into the `--set key.path=value`
// overrides the loader validates, the value written as YAML flow text.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "pera/scenario/scenario_loader.hpp"

namespace pera::python {

/// A Python value as YAML flow text: None -> null, bool -> true/false, int, float (shortest
/// round-trip; .inf, -.inf, .nan), str -> a double-quoted scalar (never read as a list or a
/// mapping; the loader, through yaml-cpp, still reads "25" where it wants a number), list /
/// tuple / numpy array -> [a, b], dict -> {key: value}; numpy scalars
/// as their Python values. Throws pybind11::type_error for anything else, and
/// pybind11::value_error for a value nested more than 32 levels deep (a list that holds itself).
std::string yaml_flow(const pybind11::handle& value);

/// The overrides of a dict, in its order. Throws pybind11::type_error for a key that is not a
/// str or a value yaml_flow does not take.
std::vector<scenario::Override> overrides_from(const pybind11::dict& overrides);

}  // namespace pera::python
