#include "summary_to_python.hpp"

namespace py = pybind11;

namespace pera::python {

namespace {

py::object value_of(const io::SummaryValue& v) {
  using Kind = io::SummaryValue::Kind;
  switch (v.kind) {
    case Kind::kNumber:
      return py::float_(v.number);
    case Kind::kCount:
      return py::int_(static_cast<long long>(v.number));
    case Kind::kNull:
      return py::none();
    case Kind::kBool:
      return py::bool_(v.number != 0.0);
    case Kind::kWord:
    case Kind::kText:
      return py::str(v.text);
  }
  return py::none();
}

// The dict of the section `path` names inside `root` ("torque" of "torque.clamp_count"), made
// on first use.
py::dict section_of(py::dict root, const std::string& path) {
  py::dict d = root;
  for (std::size_t a = 0, b = path.find('.'); b != std::string::npos;
       a = b + 1, b = path.find('.', a)) {
    const py::str key(path.substr(a, b - a));
    if (!d.contains(key)) d[key] = py::dict();
    d = d[key].cast<py::dict>();
  }
  return d;
}

}  // namespace

py::dict summary_to_python(const io::RunSummary& summary) {
  py::dict root;
  for (const io::SummaryField& f : summary) {
    const std::size_t dot = f.path.rfind('.');
    const py::str key(dot == std::string::npos ? f.path : f.path.substr(dot + 1));
    py::dict section = section_of(root, f.path);
    if (f.list) {
      py::list items;
      for (const io::SummaryValue& v : f.values) items.append(value_of(v));
      section[key] = items;
    } else {
      section[key] = f.values.empty() ? py::none() : value_of(f.values.front());
    }
  }
  return root;
}

}  // namespace pera::python
