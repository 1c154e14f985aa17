// `pera compare RUN_A RUN_B [--out DIR] [--tolerance RAD]`: two run folders of one robot
// compared joint by joint (pera/studies/run_comparison.hpp, docs/compare.md).
#pragma once

#include <string>
#include <vector>

namespace pera::cli {

/// `pera compare` (its arguments after "compare"); returns the exit code: 0 the runs agree,
/// 1 bad arguments or runs that cannot be compared, 3 --out not written, 4 the runs differ.
int compare_command(const std::vector<std::string>& args);

}  // namespace pera::cli
