#include "pera/sim/recorded_table.hpp"

#include <stdexcept>

namespace pera::sim {

std::size_t RecordedTable::column_index(const std::string& name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i] == name) return i;
  }
  throw std::out_of_range("recorded table: no column '" + name + "'");
}

std::vector<double> RecordedTable::column(const std::string& name) const {
  const std::size_t c = column_index(name);
  std::vector<double> out(rows());
  for (std::size_t r = 0; r < out.size(); ++r) out[r] = at(r, c);
  return out;
}

}  // namespace pera::sim
