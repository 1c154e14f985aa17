// What `pera check --keys [PREFIX]` prints: the scenario schema (scenario_schema.hpp), one key a
// block, its type, range, unit and default on the first line and its help below, so that a user
// reads what a key takes without opening the README (which a test holds to the same table).
#pragma once

#include <string>

namespace pera::cli {

/// The keys whose path is `prefix` or starts with `prefix.` (all keys for an empty prefix), as
/// lines of text each ending in a newline; "" when no key matches.
std::string scenario_key_listing(const std::string& prefix = "");

}  // namespace pera::cli
