// The rows of a run kept column by column, as the Python module hands them out (one numpy array
// a column, no copy), and the place where a run in Python's main thread notices Ctrl-C.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

#include "pera/app/row_sink.hpp"

namespace pera::python {

class ColumnSink final : public app::RowSink {
 public:
  /// `columns` values a row, `rows` of them expected (more are taken, at a reallocation).
  /// poll_signals: in Python's main thread, check for a pending signal (Ctrl-C) now and then,
  /// taking the GIL for it; when one is pending, set `stop` (the runner ends the run after the
  /// tick) and keep the Python exception to raise after the run.
  ColumnSink(std::size_t columns, std::size_t rows, bool poll_signals, std::atomic<bool>* stop);

  bool add_row(const double* row, std::size_t cols) override;

  std::vector<std::vector<double>>& columns() { return columns_; }
  /// A signal's handler raised (KeyboardInterrupt): the exception is pending again in the
  /// calling thread once restore_signal_error() is called with the GIL held.
  bool signal_raised() const { return error_type_ != nullptr; }
  void restore_signal_error();

 private:
  void poll();

  std::vector<std::vector<double>> columns_;
  bool poll_signals_;
  std::atomic<bool>* stop_;
  std::chrono::steady_clock::time_point last_poll_;
  void* error_type_ = nullptr;  // PyObject*, owned (PyErr_Fetch)
  void* error_value_ = nullptr;
  void* error_traceback_ = nullptr;
};

}  // namespace pera::python
