#include "column_sink.hpp"

#include <pybind11/pybind11.h>

namespace pera::python {

namespace {

// How often a run in the main thread takes the GIL to run Python's pending signal handlers:
// often enough that Ctrl-C feels immediate, rarely enough to cost nothing (a GIL round trip is
// a few microseconds, 20 times a second).
constexpr auto kPollInterval = std::chrono::milliseconds(50);

}  // namespace

ColumnSink::ColumnSink(std::size_t columns, std::size_t rows, bool poll_signals,
                       std::atomic<bool>* stop)
    : columns_(columns),
      poll_signals_(poll_signals),
      stop_(stop),
      last_poll_(std::chrono::steady_clock::now()) {
  for (auto& c : columns_) c.reserve(rows);
}

bool ColumnSink::add_row(const double* row, std::size_t cols) {
  // The runner's rows always have the table's width; one that does not is refused (the run
  // then fails and says the recording could not be written).
  if (cols != columns_.size()) return false;
  for (std::size_t c = 0; c < cols; ++c) columns_[c].push_back(row[c]);
  if (poll_signals_) poll();
  return true;
}

void ColumnSink::poll() {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_poll_ < kPollInterval || signal_raised()) return;
  last_poll_ = now;
  pybind11::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) {
    PyObject *type = nullptr, *value = nullptr, *traceback = nullptr;
    PyErr_Fetch(&type, &value, &traceback);
    error_type_ = type;
    error_value_ = value;
    error_traceback_ = traceback;
    stop_->store(true, std::memory_order_relaxed);
  }
}

void ColumnSink::restore_signal_error() {
  if (!signal_raised()) return;
  PyErr_Restore(static_cast<PyObject*>(error_type_), static_cast<PyObject*>(error_value_),
                static_cast<PyObject*>(error_traceback_));
  error_type_ = error_value_ = error_traceback_ = nullptr;
}

}  // namespace pera::python
