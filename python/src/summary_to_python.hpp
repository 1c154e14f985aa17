// A run's summary (io::RunSummary, the typed values summary.yaml is written from) as Python
// objects: sections -> dict (in summary.yaml's order), lists -> list, null -> None, counts and
// truth values -> int and bool, every other number -> float (also when it happens to be whole),
// words and texts -> str. Nothing is formatted and parsed again on the way.
#pragma once

#include <pybind11/pybind11.h>

#include "pera/io/run_summary.hpp"

namespace pera::python {

pybind11::dict summary_to_python(const io::RunSummary& summary);

}  // namespace pera::python
