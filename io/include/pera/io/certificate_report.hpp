// The torque certificate of a scenario's saturated law (docs/torque_certificate.md), as the
// Setup computes and keeps it (Setup::certificate), reported as a table, as a YAML file
// (`pera check SCENARIO --certificate FILE`, app/certificate_command.hpp) and in a run's
// summary.yaml (`certificate:`).
#pragma once

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include "pera/analysis/torque_certificate.hpp"
#include "pera/scenario/scenario.hpp"
#include "pera/scenario/setup.hpp"

namespace pera::io {

/// The table `pera check --certificate` prints, and the YAML file it writes. The certificate
/// must have its bounds. seconds: how long it took, for the table only (the file is
/// deterministic).
std::string format_certificate_table(const scenario::Setup& setup,
                                     const analysis::TorqueCertificate& certificate,
                                     double seconds);
std::string format_certificate_yaml(const scenario::Setup& setup,
                                    const analysis::TorqueCertificate& certificate);

}  // namespace pera::io
