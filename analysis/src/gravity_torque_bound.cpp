#include "pera/analysis/gravity_torque_bound.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <queue>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace pera::analysis {

namespace {

struct Box {
  double upper;  ///< bound of |f_i| over the box
  Vector centre, half_width;
  int split = -1;  ///< the joint to split along; -1: the bound is exact (nothing to split)
};

struct LowerBound {
  bool operator()(const Box& a, const Box& b) const { return a.upper < b.upper; }
};

// Narrower than this a box is not split further: its half-width is at double round-off of the
// angles (|q| <= a few pi).
constexpr double kSmallestHalfWidth = 1e-13;
// The rounding allowance of every bound, relative to its terms (the header says why).
constexpr double kRoundingAllowance = 1e-12;
// Step of the forward differences of the Hessian that give V's third derivatives at a centre;
// their error is bounded from the fourth derivatives (s / 2 K4) and from round-off, which this
// step balances (each about 1e-5 K4 at most; their effect on a bound is that times r^2).
constexpr double kDifferenceStep = 1e-5;

// max over the box |d_j| <= r_j of g.d + 1/2 d^T S d, bounded from above: with S's eigenvalues
// lambda_e and eigenvectors v_e, for any mu > max(lambda_e), mu >= 0,
//   g.d + 1/2 d^T S d = [g.d - 1/2 d^T (mu I - S) d] + 1/2 mu |d|^2
//                    <= 1/2 sum_e (v_e.g)^2 / (mu - lambda_e) + 1/2 mu sum_j r_j^2
// (the bracket's unconstrained maximum, plus the box's largest |d|^2). Tight for a concave S
// near its maximum, which is where the search needs it. Any such mu gives a bound; the best
// minimizes the right-hand side phi(mu), which is convex: its root of phi' is found by Newton's
// method kept inside a bracket (phi' is increasing and concave).
double concave_quadratic_bound(const Vector& lambda, const Vector& weight, double radius2) {
  const Eigen::Index n = lambda.size();
  const double top = lambda.maxCoeff();
  const double w_sum = weight.sum();
  auto value = [&](double mu) {
    double v = 0.0;
    for (Eigen::Index e = 0; e < n; ++e) v += weight(e) / (mu - lambda(e));
    return 0.5 * v + 0.5 * std::max(mu, 0.0) * radius2;
  };
  if (w_sum <= 0.0) return 0.5 * std::max(top, 0.0) * radius2;  // g = 0: the curvature alone
  // phi'(mu) = -1/2 sum w_e / (mu - lambda_e)^2 + 1/2 r^2 (the right derivative at mu = 0),
  // and phi''.
  auto slope = [&](double mu, double& curvature) {
    double v = 0.0, c = 0.0;
    for (Eigen::Index e = 0; e < n; ++e) {
      const double inv = 1.0 / (mu - lambda(e));
      v += weight(e) * inv * inv;
      c += weight(e) * inv * inv * inv;
    }
    curvature = c;
    return -0.5 * v + 0.5 * (mu >= 0.0 ? radius2 : 0.0);
  };
  double curvature = 0.0;
  // S negative definite and phi rising from mu = 0 on: phi decreases up to 0, so 0 is best.
  if (top < 0.0 && slope(0.0, curvature) >= 0.0) return value(0.0);
  if (!(radius2 > 0.0)) return std::numeric_limits<double>::infinity();
  double lo = std::max(top, 0.0);
  // At mu - top >= sqrt(sum w) / r the slope is >= 0: the minimum is below.
  double hi = lo + std::sqrt(w_sum / radius2);
  double mu = hi;
  for (int it = 0; it < 50; ++it) {
    const double g = slope(mu, curvature);
    (g < 0.0 ? lo : hi) = mu;
    if (hi - lo <= 1e-9 * hi) break;
    const double newton = mu - g / curvature;
    mu = (newton > lo && newton < hi) ? newton : 0.5 * (lo + hi);
    if (std::abs(g) <= 1e-12 * radius2) break;
  }
  return value(mu > std::max(top, 0.0) ? mu : hi);
}

bool stop_requested(const std::atomic<bool>* stop) {
  return stop != nullptr && stop->load(std::memory_order_relaxed);
}

class Search {
 public:
  Search(const model::RobotModel& model, int joint, const JointRegion& region,
         std::atomic<long>* progress)
      : model_(model), joint_(joint), region_(region), n_(model.dof()), progress_(progress) {
    if (joint < 0 || joint >= n_) {
      throw std::invalid_argument("gravity torque bound: joint " + std::to_string(joint) +
                                  " out of range for a model of " + std::to_string(n_) + " joints");
    }
    if (region.dof() != n_) {
      throw std::invalid_argument("gravity torque bound: the region has " +
                                  std::to_string(region.dof()) + " joints, the model " +
                                  std::to_string(n_));
    }
    auto bound = [&](std::initializer_list<int> joints) {
      const double b =
          model.potential_derivative_bound(std::span<const int>(joints.begin(), joints.size()));
      if (!std::isfinite(b) || b < 0.0) {
        throw std::invalid_argument("gravity torque bound: the model '" + model.name() +
                                    "' gives no finite bound of the derivatives of V");
      }
      return b;
    };
    k3_.resize(n_, n_);
    k4_.assign(static_cast<std::size_t>(n_ * n_ * n_), 0.0);
    for (int j = 0; j < n_; ++j)
      for (int k = 0; k < n_; ++k) {
        k3_(j, k) = bound({joint, j, k});
        for (int l = 0; l < n_; ++l) k4_[index(j, k, l)] = bound({joint, j, k, l});
      }
  }

