// Numbers as text, the same way everywhere (CSV, summaries, messages): the shortest text that
// reads back as the same double (std::to_chars). Deterministic, locale-free and fast.
#pragma once

#include <charconv>
#include <string>

namespace pera::app {

inline std::string format_number(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

}  // namespace pera::app
