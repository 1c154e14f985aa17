// Where the runner sends each recorded row as it records it (a file being streamed, a test's
// collector), so that a run's memory does not grow with its duration.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

namespace pera::sim {

class RowSink {
 public:
  virtual ~RowSink() = default;
  /// Takes one row of `cols` values. False when the sink cannot take more (the run then stops);
  /// the sink says why itself.
  virtual bool add_row(const double* row, std::size_t cols) = 0;
};

/// Sends each row to several sinks in turn (the file being streamed, the rows kept for the
/// pictures); refuses it as soon as one of them does.
class RowFanOut final : public RowSink {
 public:
  explicit RowFanOut(std::vector<RowSink*> sinks) : sinks_(std::move(sinks)) {}
  bool add_row(const double* row, std::size_t cols) override {
    for (RowSink* s : sinks_) {
      if (!s->add_row(row, cols)) return false;
    }
    return true;
  }

 private:
  std::vector<RowSink*> sinks_;
};

}  // namespace pera::sim