  /// Bounds the box and updates the best point; false when the box misses the region. The
  /// second-order bound is only worked out when the first-order one is above `level` (the
  /// level below which the caller drops a box anyway).
  bool evaluate(const Vector& centre, const Vector& half_width, double level, Box& box) {
    ++boxes_;
    if (progress_ != nullptr) progress_->fetch_add(1, std::memory_order_relaxed);
    if (!region_.meets(centre, half_width, witness_)) return false;
    // The model's enclosure over the whole box, where it has one (a rigid chain's: O(n), a
    // twentieth of the Taylor bounds' cost, and tighter than them in large boxes). A box it
    // proves at or below `level` is dropped by the caller whatever the Taylor bounds say, and
    // no point of it can raise the best value (each is at most the enclosure): its Taylor
    // bounds are not worked out. Not before a first point is known (the search reports one).
    double enclosure = std::numeric_limits<double>::infinity();
    if (model_.potential_gradient_enclosure(centre, half_width, enclosure_value_,
                                            enclosure_spread_)) {
      enclosure = (std::abs(enclosure_value_(joint_)) + enclosure_spread_(joint_)) *
                  (1.0 + kRoundingAllowance);
      if (enclosure <= level && best_q_.size() > 0) {
        box.upper = enclosure;
        box.split = -1;
        box.centre = centre;
        box.half_width = half_width;
        return true;
      }
    }
    const AutoDiffVector g = model_.potential_gradient_autodiff(seed_autodiff(centre));
    const double f = g(joint_).value();
    const Vector h = hessian_row(g);
    // The point value: at the centre when it is in the region, else at the region's witness.
    const double value =
        (witness_ == centre) ? std::abs(f) : std::abs(model_.potential_gradient(witness_)(joint_));
    if (value > best_ || best_q_.size() == 0) {
      best_ = value;
      best_q_ = witness_;
    }
    // First order: |f(c + d)| <= |f(c)| + sum |h_j| r_j + 1/2 sum K3_jk r_j r_k.
    double linear = 0.0, remainder = 0.0, best_excess = 0.0;
    box.split = -1;
    for (int j = 0; j < n_; ++j) {
      const double kr = k3_.row(j).dot(half_width);
      linear += std::abs(h(j)) * half_width(j);
      remainder += 0.5 * half_width(j) * kr;
      // Joint j's share of the excess over |f(c)|, to split along the largest.
      const double excess = half_width(j) * (std::abs(h(j)) + kr);
      if (excess > best_excess && half_width(j) > kSmallestHalfWidth) {
        best_excess = excess;
        box.split = j;
      }
    }
    double upper = std::abs(f) + linear + remainder;
    // The second-order bound is at least |f(c)| + its cubic remainder: worked out only when that
    // can improve on the first-order one, and when it matters (above the caller's level).
    if (upper > level && std::abs(f) + cubic_remainder(half_width) < upper) {
      upper = std::min(upper, second_order_bound(centre, half_width, f, h));
    }
    box.upper = std::min(upper * (1.0 + kRoundingAllowance), enclosure);
    box.centre = centre;
    box.half_width = half_width;
    return true;
  }

