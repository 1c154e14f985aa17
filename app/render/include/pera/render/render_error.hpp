// A failure of the off-screen renderer (no OSMesa context, a shader that does not compile, a
// missing font); what() is one line saying what failed and, where known, what to do.
#pragma once

#include <stdexcept>

namespace pera::render {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace pera::render
