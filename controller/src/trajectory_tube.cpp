#include "pera/controller/trajectory_tube.hpp"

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
  samples_ = static_cast<std::size_t>(periods) + 1;
  const std::size_t per_leaf = (samples_ + max_leaves - 1) / max_leaves;
  std::vector<Node> leaves;
  leaves.reserve((samples_ + per_leaf - 1) / per_leaf);
  for (long k = 0; k <= periods; ++k) {
    // k * h, as the runner's tick times (not a running sum).
    const Vector q = trajectory.sample(static_cast<double>(k) * control_period).q;
    if (q.size() != n_ || !q.allFinite()) {
      throw std::invalid_argument("trajectory tube: q_d is not finite (or mis-sized) at t = " +
                                  std::to_string(static_cast<double>(k) * control_period) + " s");
    }
    if (static_cast<std::size_t>(k) % per_leaf == 0) {
      leaves.push_back({q, q, q});
    } else {
      Node& leaf = leaves.back();
      leaf.lower = leaf.lower.cwiseMin(q);
      leaf.upper = leaf.upper.cwiseMax(q);
    }
  }
  leaves_ = leaves.size();
  levels_.push_back(std::move(leaves));
  while (levels_.back().size() > 1) {
    const std::vector<Node>& below = levels_.back();
    std::vector<Node> level;
    level.reserve((below.size() + 1) / 2);
    for (std::size_t i = 0; i < below.size(); i += 2) {
      Node node = below[i];
      if (i + 1 < below.size()) {
        node.lower = node.lower.cwiseMin(below[i + 1].lower);
        node.upper = node.upper.cwiseMax(below[i + 1].upper);
      }
      level.push_back(std::move(node));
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
  const Node& root = tube_->levels_.back().front();
  lower = root.lower.array() - radius_;
  upper = root.upper.array() + radius_;
}

bool TrajectoryTube::Region::meets(const Vector& centre, const Vector& half_width,
                                   Vector& witness) const {
  const auto& levels = tube_->levels_;
  // Depth-first walk; the tree has at most 64 levels, so a level-sized stack suffices (each level
  // pushes at most one pending sibling).
  std::array<std::pair<std::size_t, std::size_t>, 128> stack;
  std::size_t top = 0;
  stack[top++] = {levels.size() - 1, 0};
  const Vector low = centre - half_width, high = centre + half_width;
  while (top > 0) {
    const auto [level, index] = stack[--top];
    const Node& node = levels[level][index];
    // Does the box meet the node's box grown by the radius?
    if (((node.lower.array() - radius_) > high.array()).any() ||
        ((node.upper.array() + radius_) < low.array()).any()) {
      continue;
    }
    if (level == 0) {
      // The point of this sample's tube box closest to the centre: in the box when the leaf is
      // one sample (the two boxes meet), in the tube in any case.
      witness = centre.array()
                    .max(node.sample.array() - radius_)
                    .min(node.sample.array() + radius_)
                    .matrix();
      return true;
    }
    const std::vector<Node>& below = levels[level - 1];
    const std::size_t first = 2 * index;
    if (first + 1 < below.size()) stack[top++] = {level - 1, first + 1};
    stack[top++] = {level - 1, first};
  }
  return false;
}

}  // namespace pera::control
