// What `pera check` says of a scenario's gains: each joint's sampled, linearised loop
// (control/joint_loop_stability.hpp) where M_ii is smallest and largest along the trajectory,
// the design when the gains are `auto`, and warnings: a loop unstable at the control period, a
// torque certificate that holds only close to the trajectory.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "pera/analysis/coupled_loop.hpp"
#include "pera/scenario/certificate_task.hpp"
#include "pera/scenario/setup.hpp"

namespace pera::cli {

struct GainCheck {
  std::vector<std::string> lines;     ///< what the report prints, without indentation
  std::vector<std::string> warnings;  ///< one line each, without "warning: "
  bool interrupted = false;           ///< the stop flag ended the certificate (a line says so)
};

/// The torque certificate is looked at only when `with_certificate` (a fraction of a second to a
/// second: its radii). Never throws: what cannot be computed is said in a line.
/// `certificate_bounds`: read the certificate with its bounds (`pera check --certificate`, which
/// prints its table next), so that one certificate is computed and the line and the table agree.
/// `stop`: read while the certificate is computed (Setup::certificate); once set, the line says
/// it was interrupted and the caller, which owns the flag, decides what follows. `progress`:
/// called while the certificate is computed (scenario::CertificateTask::wait).
GainCheck gain_check(const scenario::Setup& setup, bool with_certificate,
                     bool certificate_bounds = false, const std::atomic<bool>* stop = nullptr,
                     const scenario::CertificateProgress& progress = {});

struct CoupledCheck {
  std::string line;
  bool interrupted = false;  ///< `stop` was set during the walk: the line says so
};

/// `pera check --coupled`'s line: the coupled closed loop's growth a tick along the run's orbit
/// (scenario::coupled_loop; docs/loop_analysis.md), sensor delay included. Never throws: what
/// cannot be computed is said in the line. `stop` and `progress` as the walk reads them
/// (analysis::CoupledLoopRequest).
CoupledCheck coupled_check(const scenario::Setup& setup, const std::atomic<bool>* stop = nullptr,
                           const analysis::CoupledLoopProgress& progress = {});

/// The certificate's radius below which a warning is given [rad]: the tracking bound the bench
/// holds runs to, so that a run that meets it stays where the limits are proven.
inline constexpr double kCertificateWarningRadius = 0.05;

}  // namespace pera::cli
