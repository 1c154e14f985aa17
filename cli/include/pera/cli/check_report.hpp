// What `pera check` prints for a valid scenario: what the run will cost (scenario_cost.hpp)
// against its budget, and where it writes.
#pragma once

#include <string>

#include "pera/scenario/setup.hpp"

namespace pera::cli {

/// Lines of text, each ending in a newline. Builds the controller once to ask it what its x_c
/// step costs at the control period.
std::string check_report(const scenario::Setup& setup);

}  // namespace pera::cli
