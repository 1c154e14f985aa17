#include "signal_poll.hpp"

#include <pybind11/pybind11.h>

namespace pera::python {

namespace {

// How often a run in the main thread takes the GIL to run Python's pending signal handlers:
// often enough that Ctrl-C feels immediate, rarely enough to cost nothing (a GIL round trip is
// microseconds, 20 times a second).
constexpr auto kPollInterval = std::chrono::milliseconds(50);

}  // namespace

SignalPoll::SignalPoll(bool enabled, std::atomic<bool>* stop, unsigned rows_per_clock_read)
    : enabled_(enabled),
      stop_(stop),
      rows_per_clock_read_(rows_per_clock_read > 0 ? rows_per_clock_read : 1),
      last_poll_(std::chrono::steady_clock::now()) {}

SignalPoll::~SignalPoll() {
  if (!raised()) return;
  // Not restored (an exception left the run first): drop the references under the GIL.
  pybind11::gil_scoped_acquire gil;
  Py_XDECREF(static_cast<PyObject*>(error_type_));
  Py_XDECREF(static_cast<PyObject*>(error_value_));
  Py_XDECREF(static_cast<PyObject*>(error_traceback_));
}

bool SignalPoll::add_row(const double*, std::size_t) {
  if (enabled_ && ++rows_ % rows_per_clock_read_ == 0) poll();
  return true;
}

void SignalPoll::poll() {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_poll_ < kPollInterval || raised()) return;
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

void SignalPoll::restore_error() {
  if (!raised()) return;
  PyErr_Restore(static_cast<PyObject*>(error_type_), static_cast<PyObject*>(error_value_),
                static_cast<PyObject*>(error_traceback_));
  error_type_ = error_value_ = error_traceback_ = nullptr;
}

}  // namespace pera::python
