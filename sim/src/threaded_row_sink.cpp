#include "pera/sim/threaded_row_sink.hpp"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <stdexcept>

namespace pera::sim {

namespace {

double thread_cpu_seconds() {
  timespec t{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Rows the writer hands down before it gives their room back: a full ring frees in steps
// this size, not only once a whole contiguous stretch is written.
constexpr std::size_t kReleaseEvery = 256;

}  // namespace

ThreadedRowSink::ThreadedRowSink(RowSink& downstream, std::size_t cols, std::size_t ring_bytes)
    : downstream_(downstream),
      ring_(cols, std::max<std::size_t>(1, ring_bytes / (cols * sizeof(double)))),
      thread_([this] { run(); }) {}

ThreadedRowSink::~ThreadedRowSink() { finish(); }

bool ThreadedRowSink::add_row(const double* row, std::size_t cols) {
  if (cols != ring_.cols()) {
    throw std::invalid_argument("ThreadedRowSink: a row of " + std::to_string(cols) +
                                " values, the ring's are " + std::to_string(ring_.cols()));
  }
  if (failed_.load(std::memory_order_relaxed)) return false;
  loop_waited_s_ += ring_.push(row);
  return true;
}

void ThreadedRowSink::finish() {
  if (!thread_.joinable()) return;
  const auto start = std::chrono::steady_clock::now();
  ring_.close();
  thread_.join();
  timing_.after_loop_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  timing_.loop_waited_s = loop_waited_s_;
}

void ThreadedRowSink::run() {
  const double cpu_start = thread_cpu_seconds();
  double busy = 0.0;
  long rows = 0;
  bool refused = false;
  const std::size_t cols = ring_.cols();
  for (;;) {
    const double* first = nullptr;
    const std::size_t n = std::min(ring_.take(&first), kReleaseEvery);
    if (n == 0) break;
    if (!refused) {
      const auto start = std::chrono::steady_clock::now();
      try {
        for (std::size_t r = 0; r < n && !refused; ++r) {
          if (downstream_.add_row(first + r * cols, cols)) {
            ++rows;
          } else {
            refused = true;
          }
        }
      } catch (const std::exception& e) {
        error_ = e.what();
        refused = true;
      } catch (...) {
        error_ = "an unknown exception in the row writer";
        refused = true;
      }
      // After error_: the loop reads it only after finish(), but failed_ tells it to stop now.
      if (refused) failed_.store(true, std::memory_order_release);
      busy += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    ring_.release(n);
  }
  timing_.rows = rows;
  timing_.writer_wall_s = busy;
  timing_.writer_cpu_s = thread_cpu_seconds() - cpu_start;
}

}  // namespace pera::sim
