#include "pera/analysis/trajectory_tube.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace pera::analysis {

TrajectoryTube::TrajectoryTube(const planning::Trajectory& trajectory, double control_period,
                               long periods, std::size_t max_leaves, std::size_t ticks_per_leaf)
    : trajectory_(&trajectory), control_period_(control_period) {
  if (!(control_period > 0.0) || !std::isfinite(control_period)) {
    throw std::invalid_argument("trajectory tube: the control period must be positive");
  }
  if (periods < 0) throw std::invalid_argument("trajectory tube: periods must be >= 0");
  if (max_leaves < 1 || ticks_per_leaf < 1) {
    throw std::invalid_argument("trajectory tube: needs at least one leaf and one tick a leaf");
  }
  n_ = trajectory.dof();
  const auto n = static_cast<std::size_t>(n_);
  ticks_ = static_cast<std::size_t>(periods) + 1;
  per_leaf_ = std::max(ticks_per_leaf, (ticks_ + max_leaves - 1) / max_leaves);
  Level leaves;
  leaves.size = (ticks_ + per_leaf_ - 1) / per_leaf_;
  leaves.data.resize(leaves.size * 2 * n);
  for (std::size_t k = 0; k < ticks_; ++k) {
    const Vector q = q_d(k);
    if (q.size() != n_ || !q.allFinite()) {
      throw std::invalid_argument("trajectory tube: q_d is not finite (or mis-sized) at t = " +
                                  std::to_string(static_cast<double>(k) * control_period) + " s");
    }
    double* box = leaves.data.data() + (k / per_leaf_) * 2 * n;
    const bool first = k % per_leaf_ == 0;
    for (std::size_t j = 0; j < n; ++j) {
      const double x = q(static_cast<Eigen::Index>(j));
      box[j] = first ? x : std::min(box[j], x);
      box[n + j] = first ? x : std::max(box[n + j], x);
    }
  }
  levels_.push_back(std::move(leaves));
  while (levels_.back().size > 1) {
    const Level& below = levels_.back();
    Level level;
    level.size = (below.size + 1) / 2;
    level.data.resize(level.size * 2 * n);
    for (std::size_t i = 0; i < level.size; ++i) {
      double* box = level.data.data() + i * 2 * n;
      const double* left = below.data.data() + 2 * i * 2 * n;
      std::copy(left, left + 2 * n, box);
      if (2 * i + 1 < below.size) {
        const double* right = left + 2 * n;
        for (std::size_t j = 0; j < n; ++j) {
          box[j] = std::min(box[j], right[j]);
          box[n + j] = std::max(box[n + j], right[n + j]);
        }
      }
    }
    levels_.push_back(std::move(level));
  }
}

Vector TrajectoryTube::q_d(std::size_t tick) const {
  // k * h, as the runner's tick times (not a running sum).
  return trajectory_->sample(static_cast<double>(tick) * control_period_).q;
}

TrajectoryTube::Region TrajectoryTube::region(double radius) const {
  if (!(radius >= 0.0) || !std::isfinite(radius)) {
    throw std::invalid_argument("trajectory tube: the radius must be >= 0 and finite");
  }
  return Region(*this, radius);
}

void TrajectoryTube::Region::bounding_box(Vector& lower, Vector& upper) const {
  const double* root = tube_->node(tube_->levels_.size() - 1, 0);
  const int n = tube_->n_;
  lower = Eigen::Map<const Vector>(root, n).array() - radius_;
  upper = Eigen::Map<const Vector>(root + n, n).array() + radius_;
}

bool TrajectoryTube::Region::meets(const Vector& centre, const Vector& half_width,
                                   Vector& witness) const {
  const auto n = static_cast<std::size_t>(tube_->n_);
  // Does the box meet the box lower..upper grown by the radius?
  auto meets_box = [&](const double* lower, const double* upper) {
    for (std::size_t j = 0; j < n; ++j) {
      const auto e = static_cast<Eigen::Index>(j);
      if (lower[j] - radius_ > centre(e) + half_width(e) ||
          upper[j] + radius_ < centre(e) - half_width(e)) {
        return false;
      }
    }
    return true;
  };
  // Depth-first walk; each level pushes at most one pending sibling, and a tree over at most
  // 2^64 leaves has at most 64 levels.
  std::array<std::pair<std::size_t, std::size_t>, 128> stack;
  std::size_t top = 0;
  stack[top++] = {tube_->levels_.size() - 1, 0};
  while (top > 0) {
    const auto [level, index] = stack[--top];
    const double* box = tube_->node(level, index);
    if (!meets_box(box, box + n)) continue;
    if (level > 0) {
      const std::size_t first = 2 * index;
      if (first + 1 < tube_->levels_[level - 1].size) stack[top++] = {level - 1, first + 1};
      stack[top++] = {level - 1, first};
      continue;
    }
    // A leaf: its ticks, one by one.
    const std::size_t end = std::min(tube_->ticks_, (index + 1) * tube_->per_leaf_);
    for (std::size_t k = index * tube_->per_leaf_; k < end; ++k) {
      const Vector q = tube_->q_d(k);
      if (!meets_box(q.data(), q.data())) continue;
      // The point of this tick's box closest to the centre: in the box, since the two meet.
      witness = centre.array().max(q.array() - radius_).min(q.array() + radius_).matrix();
      return true;
    }
  }
  return false;
}

}  // namespace pera::analysis
