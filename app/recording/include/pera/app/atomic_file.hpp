// Writing a file so that a reader never sees half of it: the run folder's files and the
// renderer's PNGs both go through here.
#pragma once

#include <string>

namespace pera::app {

/// Writes `content` to `path` through a temporary file and a rename. Throws std::runtime_error.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace pera::app
