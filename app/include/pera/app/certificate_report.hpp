// The torque certificate of a scenario's saturated law (docs/torque_certificate.md): computed
// from the scenario's controller model, alpha, desired trajectory (approach included), ticks and
// torque limits, cached in-process on exactly those, and reported as a table, as a YAML file
// (`pera check SCENARIO --certificate FILE`) and in a run's summary.yaml (`certificate:`).
#pragma once

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include "pera/analysis/torque_certificate.hpp"
#include "pera/app/scenario.hpp"

namespace pera::app {

/// Whether the scenario's law has a torque bound: the saturated law does; the unsaturated one
/// (Proposition 1, K_I z) has none, its feedback grows with the error.
bool has_torque_certificate(const Scenario& scenario);

/// The certificate of the scenario's saturated law. `bounds`: with the sups of the gravity
/// torques to 1e-6 N m (a second to several: the table and the YAML need them); without, the
/// radii and the decisions only (a fraction of a second: a run's summary needs no more).
/// Computed once per process for each distinct (controller model and its parameters, alpha,
/// trajectory and approach, control period and duration, torque limits), whatever else differs
/// (beta, K_c, R_c, the plant): sweeps reuse it. Thread-safe. Throws std::invalid_argument for a
/// scenario without a certificate (has_torque_certificate false), and what
/// analysis::certify_torque_limits throws.
std::shared_ptr<const analysis::TorqueCertificate> torque_certificate(const Scenario& scenario,
                                                                      bool bounds);

/// What a run's summary says of the certificate.
struct CertificateRunSummary {
  std::optional<double> tube_radius;  ///< [rad]; none for a law without a certificate
  double max_error = 0.0;  ///< max over the run's ticks of max_j |q_meas,j - q_d,j| [rad]
  std::optional<bool> stayed_in_tube;  ///< max_error <= tube_radius; none without a radius
  std::string note;  ///< why there is no radius (the law, or the certificate's failure)
};

/// The summary of a run that reached `max_error`: never throws (a certificate that cannot be
/// computed leaves the radius empty, with the reason in note).
CertificateRunSummary certificate_run_summary(const Scenario& scenario, double max_error);

/// The `certificate:` block of summary.yaml.
std::string format_certificate_summary_yaml(const CertificateRunSummary& summary);

/// The table `pera check --certificate` prints, and the YAML file it writes. The certificate
/// must have its bounds. seconds: how long it took, for the table only (the file is
/// deterministic).
std::string format_certificate_table(const Scenario& scenario,
                                     const analysis::TorqueCertificate& certificate,
                                     double seconds);
std::string format_certificate_yaml(const Scenario& scenario,
                                    const analysis::TorqueCertificate& certificate);

/// `pera check SCENARIO --certificate FILE`: computes the certificate, prints the table to
/// `out`, writes the YAML to `file` (atomically). Returns the exit code: 0, 1 for a scenario
/// without a certificate or one that cannot be computed (message on `err`), 3 when the file
/// cannot be written.
int certificate_command(const Scenario& scenario, const std::string& file, std::ostream& out,
                        std::ostream& err);

}  // namespace pera::app
