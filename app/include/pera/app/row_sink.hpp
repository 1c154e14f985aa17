// Where the runner sends each recorded row as it records it (a file being streamed, a test's
// collector), so that a run's memory does not grow with its duration.
#pragma once

#include <cstddef>

namespace pera::app {

class RowSink {
 public:
  virtual ~RowSink() = default;
  /// Takes one row of `cols` values. False when the sink cannot take more (the run then stops);
  /// the sink says why itself.
  virtual bool add_row(const double* row, std::size_t cols) = 0;
};

}  // namespace pera::app
