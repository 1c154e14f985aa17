// Every error the pera command prints goes through print_error: "pera: " and the message on one
// line of printable text. What a message echoes (a file or folder name, a sweep key, an
// argument) is the user's and may hold a line break or an escape sequence; here, at the one
// place messages leave the program, control characters are written as \xNN, so that an error
// is always one line and never drives the terminal (the scenario loader escapes what it
// echoes the same way, common/printable_text.hpp).
#pragma once

#include <iostream>
#include <sstream>
#include <string>
#include <utility>

#include "pera/common/printable_text.hpp"

namespace pera::cli {

/// "pera: " + the parts as a stream writes them, control characters escaped, + "\n" on stderr.
template <class... Parts>
void print_error(Parts&&... parts) {
  std::ostringstream text;
  (text << ... << std::forward<Parts>(parts));
  std::cerr << "pera: " << common::without_control_characters(text.str()) << "\n";
}

}  // namespace pera::cli
