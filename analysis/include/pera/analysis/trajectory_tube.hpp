// The tube of radius delta around a desired trajectory, as a sampled controller sees it: the
// configurations q with |q_j - q_d,j(t_k)| <= delta for every joint j at some control tick t_k.
// A run whose measured error stays within delta at every tick only ever evaluates the law at
// configurations of the tube, so a torque bound over the tube holds for that run.
//
// Held as a bounding-volume hierarchy over the ticks in time order: a binary tree whose leaves
// are the bounding boxes of runs of consecutive ticks, so that whether a box meets the tube costs
// a walk of the tree rather than a pass over every tick. A leaf keeps its box only; where a
// query reaches it, its ticks' q_d are sampled again from the trajectory, so the tube is exact
// whatever the number of ticks, and its memory is bounded by the number of leaves (a run's
// memory must not grow with its duration).
#pragma once

#include <cstddef>
#include <vector>

#include "pera/analysis/joint_region.hpp"
#include "pera/planning/trajectory.hpp"

namespace pera::analysis {

class TrajectoryTube {
 public:
  /// The tube of q_d at the ticks t_k = k control_period, k = 0..periods (a run's ticks), with
  /// at most max_leaves leaves (of at least ticks_per_leaf ticks each). The trajectory must
  /// outlive the tube. Throws std::invalid_argument for a non-positive period, periods < 0, no
  /// leaves or ticks per leaf, or a non-finite q_d.
  TrajectoryTube(const planning::Trajectory& trajectory, double control_period, long periods,
                 std::size_t max_leaves = 8192, std::size_t ticks_per_leaf = 16);

  int dof() const { return n_; }
  /// Number of ticks, of leaves, and of ticks in a leaf (the last may have fewer).
  std::size_t ticks() const { return ticks_; }
  std::size_t leaves() const { return levels_.front().size; }
  std::size_t ticks_per_leaf() const { return per_leaf_; }

  /// The tube of the given radius [rad] (>= 0) as a region; it refers to this tube, which must
  /// outlive it.
  class Region final : public JointRegion {
   public:
    Region(const TrajectoryTube& tube, double radius) : tube_(&tube), radius_(radius) {}
    int dof() const override { return tube_->n_; }
    void bounding_box(Vector& lower, Vector& upper) const override;
    /// Exact: true when the box meets the tube box of some tick; the witness is the point of that
    /// tick's box nearest the centre, in the box.
    bool meets(const Vector& centre, const Vector& half_width, Vector& witness) const override;
    double radius() const { return radius_; }

   private:
    const TrajectoryTube* tube_;
    double radius_;
  };
  /// Throws std::invalid_argument for a negative or non-finite radius.
  Region region(double radius) const;

 private:
  // A level of the tree: per node its bounding box, as 2 n doubles (lower, upper) in one flat
  // array.
  struct Level {
    std::size_t size = 0;
    std::vector<double> data;
  };
  const double* node(std::size_t level, std::size_t index) const {
    return levels_[level].data.data() + index * 2 * static_cast<std::size_t>(n_);
  }
  Vector q_d(std::size_t tick) const;

  const planning::Trajectory* trajectory_;
  double control_period_;
  int n_ = 0;
  std::size_t ticks_ = 0;
  std::size_t per_leaf_ = 1;
  /// levels_[0] the leaves, levels_.back() the root; node i of level l covers nodes 2i, 2i+1 of
  /// level l - 1.
  std::vector<Level> levels_;
};

}  // namespace pera::analysis