  /// The two halves of a box along its split joint.
  void halves(const Box& box, Vector& centre_low, Vector& centre_high, Vector& half) const {
    const int j = box.split;
    half = box.half_width;
    half(j) *= 0.5;
    centre_low = box.centre;
    centre_high = box.centre;
    centre_low(j) -= half(j);
    centre_high(j) += half(j);
  }

  bool start(double level, Box& box) {
    Vector lower, upper;
    region_.bounding_box(lower, upper);
    return evaluate(Vector((lower + upper) / 2), Vector((upper - lower) / 2), level, box);
  }

  double best() const { return best_; }
  const Vector& best_q() const { return best_q_; }
  long boxes() const { return boxes_; }

 private:
  std::size_t index(int j, int k, int l) const {
    return static_cast<std::size_t>((j * n_ + k) * n_ + l);
  }

  double cubic_remainder(const Vector& r) const {
    double cubic = 0.0;
    for (int j = 0; j < n_; ++j)
      for (int k = 0; k < n_; ++k)
        for (int l = 0; l < n_; ++l) cubic += k4_[index(j, k, l)] * r(j) * r(k) * r(l) / 6.0;
    return cubic;
  }

  Vector hessian_row(const AutoDiffVector& g) const {
    const auto& der = g(joint_).derivatives();  // empty when dV/dq_i is a constant
    Vector h = Vector::Zero(n_);
    if (der.size() > 0) h = der.head(n_);
    return h;
  }

  // Second order: f(c + d) = f(c) + h.d + 1/2 d^T T d + R4, |R4| <= 1/6 sum K4_jkl r_j r_k r_l,
  // T the third derivatives of V at c (row i), from forward differences D of the exact Hessian
  // with |D - T| <= E. Each sign of f is bounded with the smaller of the box-linear bound of the
  // quadratic and concave_quadratic_bound.
  double second_order_bound(const Vector& centre, const Vector& r, double f, const Vector& h) {
    Matrix d(n_, n_), e(n_, n_);
    const double s = kDifferenceStep;
    for (int k = 0; k < n_; ++k) {
      Vector step = Vector::Zero(n_);
      step(k) = s;
      const Vector hp =
          hessian_row(model_.potential_gradient_autodiff(seed_autodiff(Vector(centre + step))));
      for (int j = 0; j < n_; ++j) {
        d(j, k) = (hp(j) - h(j)) / s;
        // Truncation (Taylor to the fourth derivative) and round-off of the two Hessians (1e-13
        // relative: a thousand ulps of these few-dozen-flop evaluations).
        e(j, k) =
            0.5 * s * k4_[index(j, k, k)] + 1e-13 * (1.0 + std::abs(hp(j)) + std::abs(h(j))) / s;
      }
    }
    const Matrix t = 0.5 * (d + d.transpose());
    const Matrix err = 0.5 * (e + e.transpose());
    double linear = 0.0, quadratic = 0.0, error = 0.0;
    for (int j = 0; j < n_; ++j) {
      linear += std::abs(h(j)) * r(j);
      for (int k = 0; k < n_; ++k) {
        quadratic += 0.5 * std::abs(t(j, k)) * r(j) * r(k);
        error += 0.5 * err(j, k) * r(j) * r(k);
      }
    }
    const double cubic = cubic_remainder(r);
    const double box_linear = linear + quadratic;
    // Heap-sized: GCC's -Wmaybe-uninitialized misreads the solver on bounded-size matrices.
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig{Eigen::MatrixXd(t)};
    const Vector lambda = eig.eigenvalues();
    const Vector weight =
        (eig.eigenvectors().transpose() * Eigen::VectorXd(h)).array().square().matrix();
    const double radius2 = r.squaredNorm();
    const double up = std::min(box_linear, concave_quadratic_bound(lambda, weight, radius2));
    const double down =
        std::min(box_linear, concave_quadratic_bound(Vector(-lambda), weight, radius2));
    return std::max(f + up, -f + down) + error + cubic;
  }

