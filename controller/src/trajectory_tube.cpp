#include "pera/controller/trajectory_tube.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace pera::control {

TrajectoryTube::TrajectoryTube(const Trajectory& trajectory, double control_period, long periods,
                               std::size_t max_leaves) {
  if (!(control_period > 0.0) || !std::isfinite(control_period)) {
    throw std::invalid_argument("trajectory tube: the control period must be positive");
  }
  if (periods < 0) throw std::invalid_argument("trajectory tube: periods must be >= 0");
  if (max_leaves < 1) throw std::invalid_argument("trajectory tube: max_leaves must be >= 1");
  n_ = trajectory.dof();
  const auto n = static_cast<std::size_t>(n_);
  samples_ = static_cast<std::size_t>(periods) + 1;
  const std::size_t per_leaf = (samples_ + max_leaves - 1) / max_leaves;
  Level leaves;
  leaves.size = (samples_ + per_leaf - 1) / per_leaf;
  leaves.data.resize(leaves.size * 3 * n);
  for (long k = 0; k <= periods; ++k) {
    // k * h, as the runner's tick times (not a running sum).
    const Vector q = trajectory.sample(static_cast<double>(k) * control_period).q;
    if (q.size() != n_ || !q.allFinite()) {
      throw std::invalid_argument("trajectory tube: q_d is not finite (or mis-sized) at t = " +
                                  std::to_string(static_cast<double>(k) * control_period) + " s");
    }
    const std::size_t leaf = static_cast<std::size_t>(k) / per_leaf;
    double* node = leaves.data.data() + leaf * 3 * n;
    const bool first = static_cast<std::size_t>(k) % per_leaf == 0;
    for (std::size_t j = 0; j < n; ++j) {
      const double x = q(static_cast<Eigen::Index>(j));
      node[j] = first ? x : std::min(node[j], x);
      node[n + j] = first ? x : std::max(node[n + j], x);
      if (first) node[2 * n + j] = x;
    }
  }
  leaves_ = leaves.size;
  levels_.push_back(std::move(leaves));
  while (levels_.back().size > 1) {
    const Level& below = levels_.back();
    Level level;
    level.size = (below.size + 1) / 2;
    level.data.resize(level.size * 3 * n);
    for (std::size_t i = 0; i < level.size; ++i) {
      double* node = level.data.data() + i * 3 * n;
      const double* left = below.data.data() + 2 * i * 3 * n;
      std::copy(left, left + 3 * n, node);
      if (2 * i + 1 < below.size) {
        const double* right = left + 3 * n;
        for (std::size_t j = 0; j < n; ++j) {
          node[j] = std::min(node[j], right[j]);
          node[n + j] = std::max(node[n + j], right[n + j]);
        }
      }
    }
    levels_.push_back(std::move(level));
  }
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
  // Depth-first walk; each level pushes at most one pending sibling, and a tree over at most
  // 2^64 leaves has at most 64 levels.
  std::array<std::pair<std::size_t, std::size_t>, 128> stack;
  std::size_t top = 0;
  stack[top++] = {tube_->levels_.size() - 1, 0};
  while (top > 0) {
    const auto [level, index] = stack[--top];
    const double* node = tube_->node(level, index);
    // Does the box meet the node's box grown by the radius?
    bool meets = true;
    for (std::size_t j = 0; j < n && meets; ++j) {
      const auto e = static_cast<Eigen::Index>(j);
      meets = node[j] - radius_ <= centre(e) + half_width(e) &&
              node[n + j] + radius_ >= centre(e) - half_width(e);
    }
    if (!meets) continue;
    if (level == 0) {
      // The point of this sample's tube box closest to the centre: in the box when the leaf is
      // one sample (the two boxes meet), in the tube in any case.
      witness.resize(centre.size());
      for (std::size_t j = 0; j < n; ++j) {
        const auto e = static_cast<Eigen::Index>(j);
        witness(e) = std::clamp(centre(e), node[2 * n + j] - radius_, node[2 * n + j] + radius_);
      }
      return true;
    }
    const std::size_t first = 2 * index;
    if (first + 1 < tube_->levels_[level - 1].size) stack[top++] = {level - 1, first + 1};
    stack[top++] = {level - 1, first};
  }
  return false;
}

}  // namespace pera::control
