// The torque certificate of a scenario's saturated law (docs/torque_certificate.md), as the
// Setup computes and keeps it (Setup::certificate), reported as a table, as a YAML file
// (`pera check SCENARIO --certificate FILE`) and in a run's summary.yaml (`certificate:`).
#pragma once

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include "pera/analysis/torque_certificate.hpp"
#include "pera/scenario/scenario.hpp"
#include "pera/scenario/setup.hpp"

namespace pera::app {

/// The table `pera check --certificate` prints, and the YAML file it writes. The certificate
/// must have its bounds. seconds: how long it took, for the table only (the file is
/// deterministic).
std::string format_certificate_table(const scenario::Setup& setup,
                                     const analysis::TorqueCertificate& certificate,
                                     double seconds);
std::string format_certificate_yaml(const scenario::Setup& setup,
                                    const analysis::TorqueCertificate& certificate);

/// `pera check SCENARIO --certificate FILE`: computes the certificate, prints the table to
/// `out`, writes the YAML to `file` (atomically). Returns the exit code: 0, 1 for a scenario
/// without a certificate or one that cannot be computed (message on `err`), 3 when the file
/// cannot be written.
int certificate_command(const scenario::Setup& setup, const std::string& file, std::ostream& out,
                        std::ostream& err);

}  // namespace pera::app
