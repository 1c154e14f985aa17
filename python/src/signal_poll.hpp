// Where a run in Python's main thread notices Ctrl-C. The runner hands each recorded row to a
// RowSink; this one keeps nothing (the rows are kept by the runner, in the table the module
// hands to numpy) and, now and then, takes the GIL back to run Python's pending signal handlers.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>

#include "pera/sim/row_sink.hpp"

namespace pera::python {

class SignalPoll final : public sim::RowSink {
 public:
  /// enabled: the run is in Python's main thread (the only one that runs signal handlers).
  /// When a handler raises (KeyboardInterrupt), `stop` is set (the runner ends the run after
  /// the tick) and the exception is kept to be raised after the run.
  /// The clock is read every `rows_per_clock_read` recorded rows (at least 1).
  SignalPoll(bool enabled, std::atomic<bool>* stop, unsigned rows_per_clock_read);
  ~SignalPoll() override;
  SignalPoll(const SignalPoll&) = delete;
  SignalPoll& operator=(const SignalPoll&) = delete;

  bool add_row(const double* row, std::size_t cols) override;

  /// A signal's handler raised: the exception is pending again in the calling thread once
  /// restore_error() is called with the GIL held.
  bool raised() const { return error_type_ != nullptr; }
  void restore_error();

 private:
  void poll();

  bool enabled_;
  std::atomic<bool>* stop_;
  unsigned rows_per_clock_read_;
  unsigned rows_ = 0;
  std::chrono::steady_clock::time_point last_poll_;
  void* error_type_ = nullptr;  // PyObject*, owned (PyErr_Fetch)
  void* error_value_ = nullptr;
  void* error_traceback_ = nullptr;
};

}  // namespace pera::python
