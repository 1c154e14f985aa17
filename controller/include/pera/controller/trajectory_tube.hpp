// The tube of radius delta around a desired trajectory, as a sampled controller sees it: the
// configurations q with |q_j - q_d,j(t_k)| <= delta for every joint j at some control tick t_k.
// A run whose measured error stays within delta at every tick only ever evaluates the law at
// configurations of the tube, so a torque bound over the tube holds for that run.
//
// Held as a bounding-volume hierarchy over the ticks in time order (a binary tree whose nodes
// are the bounding boxes of runs of consecutive samples), so that whether a box meets the tube
// costs a walk of the tree rather than a pass over every tick. Up to max_leaves samples each tick
// is a leaf of its own and the tube is exact; beyond that consecutive ticks share a leaf whose
// box covers them, which only enlarges the tube (the bound stays an upper bound).
#pragma once

#include <cstddef>
#include <vector>

#include "pera/controller/joint_region.hpp"
#include "pera/controller/trajectory.hpp"

namespace pera::control {

class TrajectoryTube {
 public:
  /// The tube of q_d at the ticks t_k = k control_period, k = 0..periods (a run's ticks).
  /// Throws std::invalid_argument for a non-positive period, periods < 0, max_leaves < 1 or a
  /// non-finite q_d.
  TrajectoryTube(const Trajectory& trajectory, double control_period, long periods,
                 std::size_t max_leaves = std::size_t{1} << 20);

  int dof() const { return n_; }
  /// Number of samples the tube was built from, and how many leaves hold them.
  std::size_t samples() const { return samples_; }
  std::size_t leaves() const { return leaves_; }
  /// Whether every leaf is one sample (the tube is exact, not enlarged).
  bool exact() const { return leaves_ == samples_; }

  /// The tube of the given radius [rad] (>= 0) as a region; it refers to this tube, which must
  /// outlive it.
  class Region final : public JointRegion {
   public:
    Region(const TrajectoryTube& tube, double radius) : tube_(&tube), radius_(radius) {}
    int dof() const override { return tube_->n_; }
    void bounding_box(Vector& lower, Vector& upper) const override;
    bool meets(const Vector& centre, const Vector& half_width, Vector& witness) const override;
    double radius() const { return radius_; }

   private:
    const TrajectoryTube* tube_;
    double radius_;
  };
  /// Throws std::invalid_argument for a negative or non-finite radius.
  Region region(double radius) const;

 private:
  // A level of the tree: per node its bounding box and one sample below it (the first: a point
  // on the trajectory), as 3 n doubles (lower, upper, sample) in one flat array (compact: the
  // tree is built afresh for each certificate, and fresh memory costs page faults).
  struct Level {
    std::size_t size = 0;
    std::vector<double> data;
  };
  const double* node(std::size_t level, std::size_t index) const {
    return levels_[level].data.data() + index * 3 * static_cast<std::size_t>(n_);
  }
  int n_ = 0;
  std::size_t samples_ = 0;
  std::size_t leaves_ = 0;
  /// levels_[0] the leaves, levels_.back() the root; node i of level l covers nodes 2i, 2i+1 of
  /// level l - 1.
  std::vector<Level> levels_;
};

}  // namespace pera::control
