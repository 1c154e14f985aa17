// A failure of the off-screen renderer (no OSMesa context, a shader that does not compile, a
// missing font); what() is one line saying what failed and, where known, what to do.
#pragma once

#include <stdexcept>

namespace pera::render {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Drawing stopped because the caller asked it to (a signal): what it was writing is removed.
class RenderInterrupted : public std::runtime_error {
 public:
  RenderInterrupted() : std::runtime_error("interrupted") {}
};

}  // namespace pera::render
