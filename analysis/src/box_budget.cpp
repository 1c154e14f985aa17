#include "pera/analysis/box_budget.hpp"

#include <algorithm>
#include <stdexcept>

namespace pera::analysis {

BoxBudget::BoxBudget(long total, long per_search_cap, long planned)
    : total_(total), cap_(per_search_cap), planned_(planned) {
  if (total < 1 || per_search_cap < 1 || planned < 1) {
    throw std::invalid_argument("box budget: the total, the cap and the searches must be >= 1");
  }
}

long BoxBudget::share() const {
  const long left = std::max(total_ - spent_, 0L);
  return std::clamp(left / std::max(planned_, 1L), 1L, cap_);
}

void BoxBudget::charge(long boxes) {
  spent_ += boxes;
  planned_ = std::max(planned_ - 1, 0L);
}

void BoxBudget::cancel(long searches) { planned_ = std::max(planned_ - searches, 0L); }

}  // namespace pera::analysis
