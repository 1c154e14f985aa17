// Text from the input as a message shows it, on one line: control characters (line breaks,
// tabs, escape sequences) written as \xNN. printable() also escapes backslashes and bytes that
// are not ASCII and cuts after max_chars, for values quoted inside a message (the scenario
// loader's 'value' and key echoes); without_control_characters() keeps the rest as it is, for a
// whole message at the point it is printed (pera's print_error), where a name may be UTF-8.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace pera::common {

namespace detail {

inline void append_hex_escape(std::string& out, unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "\\x%02x", c);
  out += buf;
}

}  // namespace detail

inline std::string without_control_characters(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7f) {
      detail::append_hex_escape(out, c);
    } else {
      out += ch;
    }
  }
  return out;
}

/// Backslashes doubled, control and non-ASCII bytes as \xNN, "..." after max_chars.
inline std::string printable(std::string_view text, std::size_t max_chars = 64) {
  std::string out;
  for (const char ch : text) {
    if (out.size() >= max_chars) return out + "...";
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\\') {
      out += "\\\\";
    } else if (c < 0x20 || c >= 0x7f) {
      detail::append_hex_escape(out, c);
    } else {
      out += ch;
    }
  }
  return out;
}

}  // namespace pera::common
