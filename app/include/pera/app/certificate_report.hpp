// The torque certificate of a scenario's saturated law (docs/torque_certificate.md), as the
// Setup computes and keeps it (Setup::certificate), reported as a table, as a YAML file
// (`pera check SCENARIO --certificate FILE`) and in a run's summary.yaml (`certificate:`).
#pragma once

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include "pera/analysis/torque_certificate.hpp"
#include "pera/app/scenario.hpp"
#include "pera/app/setup.hpp"

namespace pera::app {

/// What a run's summary says of the certificate.
struct CertificateRunSummary {
  std::optional<double> tube_radius;  ///< [rad]; none for a law without a certificate
  double max_error = 0.0;  ///< max over the run's ticks of max_j |q_meas,j - q_d,j| [rad]
  std::optional<bool> stayed_in_tube;  ///< max_error <= tube_radius; none without a radius
  std::string note;  ///< why there is no radius (the law, or the certificate's failure)
};

/// The summary of a run that reached `max_error`: never throws (a certificate that cannot be
/// computed leaves the radius empty, with the reason in note).
CertificateRunSummary certificate_run_summary(const Setup& setup, double max_error);

/// The table `pera check --certificate` prints, and the YAML file it writes. The certificate
/// must have its bounds. seconds: how long it took, for the table only (the file is
/// deterministic).
std::string format_certificate_table(const Setup& setup,
                                     const analysis::TorqueCertificate& certificate,
                                     double seconds);
std::string format_certificate_yaml(const Setup& setup,
                                    const analysis::TorqueCertificate& certificate);

/// `pera check SCENARIO --certificate FILE`: computes the certificate, prints the table to
/// `out`, writes the YAML to `file` (atomically). Returns the exit code: 0, 1 for a scenario
/// without a certificate or one that cannot be computed (message on `err`), 3 when the file
/// cannot be written.
int certificate_command(const Setup& setup, const std::string& file, std::ostream& out,
                        std::ostream& err);

}  // namespace pera::app
