#include "urdf_text_checks.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <iterator>

#include "pera/urdf/robot_description.hpp"

namespace pera::urdf {

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& message) {
  throw DescriptionError(source + ": " + message);
}

}  // namespace

// Element nesting depth of XML text. The parser behind urdfdom (TinyXML2) recurses once per
// level, so a file of 50 000 nested elements overflows the stack before it can say anything:
// the depth is checked on the text first. Comments, declarations, CDATA and processing
// instructions do not nest; self-closing tags open nothing.
std::size_t xml_depth(const std::string& text) {
  std::size_t depth = 0, deepest = 0;
  for (std::size_t i = text.find('<'); i != std::string::npos; i = text.find('<', i + 1)) {
    auto skip_to = [&](const char* end) {
      const std::size_t e = text.find(end, i);
      i = e == std::string::npos ? text.size() - 1 : e;
    };
    if (text.compare(i, 4, "<!--") == 0) {
      skip_to("-->");
    } else if (text.compare(i, 9, "<![CDATA[") == 0) {
      skip_to("]]>");
    } else if (text.compare(i, 2, "<?") == 0 || text.compare(i, 2, "<!") == 0) {
      skip_to(">");
    } else if (text.compare(i, 2, "</") == 0) {
      if (depth > 0) --depth;
      skip_to(">");
    } else {
      const std::size_t e = text.find('>', i);
      if (e == std::string::npos) break;
      if (text[e - 1] != '/') deepest = std::max(deepest, ++depth);
      i = e;
    }
  }
  return deepest;
}

// urdfdom reads "nan" or "inf" in a number as 0, or rejects it and keeps a default (a mesh
// scale of "nan 1 1" became 1 1 1), so a file's non-finite numbers would pass as something
// else. The numeric attributes are checked on the text first: each whitespace-separated token
// must read as a finite number. Linear in the file's size.
void check_numeric_attributes(const std::string& source, const std::string& text) {
  static const char* const kNumeric[] = {"value",  "ixx",      "ixy",     "ixz",     "iyy",
                                         "iyz",    "izz",      "xyz",     "rpy",     "size",
                                         "radius", "length",   "scale",   "lower",   "upper",
                                         "effort", "velocity", "damping", "friction"};
  for (std::size_t eq = text.find("=\""); eq != std::string::npos; eq = text.find("=\"", eq + 2)) {
    std::size_t start = eq;
    while (start > 0 &&
           (std::isalpha(static_cast<unsigned char>(text[start - 1])) || text[start - 1] == '_')) {
      --start;
    }
    const std::string name = text.substr(start, eq - start);
    if (std::find(std::begin(kNumeric), std::end(kNumeric), name) == std::end(kNumeric)) continue;
    const std::size_t end = text.find('"', eq + 2);
    if (end == std::string::npos) return;  // unterminated: the XML parser says so
    const std::string value = text.substr(eq + 2, end - eq - 2);
    std::size_t i = 0;
    while (i < value.size()) {
      while (i < value.size() && std::isspace(static_cast<unsigned char>(value[i]))) ++i;
      if (i == value.size()) break;
      std::size_t j = i;
      while (j < value.size() && !std::isspace(static_cast<unsigned char>(value[j]))) ++j;
      double x = 0.0;
      const auto r = std::from_chars(value.data() + i, value.data() + j, x);
      if (r.ec != std::errc() || r.ptr != value.data() + j || !std::isfinite(x)) {
        const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(eq), '\n');
        fail(source, "line " + std::to_string(line) + ": " + name + "=\"" + value.substr(0, 64) +
                         "\": '" + value.substr(i, std::min<std::size_t>(j - i, 32)) +
                         "' is not a finite number");
      }
      i = j;
    }
    eq = end;
  }
}

}  // namespace pera::urdf
