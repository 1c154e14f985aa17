// Numbers as text, the same way everywhere (CSV, summaries, messages): the shortest text that
// reads back as the same double (std::to_chars). Deterministic, locale-free and fast.
#pragma once

#include <charconv>
#include <cstdio>
#include <string>

namespace pera::common {

inline std::string format_number(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

/// A number for people to read in a printed table or line: 4 significant digits ("0.001394",
/// "1.234e-05"). The files (YAML, CSV) keep format_number's shortest round-trip text.
inline std::string format_readable(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

/// A size for people: "12.5 MB", "3 GB" (decimal units, three significant digits).
inline std::string format_bytes(double bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB"};
  int u = 0;
  while (bytes >= 1000.0 && u < 5) {
    bytes /= 1000.0;
    ++u;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g %s", bytes, units[u]);
  return buf;
}

}  // namespace pera::common
