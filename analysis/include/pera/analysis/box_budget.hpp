// The torque certificate's box budget (budget.certificate_boxes): the boxes its branch and
// bounds may evaluate in all, shared out over its searches in the order they run. The searches
// are many (per joint a global decision, up to 16 decisions of the radius's bisection, and with
// the bounds two sups) and need very different numbers of boxes, so a fixed cap per search
// would either waste the budget or starve the hard ones. Each search instead gets what is left
// over the square root of the searches still planned (most need few boxes: an even share
// starved the hard ones while most of the budget went unused), keeping a box for each of the
// others; what a search leaves unused goes to the later ones. The shares depend only on the
// counts, never on time or threads, so a budget gives the same certificate, bytes included, on
// any machine (docs/torque_certificate.md).
#pragma once

namespace pera::analysis {

class BoxBudget {
 public:
  /// `total` boxes (>= 1) for `planned` searches (>= 1); no search gets more than
  /// `per_search_cap` (the heap of one search holds its boxes in memory).
  BoxBudget(long total, long per_search_cap, long planned);

  /// The boxes the next search may evaluate: what is left over the square root of the searches
  /// still planned, at least 1 (a search always bounds its first box: a rigorous, if loose,
  /// bound), at most the per-search cap. While total >= planned (the caller's to ensure) and
  /// each search stays within its share, the searches never evaluate more than `total` in all:
  /// each share leaves at least one box for each of the other searches planned.
  long share() const;
  /// A search ran and evaluated `boxes`: charged, and one fewer search planned.
  void charge(long boxes);
  /// `searches` of those planned will not run (a joint certified globally needs no bisection):
  /// their shares go to the others.
  void cancel(long searches);

  long total() const { return total_; }
  long spent() const { return spent_; }

 private:
  long total_, cap_, planned_;
  long spent_ = 0;
};

}  // namespace pera::analysis
