#include "pera/scenario/certificate_task.hpp"

#include <chrono>

namespace pera::scenario {

CertificateTask::CertificateTask(const Setup& setup, bool bounds)
    : budget_(static_cast<long>(setup.scenario().budget.certificate_boxes)) {
  result_ = std::async(std::launch::async, [&setup, bounds, this] {
    return setup.certificate(bounds, &cancel_, &boxes_);
  });
}

CertificateTask::~CertificateTask() {
  cancel();
  // The future of std::async joins its thread when destroyed: a certificate cancelled returns
  // within milliseconds.
  if (result_.valid()) result_.wait();
}

std::shared_ptr<const analysis::TorqueCertificate> CertificateTask::wait(
    const std::atomic<bool>* stop, const CertificateProgress& progress) {
  using namespace std::chrono_literals;
  const auto start = std::chrono::steady_clock::now();
  auto last_shown = start;
  bool shown = false;
  while (result_.wait_for(10ms) != std::future_status::ready) {
    if (stop != nullptr && stop->load(std::memory_order_relaxed)) cancel();
    const auto now = std::chrono::steady_clock::now();
    // Work of less than a second shows nothing.
    if (progress && now - start >= 1s && now - last_shown >= 100ms) {
      last_shown = now;
      shown = true;
      progress(boxes_.load(std::memory_order_relaxed), budget_);
    }
  }
  if (shown) progress(boxes_.load(std::memory_order_relaxed), budget_);  // the final count
  return result_.get();
}

}  // namespace pera::scenario
