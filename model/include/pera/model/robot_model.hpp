// The robot-model interface: what a controller (and a model plant) needs to know about an arm.
//
// A model gives the mass matrix M(q) and the gradient of the potential energy dV/dq(q) of a
// fully actuated chain M(q) q_ddot + C(q, q_dot) q_dot + dV/dq(q) = u. M(q) is also evaluable
// on AutoDiff scalars, so that the derivatives of Psi(q) (and of M itself) are exact; so is
// dV/dq, whose derivatives are the Hessian of V. With a global bound of V's third derivatives,
// that is what a rigorous bound of the gravity torque over a region of joint space needs (the
// torque certificate, docs/torque_certificate.md).
//
// Models are immutable after construction (MuJoCo's mjModel idea): they hold parameters, no
// state, and are safe to share between threads.
#pragma once

#include <span>
#include <string>

#include "pera/model/types.hpp"

namespace pera::model {

/// Whether an inverse-dynamics torque includes the gravity torque dV/dq.
enum class WithGravity : bool { kNo = false, kYes = true };

class RobotModel {
 public:
  virtual ~RobotModel() = default;

  /// Number of joints (1..kMaxDof).
  virtual int dof() const = 0;
  /// A short name for messages and summaries ("paper", "urdf:pera", ...).
  virtual std::string name() const = 0;

  /// Joint-space inertia matrix M(q), symmetric positive definite.
  virtual Matrix mass_matrix(const Vector& q) const = 0;
  /// M(q) with AutoDiff scalars: entry derivatives are dM/dq along the seeds of q. (A name of
  /// its own: an overload of mass_matrix would make calls with Eigen expressions ambiguous.)
  virtual AutoDiffMatrix mass_matrix_autodiff(const AutoDiffVector& q) const = 0;
  /// Potential energy V(q) [J].
  virtual double potential_energy(const Vector& q) const = 0;
  /// Gradient of the potential energy dV/dq(q) [N m]: the gravity torque to compensate.
  virtual Vector potential_gradient(const Vector& q) const = 0;
  /// dV/dq(q) with AutoDiff scalars: the derivatives of entry i along the seeds of q are row i of
  /// the Hessian of V.
  virtual AutoDiffVector potential_gradient_autodiff(const AutoDiffVector& q) const = 0;
  /// A rigorous upper bound, over all of joint space, of the partial derivative of V of order
  /// r = joints.size() >= 1 with respect to the given joints (0-based, repeats allowed, any
  /// order), |d^r V / dq_j1 ... dq_jr (q)| [N m]: what makes a Taylor bound of dV/dq over a box
  /// rigorous (orders 3 and 4 are used). +infinity when the model knows none (the derivatives of a
  /// general V need not be bounded).
  virtual double potential_derivative_bound(std::span<const int> joints) const = 0;

  /// A rigorous enclosure of the gravity torque over a box of joint space, for models that are
  /// rigid chains: `value` = dV/dq(centre) and, for every joint i and every q with
  /// |q_j - centre_j| <= half_width_j, |dV/dq_i(q) - value_i| <= spread_i. O(n) for all the
  /// joints at once; first order in the box's size (the Taylor bounds of the torque certificate
  /// are tighter in small boxes, this one in large ones). Returns false when the model provides
  /// none (the default: outputs untouched) or the result is not finite (outputs unspecified:
  /// not to be used). Never allocates or throws.
  virtual bool potential_gradient_enclosure(const Vector& centre, const Vector& half_width,
                                            Vector& value, Vector& spread) const noexcept {
    (void)centre, (void)half_width, (void)value, (void)spread;
    return false;
  }

  /// Fast inverse dynamics of the model's own M: `torque` = M(q) a + C(q, v) v (+ dV/dq(q) with
  /// WithGravity::kYes), without AutoDiff derivatives of M: recursive Newton-Euler in O(n) on a
  /// rigid chain, a closed form for the paper's model. Returns false, `torque` untouched, when
  /// the model provides none (the default): callers then use derivatives of M (the
  /// port-Hamiltonian feedforward of control/port_hamiltonian.hpp, model/robot_dynamics.hpp).
  /// An override must give this model's torque: Newton-Euler only where M is a rigid chain's
  /// (the paper's M is not one). Called from the control path: an override must not allocate or
  /// throw, and returns NaN rather than failing for non-finite input.
  virtual bool fast_inverse_dynamics(const Vector& q, const Vector& v, const Vector& a,
                                     WithGravity gravity, Vector& torque) const noexcept {
    (void)q, (void)v, (void)a, (void)gravity, (void)torque;
    return false;
  }

  /// M(q) and the bias C(q, v) v + dV/dq(q) together, for models that can form both from one
  /// evaluation of their kinematics without AutoDiff (the paper's model in closed form; a rigid
  /// chain by one kinematics pass shared by its composite-rigid-body M and Newton-Euler): what
  /// each stage of an integrator step needs (model/equations_of_motion.hpp). Returns false,
  /// outputs untouched, when the model has none (the default): callers then take C v from
  /// AutoDiff derivatives of M (model/robot_dynamics.hpp). Must not allocate or throw.
  virtual bool fast_mass_matrix_and_bias(const Vector& q, const Vector& v, Matrix& mass_matrix,
                                         Vector& bias) const noexcept {
    (void)q, (void)v, (void)mass_matrix, (void)bias;
    return false;
  }
};

/// Implements mass_matrix, mass_matrix_autodiff, potential_gradient and
/// potential_gradient_autodiff of RobotModel from two templates
/// `template <class S> MatrixX<S> Derived::mass_matrix_impl(const VectorX<S>&) const` and
/// `template <class S> VectorX<S> Derived::potential_gradient_impl(const VectorX<S>&) const`, so a
/// model writes its mass matrix and its gravity torque once, over a scalar type (as Pinocchio
/// does).
template <typename Derived>
class RobotModelBase : public RobotModel {
 public:
  Matrix mass_matrix(const Vector& q) const final { return derived().mass_matrix_impl(q); }
  AutoDiffMatrix mass_matrix_autodiff(const AutoDiffVector& q) const final {
    return derived().mass_matrix_impl(q);
  }
  Vector potential_gradient(const Vector& q) const final {
    return derived().potential_gradient_impl(q);
  }
  AutoDiffVector potential_gradient_autodiff(const AutoDiffVector& q) const final {
    return derived().potential_gradient_impl(q);
  }

 private:
  const Derived& derived() const { return static_cast<const Derived&>(*this); }
};

}  // namespace pera::model
