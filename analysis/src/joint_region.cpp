#include "pera/analysis/joint_region.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pera::analysis {

JointBox::JointBox(const Vector& lower, const Vector& upper) : lower_(lower), upper_(upper) {
  if (lower.size() == 0 || lower.size() != upper.size()) {
    throw std::invalid_argument("joint box: lower and upper need one entry per joint");
  }
  if (!lower.allFinite() || !upper.allFinite()) {
    throw std::invalid_argument("joint box: bounds must be finite");
  }
  if ((lower.array() > upper.array()).any()) {
    throw std::invalid_argument("joint box: a lower bound is above its upper one");
  }
}

JointBox JointBox::torus(int dof) {
  return JointBox(Vector::Constant(dof, -std::numbers::pi),
                  Vector::Constant(dof, std::numbers::pi));
}

JointBox JointBox::revolute_limits(const Vector& lower, const Vector& upper) {
  if (lower.size() != upper.size()) {
    throw std::invalid_argument("joint box: lower and upper need one entry per joint");
  }
  Vector lo = lower, hi = upper;
  for (Eigen::Index j = 0; j < lo.size(); ++j) {
    if (std::isnan(lo(j)) || std::isnan(hi(j))) {
      throw std::invalid_argument("joint box: a joint limit is NaN");
    }
    // A range of a whole turn or more holds every angle of the joint, up to 2 pi.
    if (!(hi(j) - lo(j) < 2.0 * std::numbers::pi)) {
      lo(j) = -std::numbers::pi;
      hi(j) = std::numbers::pi;
    }
  }
  return JointBox(lo, hi);
}

}  // namespace pera::analysis