  const model::RobotModel& model_;
  int joint_;
  const JointRegion& region_;
  int n_;
  std::atomic<long>* progress_;
  Matrix k3_;               ///< K_ijk for this joint i
  std::vector<double> k4_;  ///< K_ijkl
  Vector witness_;
  Vector enclosure_value_, enclosure_spread_;
  double best_ = 0.0;
  Vector best_q_;
  long boxes_ = 0;
};

}  // namespace

GravityTorqueBound gravity_torque_bound(const model::RobotModel& model, int joint,
                                        const JointRegion& region,
                                        const GravityTorqueBoundOptions& options) {
  Search search(model, joint, region, options.progress);
  std::priority_queue<Box, std::vector<Box>, LowerBound> heap;
  Box box;
  if (search.start(0.0, box)) heap.push(box);
  GravityTorqueBound out;
  out.converged = true;
  Vector low, high, half;
  while (!heap.empty()) {
    const Box& top = heap.top();
    // The top bound is the largest left: it bounds the sup over every box not yet pruned.
    if (top.upper - search.best() <= options.tolerance) break;
    // A split evaluates two boxes: never more than max_boxes in all (the budget's promise).
    if (search.boxes() + 2 > options.max_boxes || top.split < 0) {
      out.converged = false;
      break;
    }
    // Before the next two boxes: the gap between two reads is one parent's split.
    if (stop_requested(options.stop)) {
      out.converged = false;
      out.stopped = true;
      break;
    }
    const Box parent = top;
    heap.pop();
    search.halves(parent, low, high, half);
    for (const Vector* centre : {&low, &high}) {
      // A half whose bound is below the best point value cannot hold the sup: pruned.
      if (search.evaluate(*centre, half, search.best(), box) && box.upper > search.best()) {
        heap.push(box);
      }
    }
  }
  out.upper = heap.empty() ? search.best() : std::max(heap.top().upper, search.best());
  out.best = search.best();
  out.best_q = search.best_q();
  out.boxes = search.boxes();
  return out;
}

namespace {

BoundDecision decide(Search& search, std::priority_queue<Box, std::vector<Box>, LowerBound>& heap,
                     double threshold, const GravityTorqueBoundOptions& options) {
  Box box;
  if (search.start(threshold, box) && box.upper > threshold) heap.push(box);
  Vector low, high, half;
  while (true) {
    if (search.best() > threshold) return BoundDecision::kAbove;
    if (heap.empty()) return BoundDecision::kBelow;
    const Box& top = heap.top();
    if (top.upper <= threshold) return BoundDecision::kBelow;
    if (search.boxes() + 2 > options.max_boxes) return BoundDecision::kBudgetReached;
    if (top.split < 0) return BoundDecision::kUndecided;
    if (stop_requested(options.stop)) return BoundDecision::kStopped;
    const Box parent = top;
    heap.pop();
    search.halves(parent, low, high, half);
    for (const Vector* centre : {&low, &high}) {
      // A half whose bound is at or below the threshold is proved: dropped.
      if (search.evaluate(*centre, half, threshold, box) && box.upper > threshold) heap.push(box);
    }
  }
}

}  // namespace

BoundDecision decide_gravity_torque_bound(const model::RobotModel& model, int joint,
                                          const JointRegion& region, double threshold,
                                          const GravityTorqueBoundOptions& options, long* boxes) {
  Search search(model, joint, region, options.progress);
  std::priority_queue<Box, std::vector<Box>, LowerBound> heap;
  const BoundDecision d = decide(search, heap, threshold, options);
  if (boxes != nullptr) *boxes = search.boxes();
  return d;
}

BoundDecision decide_gravity_torque_bound(const model::RobotModel& model, int joint,
                                          const JointRegion& region, double threshold,
                                          long max_boxes, const std::atomic<bool>* stop) {
  GravityTorqueBoundOptions options;
  options.max_boxes = max_boxes;
  options.stop = stop;
  return decide_gravity_torque_bound(model, joint, region, threshold, options);
}

}  // namespace pera::analysis
