// The torque certificate's progress on stderr while a command waits for it (issue 17: a 7-joint
// certificate can take minutes, and used to print nothing): the boxes evaluated against the
// budget (budget.certificate_boxes), the most there can be, through common::ProgressBar (a bar
// on a terminal, plain lines otherwise). Nothing for work under a second
// (scenario::CertificateTask), nothing when quiet. The coupled loop's walk along the orbit
// (analysis::CoupledLoopProgress, the same callback) shows its ticks the same way.
#pragma once

#include <optional>
#include <string>
#include <utility>

#include "pera/common/progress_bar.hpp"
#include "pera/scenario/certificate_task.hpp"

namespace pera::cli {

class CertificateProgressDisplay {
 public:
  explicit CertificateProgressDisplay(bool quiet, std::string label = "certificate",
                                      std::string unit = "boxes")
      : quiet_(quiet), label_(std::move(label)), unit_(std::move(unit)) {}
  /// What CertificateTask::wait calls. The display must outlive it.
  scenario::CertificateProgress callback();
  /// The certificate is done (or stopped): ends what was shown, if anything.
  void finish();

 private:
  bool quiet_;
  std::string label_, unit_;
  std::optional<common::ProgressBar> bar_;
  long done_ = 0;
};

}  // namespace pera::cli
