// The time series a run records: named columns (SI units in the names), rows of doubles,
// stored flat so that a long run costs one allocation per doubling and no per-row objects.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace pera::sim {

class RecordedTable {
 public:
  RecordedTable() = default;
  explicit RecordedTable(std::vector<std::string> columns) : columns_(std::move(columns)) {}

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t cols() const { return columns_.size(); }
  std::size_t rows() const { return columns_.empty() ? 0 : values_.size() / columns_.size(); }
  void reserve(std::size_t rows) { values_.reserve(rows * columns_.size()); }

  /// Appends a row of cols() values, to be filled through the returned pointer.
  double* append_row() {
    values_.resize(values_.size() + columns_.size());
    return values_.data() + values_.size() - columns_.size();
  }
  double at(std::size_t row, std::size_t col) const { return values_[row * columns_.size() + col]; }
  const double* row(std::size_t r) const { return values_.data() + r * columns_.size(); }

  /// Index of the named column; throws std::out_of_range if there is none.
  std::size_t column_index(const std::string& name) const;
  std::vector<double> column(const std::string& name) const;

 private:
  std::vector<std::string> columns_;
  std::vector<double> values_;
};

}  // namespace pera::sim
