// `pera check SCENARIO --certificate FILE`: the torque certificate's table on the terminal and
// its YAML in a file (pera/io/certificate_report.hpp formats both).
#pragma once

#include <iosfwd>
#include <string>

#include "pera/scenario/setup.hpp"

namespace pera::cli {

/// `pera check SCENARIO --certificate FILE`: computes the certificate, prints the table to
/// `out`, writes the YAML to `file` (atomically). Returns the exit code: 0, 1 for a scenario
/// without a certificate or one that cannot be computed (message on `err`), 3 when the file
/// cannot be written.
int certificate_command(const scenario::Setup& setup, const std::string& file, std::ostream& out,
                        std::ostream& err);

}  // namespace pera::cli
