#include "pera/analysis/box_budget.hpp"

#include <algorithm>
#include <cmath>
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
  const long planned = std::max(planned_, 1L);
  // Over the square root of the searches planned, not over their number: most of them (the
  // bisection's steps, a decision far from its threshold) need few boxes, and an even share
  // left a hard early search short while most of the budget went unused (a 2-joint chain's
  // certificate inexact with 3% of its budget spent). At most what leaves a box for each of the
  // others, so the total is never exceeded.
  const long root = static_cast<long>(std::ceil(std::sqrt(static_cast<double>(planned))));
  return std::clamp(std::min(left / root, left - (planned - 1)), 1L, cap_);
}

void BoxBudget::charge(long boxes) {
  spent_ += boxes;
  planned_ = std::max(planned_ - 1, 0L);
}

void BoxBudget::cancel(long searches) { planned_ = std::max(planned_ - searches, 0L); }

}  // namespace pera::analysis
