// A region of joint space over which a torque is bounded: what the branch and bound of
// gravity_torque_bound.hpp needs to know of it. A region is given by a bounding box (where the
// search starts) and a test of whether a sub-box meets it, with a point of the region as witness
// (where the search evaluates the torque for its lower bound).
//
// Two regions: a box (JointBox, e.g. all of joint space or a URDF's joint-limit box) and the tube
// around a desired trajectory (trajectory_tube.hpp). Not real-time code (the certificate is
// computed before a run).
#pragma once

#include "pera/model/types.hpp"

namespace pera::analysis {

class JointRegion {
 public:
  virtual ~JointRegion() = default;
  virtual int dof() const = 0;
  /// A box containing the region.
  virtual void bounding_box(Vector& lower, Vector& upper) const = 0;
  /// Whether the box centre +- half_width (inside the bounding box) meets the region. If it does,
  /// `witness` is a point of the region, in the box when the region can tell one (a box region
  /// returns the centre; a tube with merged samples a point of the tube near the box).
  virtual bool meets(const Vector& centre, const Vector& half_width, Vector& witness) const = 0;
};

/// An axis-aligned box lower <= q <= upper.
class JointBox final : public JointRegion {
 public:
  /// Throws std::invalid_argument for mis-sized or non-finite bounds, or lower > upper.
  JointBox(const Vector& lower, const Vector& upper);

  /// All of joint space for revolute joints: [-pi, pi] per joint (V is 2 pi-periodic in each
  /// joint angle, so one period covers every configuration).
  static JointBox torus(int dof);
  /// The box lower <= q <= upper of revolute joints, where a joint whose range spans a whole
  /// turn or more (or is infinite: no limit) is given [-pi, pi] instead, by periodicity.
  static JointBox revolute_limits(const Vector& lower, const Vector& upper);

  int dof() const override { return static_cast<int>(lower_.size()); }
  void bounding_box(Vector& lower, Vector& upper) const override {
    lower = lower_;
    upper = upper_;
  }
  bool meets(const Vector& centre, const Vector&, Vector& witness) const override {
    witness = centre;
    return true;
  }
  const Vector& lower() const { return lower_; }
  const Vector& upper() const { return upper_; }

 private:
  Vector lower_, upper_;
};

}  // namespace pera::analysis
