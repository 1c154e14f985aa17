// The torque certificate of a run, computed beside its loop (issue 17): started on its own
// thread before the loop, waited for after it. The certificate needs nothing of the run (its
// inputs are the Setup's), so a run pays only for what is left of it when the loop ends, and
// nothing when the Setup already keeps it (a sweep's later runs).
//
// Stopping: the certificate reads this task's own flag, not the caller's, so that the task can
// also be cancelled when the run ends without a signal (a loop that throws, a task destroyed
// before it was waited for). wait() forwards the caller's stop flag to it every 10 ms, which is
// what the certificate's stop latency gains at most.
#pragma once

#include <atomic>
#include <functional>
#include <future>
#include <memory>

#include "pera/analysis/torque_certificate.hpp"
#include "pera/scenario/setup.hpp"

namespace pera::scenario {

/// Called while wait() waits, once a second has passed, about ten times a second: `done` boxes
/// evaluated of at most `budget` (budget.certificate_boxes).
using CertificateProgress = std::function<void(long done, long budget)>;

class CertificateTask {
 public:
  /// Starts computing `setup`'s certificate (Setup::certificate: with its bounds when `bounds`)
  /// on a thread of its own. The Setup must have a certificate and outlive the task.
  CertificateTask(const Setup& setup, bool bounds);
  /// Cancels a certificate not waited for, and waits for its thread.
  ~CertificateTask();
  CertificateTask(const CertificateTask&) = delete;
  CertificateTask& operator=(const CertificateTask&) = delete;

  /// Stops the certificate soon (it returns marked interrupted).
  void cancel() { cancel_.store(true, std::memory_order_relaxed); }

  /// The certificate, once computed. While waiting, `stop` (may be null) is read every 10 ms
  /// and, once set, cancels it; `progress` (may be empty) is called as its type says. Rethrows
  /// what the computation threw. Once only.
  std::shared_ptr<const analysis::TorqueCertificate> wait(const std::atomic<bool>* stop,
                                                          const CertificateProgress& progress);

 private:
  std::atomic<bool> cancel_{false};
  std::atomic<long> boxes_{0};
  long budget_ = 0;
  std::future<std::shared_ptr<const analysis::TorqueCertificate>> result_;
};

}  // namespace pera::scenario
