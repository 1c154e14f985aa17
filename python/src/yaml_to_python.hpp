// A YAML document (summary.yaml's text) as Python objects: mappings -> dict (in the file's
// order), sequences -> list, plain scalars by the YAML 1.2 core schema (null, true/false,
// integers -> int, other numbers -> float, with to_chars' "inf"/"nan" read as floats), quoted
// scalars -> str.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

namespace pera::python {

pybind11::object yaml_to_python(const std::string& yaml_text);

}  // namespace pera::python
