// What a run's summary says of the torque certificate (docs/torque_certificate.md): plain data
// that a Result carries. The closed loop computes no certificate: the scenario layer fills it
// from the Setup's certificate (certificate_run_summary).
#pragma once

#include <optional>
#include <string>

namespace pera::sim {

/// What a run's summary says of the certificate.
struct CertificateRunSummary {
  std::optional<double> tube_radius;  ///< [rad]; none for a law without a certificate
  double max_error = 0.0;  ///< max over the run's ticks of max_j |q_meas,j - q_d,j| [rad]
  std::optional<bool> stayed_in_tube;  ///< max_error <= tube_radius; none without a radius
  std::string note;  ///< why there is no radius (the law, or the certificate's failure)
  /// The run's stop flag ended the certificate's computation: no radius (note says so).
  bool interrupted = false;
  /// The certificate's budget (budget.certificate_boxes) was reached: the radius is proved, but
  /// may be smaller than the largest. Only ever false; none when it was not reached.
  std::optional<bool> exact;
};

}  // namespace pera::sim
