// `pera check SCENARIO --certificate FILE`: the torque certificate's table on the terminal and
// its YAML in a file (pera/io/certificate_report.hpp formats both).
#pragma once

#include <atomic>
#include <iosfwd>
#include <string>

#include "pera/scenario/setup.hpp"

namespace pera::cli {

/// `pera check SCENARIO --certificate FILE`: computes the certificate, prints the table to
/// `out`, writes the YAML to `file` (atomically). Returns the exit code: 0, 1 for a scenario
/// without a certificate or one that cannot be computed (message on `err`), 3 when the file
/// cannot be written. `stop` (the command's g_stop) set while the certificate is computed: no
/// table, nothing written to `file`, and a file or symlink already at `file` (an earlier
/// check's) removed, so that nothing there passes for this check's certificate; one line on
/// `err`, and 128 + the signal (SIGINT when none was recorded).
int certificate_command(const scenario::Setup& setup, const std::string& file, std::ostream& out,
                        std::ostream& err, const std::atomic<bool>* stop = nullptr);

}  // namespace pera::cli
