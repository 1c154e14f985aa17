#include "python_overrides.hpp"

#include <cmath>

#include "pera/common/number_text.hpp"

namespace py = pybind11;

namespace pera::python {

namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {  // control characters as YAML escapes: the text stays one line
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string number(double x) {
  if (std::isnan(x)) return ".nan";
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  return common::format_number(x);
}

// Deeper than any scenario value (a list of joint vectors is 2): a value nested past it is a
// mistake, or a list that holds itself, which would recurse until the stack ran out.
constexpr int kMaxDepth = 32;

std::string flow(const py::handle& value, int depth);

std::string flow_dict(const py::handle& value, int depth) {
  std::string s = "{";
  bool first = true;
  for (const auto& item : value.cast<py::dict>()) {
    if (!py::isinstance<py::str>(item.first)) {
      throw py::type_error("override keys must be str, not " +
                           py::str(py::type::of(item.first)).cast<std::string>());
    }
    s += (first ? "" : ", ") + quoted(item.first.cast<std::string>()) + ": " +
         flow(item.second, depth + 1);
    first = false;
  }
  return s + "}";
}

std::string flow(const py::handle& value, int depth) {
  if (depth > kMaxDepth) {
    throw py::value_error("an override value nested more than " + std::to_string(kMaxDepth) +
                          " levels deep (or a list or dict that contains itself)");
  }
  if (value.is_none()) return "null";
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(value)) return quoted(value.cast<std::string>());
  if (py::isinstance<py::int_>(value)) return py::str(value).cast<std::string>();
  if (py::isinstance<py::float_>(value)) return number(value.cast<double>());
  if (py::isinstance<py::dict>(value)) return flow_dict(value, depth);
  // numpy: arrays and scalars have tolist() (an array gives nested lists, a scalar its Python
  // value); bool_ and integer scalars are not Python bool / int subclasses.
  if (py::hasattr(value, "tolist") && py::hasattr(value, "dtype")) {
    return flow(value.attr("tolist")(), depth);
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::string s = "[";
    bool first = true;
    for (const auto& item : value) {
      s += (first ? "" : ", ") + flow(item, depth + 1);
      first = false;
    }
    return s + "]";
  }
  throw py::type_error(
      "an override value must be None, a bool, a number, a str, a list, a "
      "tuple, a numpy array or a dict, not " +
      py::str(py::type::of(value)).cast<std::string>());
}

}  // namespace

std::string yaml_flow(const py::handle& value) { return flow(value, 0); }

std::vector<scenario::Override> overrides_from(const py::dict& overrides) {
  std::vector<scenario::Override> out;
  for (const auto& item : overrides) {
    if (!py::isinstance<py::str>(item.first)) {
      throw py::type_error("override keys must be key paths (str), not " +
                           py::str(py::type::of(item.first)).cast<std::string>());
    }
    out.push_back({item.first.cast<std::string>() + "=" + yaml_flow(item.second)});
  }
  return out;
}

}  // namespace pera::python
