#include "certificate_progress.hpp"

namespace pera::cli {

scenario::CertificateProgress CertificateProgressDisplay::callback() {
  if (quiet_) return {};
  return [this](long done, long budget) {
    // The boxes before the first display (a second's worth) do not count in its rate.
    if (!bar_) bar_.emplace(label_, unit_, budget, done, false);
    done_ = done;
    bar_->update(done);
  };
}

void CertificateProgressDisplay::finish() {
  if (bar_) bar_->finish(done_);
  bar_.reset();
}

}  // namespace pera::cli
