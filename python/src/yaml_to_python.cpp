#include "yaml_to_python.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <limits>

namespace py = pybind11;

namespace pera::python {

namespace {

bool whole_text_parses(const std::string& s, long long& out) {
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, out);
  return r.ec == std::errc() && r.ptr == end;
}

bool whole_text_parses(const std::string& s, double& out) {
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, out);
  return r.ec == std::errc() && r.ptr == end;
}

py::object scalar(const YAML::Node& node) {
  const std::string& s = node.Scalar();
  if (node.Tag() != "?") return py::str(s);  // quoted ("!") or explicitly tagged: as written
  if (s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL") return py::none();
  if (s == "true" || s == "True" || s == "TRUE") return py::bool_(true);
  if (s == "false" || s == "False" || s == "FALSE") return py::bool_(false);
  long long i = 0;
  if (whole_text_parses(s, i)) return py::int_(i);
  if (s == ".inf" || s == "+.inf") return py::float_(std::numeric_limits<double>::infinity());
  if (s == "-.inf") return py::float_(-std::numeric_limits<double>::infinity());
  if (s == ".nan") return py::float_(std::numeric_limits<double>::quiet_NaN());
  double x = 0.0;
  // from_chars reads what to_chars wrote (format_number): "1e-05", "inf", "-inf", "nan".
  if (whole_text_parses(s, x)) return py::float_(x);
  return py::str(s);
}

py::object convert(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      py::dict d;
      for (const auto& kv : node) d[convert(kv.first)] = convert(kv.second);
      return d;
    }
    case YAML::NodeType::Sequence: {
      py::list l;
      for (const auto& item : node) l.append(convert(item));
      return l;
    }
    case YAML::NodeType::Scalar:
      return scalar(node);
    default:
      return py::none();
  }
}

}  // namespace

py::object yaml_to_python(const std::string& yaml_text) { return convert(YAML::Load(yaml_text)); }

}  // namespace pera::python
