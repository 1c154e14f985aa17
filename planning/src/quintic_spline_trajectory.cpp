#include "pera/planning/quintic_spline_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pera::planning {

namespace {

bool finite(const Vector& v) { return v.allFinite(); }

}  // namespace

QuinticSplineTrajectory::QuinticSplineTrajectory(const SplineKnots& k, AfterLastKnot after)
    : after_(after), times_(k.times) {
  const std::size_t count = k.times.size();
  if (count < 2) throw std::invalid_argument("spline: needs at least 2 knots");
  if (k.q.size() != count || k.q_dot.size() != count || k.q_ddot.size() != count) {
    throw std::invalid_argument("spline: as many positions, velocities and accelerations as times");
  }
  dof_ = static_cast<int>(k.q.front().size());
  if (dof_ < 1 || dof_ > kMaxDof) throw std::invalid_argument("spline: bad number of joints");
  if (k.times.front() != 0.0) throw std::invalid_argument("spline: the first time must be 0");
  for (std::size_t i = 0; i < count; ++i) {
    if (!std::isfinite(k.times[i]) || (i > 0 && !(k.times[i] > k.times[i - 1]))) {
      throw std::invalid_argument("spline: times must be finite and strictly increasing (knot " +
                                  std::to_string(i) + ")");
    }
    if (k.q[i].size() != dof_ || k.q_dot[i].size() != dof_ || k.q_ddot[i].size() != dof_) {
      throw std::invalid_argument("spline: knot " + std::to_string(i) + " has the wrong size");
    }
    if (!finite(k.q[i]) || !finite(k.q_dot[i]) || !finite(k.q_ddot[i])) {
      throw std::invalid_argument("spline: knot " + std::to_string(i) + " is not finite");
    }
  }
  if (after == AfterLastKnot::kHold &&
      (!k.q_dot.back().isZero(0.0) || !k.q_ddot.back().isZero(0.0))) {
    throw std::invalid_argument("spline: holding after the last knot needs it at rest");
  }
  if (after == AfterLastKnot::kRepeat) {
    // Equal up to round-off of the values: the caller closes the loop with the first knot's data.
    auto same = [](const Vector& a, const Vector& b) {
      return (a - b).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + b.cwiseAbs().maxCoeff());
    };
    if (!same(k.q.back(), k.q.front()) || !same(k.q_dot.back(), k.q_dot.front()) ||
        !same(k.q_ddot.back(), k.q_ddot.front())) {
      throw std::invalid_argument("spline: a repeating spline must end where it starts");
    }
  }
  last_q_ = k.q.back();
  coefficients_.resize((count - 1) * static_cast<std::size_t>(dof_) * 6);
  for (std::size_t s = 0; s + 1 < count; ++s) {
    const double h = k.times[s + 1] - k.times[s];
    for (int j = 0; j < dof_; ++j) {
      // The quintic with p, h v, h^2 a given at s = 0 and s = 1 (normalised time).
      const double p0 = k.q[s](j), p1 = k.q[s + 1](j);
      const double v0 = h * k.q_dot[s](j), v1 = h * k.q_dot[s + 1](j);
      const double a0 = h * h * k.q_ddot[s](j), a1 = h * h * k.q_ddot[s + 1](j);
      const double d = p1 - p0;
      double* c =
          &coefficients_[(s * static_cast<std::size_t>(dof_) + static_cast<std::size_t>(j)) * 6];
      c[0] = p0;
      c[1] = v0;
      c[2] = 0.5 * a0;
      c[3] = 10.0 * d - 6.0 * v0 - 4.0 * v1 - 1.5 * a0 + 0.5 * a1;
      c[4] = -15.0 * d + 8.0 * v0 + 7.0 * v1 + 1.5 * a0 - a1;
      c[5] = 6.0 * d - 3.0 * v0 - 3.0 * v1 - 0.5 * a0 + 0.5 * a1;
    }
  }
}

TrajectorySample QuinticSplineTrajectory::sample(double t) const {
  TrajectorySample out{Vector(dof_), Vector(dof_), Vector(dof_)};
  const double end = times_.back();
  if (after_ == AfterLastKnot::kRepeat) {
    t -= end * std::floor(t / end);
  } else if (t >= end) {
    out.q = last_q_;
    out.q_dot.setZero();
    out.q_ddot.setZero();
    return out;
  }
  if (!(t > 0.0)) t = 0.0;  // before the start (and NaN): the first knot's segment
  // The segment whose start is the last knot time <= t.
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  std::size_t s = static_cast<std::size_t>(it - times_.begin());
  s = std::clamp<std::size_t>(s, 1, times_.size() - 1) - 1;
  const double h = times_[s + 1] - times_[s];
  const double x = (t - times_[s]) / h;
  for (int j = 0; j < dof_; ++j) {
    const double* c =
        &coefficients_[(s * static_cast<std::size_t>(dof_) + static_cast<std::size_t>(j)) * 6];
    const double p = c[0] + x * (c[1] + x * (c[2] + x * (c[3] + x * (c[4] + x * c[5]))));
    const double dp =
        c[1] + x * (2.0 * c[2] + x * (3.0 * c[3] + x * (4.0 * c[4] + x * 5.0 * c[5])));
    const double ddp = 2.0 * c[2] + x * (6.0 * c[3] + x * (12.0 * c[4] + x * 20.0 * c[5]));
    out.q(j) = p;
    out.q_dot(j) = dp / h;
    out.q_ddot(j) = ddp / (h * h);
  }
  return out;
}

}  // namespace pera::planning
