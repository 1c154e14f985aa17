// Checks on a URDF's text before urdfdom parses it, for what the parser cannot be trusted with:
// nesting deep enough to overflow its stack, and numbers it would read as something else.
#pragma once

#include <cstddef>
#include <string>

namespace pera::urdf {

/// Element nesting depth of XML text (comments, declarations, CDATA and processing
/// instructions do not nest; self-closing tags open nothing).
std::size_t xml_depth(const std::string& text);

/// Throws DescriptionError ("SOURCE: line N: ...") for a numeric attribute with a token that is
/// not a finite number.
void check_numeric_attributes(const std::string& source, const std::string& text);

}  // namespace pera::urdf
