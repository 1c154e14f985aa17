// The controller's real-time contract: latched faults with a safe torque, late ticks, the
// bounded-cost x_c step for stiff gains and long gaps, and no allocation in update().
//
// This file replaces the global operator new/delete with counting ones, so it is an executable
// of its own (controller_fault_tests): the counter sees every allocation of the process.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>

#include "paper_setup.hpp"
#include "pera/control/passivity_controller.hpp"
#include "pera/model/paper_model.hpp"
#include "pera/planning/cartesian_circle_trajectory.hpp"
#include "pera/planning/circle_trajectory.hpp"
#include "pera/planning/constant_trajectory.hpp"
#include "pera/planning/waypoint_trajectory.hpp"
#include "pera/urdf/urdf_robot_model.hpp"

namespace {
std::atomic<long> g_allocations{0};

// Out of line: inlined into a caller that also inlined operator new, free() would trip GCC's
// -Wmismatched-new-delete (a false positive for a replaced operator new that calls malloc).
[[gnu::noinline]] void* counted_malloc(std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
[[gnu::noinline]] void release(void* p) noexcept { std::free(p); }
}  // namespace

void* operator new(std::size_t size) {
  if (void* p = counted_malloc(size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return counted_malloc(size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return counted_malloc(size);
}
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }

namespace pera::control {

using namespace pera::model;  // the robot models
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using testing::paper_gains;
using testing::pera_limits;
using testing::vec3;

// The paper's model with a gravity torque that overflows for q1 > 1: the law's command then
// comes out infinite although every input is finite.
class OverflowingModel final : public RobotModel {
 public:
  int dof() const override { return 3; }
  std::string name() const override { return "overflowing"; }
  Matrix mass_matrix(const Vector& q) const override { return paper_.mass_matrix(q); }
  AutoDiffMatrix mass_matrix_autodiff(const AutoDiffVector& q) const override {
    return paper_.mass_matrix_autodiff(q);
  }
  double potential_energy(const Vector& q) const override { return paper_.potential_energy(q); }
  Vector potential_gradient(const Vector& q) const override {
    return paper_.potential_gradient(q) * (q(0) > 1.0 ? 1e308 : 1.0);
  }
  AutoDiffVector potential_gradient_autodiff(const AutoDiffVector& q) const override {
    return paper_.potential_gradient_autodiff(q);
  }
  double potential_derivative_bound(std::span<const int> joints) const override {
    return paper_.potential_derivative_bound(joints);
  }

 private:
  PaperModel paper_;
};

// The paper's model whose mass matrix is negated (not positive definite) for q1 > 1, and whose
// gravity throws for q1 < -1: both model failures.
class FailingModel final : public RobotModel {
 public:
  int dof() const override { return 3; }
  std::string name() const override { return "failing"; }
  Matrix mass_matrix(const Vector& q) const override {
    return paper_.mass_matrix(q) * (q(0) > 1.0 ? -1.0 : 1.0);
  }
  AutoDiffMatrix mass_matrix_autodiff(const AutoDiffVector& q) const override {
    AutoDiffMatrix m = paper_.mass_matrix_autodiff(q);
    if (q(0).value() > 1.0) m = -m;
    return m;
  }
  double potential_energy(const Vector& q) const override { return paper_.potential_energy(q); }
  Vector potential_gradient(const Vector& q) const override {
    if (q(0) < -1.0) throw std::runtime_error("model failure");
    return paper_.potential_gradient(q);
  }
  AutoDiffVector potential_gradient_autodiff(const AutoDiffVector& q) const override {
    return paper_.potential_gradient_autodiff(q);
  }
  double potential_derivative_bound(std::span<const int> joints) const override {
    return paper_.potential_derivative_bound(joints);
  }

 private:
  PaperModel paper_;
};

Vector clamped(const Vector& u, const Vector& limit) { return u.cwiseMax(-limit).cwiseMin(limit); }

// Two good ticks, then `bad` (which must fault with `kind`), then a good tick (the fault stays),
// then reset (it goes). Checks on the way: finite torque within the limits, x_c unchanged from
// the last good tick, and the documented safe torque, gravity compensation at the latest finite
// q of the right size (`safe_q`), clamped.
template <typename Bad>
void expect_latched_fault(const std::shared_ptr<const RobotModel>& model,
                          const std::shared_ptr<const planning::Trajectory>& trajectory, Bad bad,
                          ControlStatus kind, const Vector& safe_q) {
  const Vector limits = pera_limits();
  PassivityController c(model, trajectory, paper_gains(), limits, vec3(0.01, -0.02, 0.03));
  const Vector q0 = vec3(0.05, 0.1, 1.0), q1 = vec3(0.06, 0.08, 1.02);
  const Vector first = c.update(0.0, q0).command;
  ASSERT_FALSE(is_fault(c.update(0.001, q1).status));
  const Vector x_c = c.internal_state();

  const ControlOutput& out = bad(c);
  EXPECT_EQ(out.status, kind) << to_string(out.status);
  EXPECT_EQ(c.fault(), kind);
  EXPECT_TRUE(out.torque.allFinite());
  EXPECT_TRUE(out.command.allFinite());
  for (int i = 0; i < 3; ++i) EXPECT_LE(std::abs(out.torque(i)), limits(i));
  EXPECT_EQ(out.torque, clamped(model->potential_gradient(safe_q), limits));
  EXPECT_EQ(c.internal_state(), x_c);

  // Latched: a good tick afterwards still reports the fault and does not move x_c; the safe
  // torque follows the new q.
  const Vector q3 = vec3(0.07, 0.09, 1.01);
  const ControlOutput& later = c.update(0.003, q3);
  EXPECT_EQ(later.status, kind);
  EXPECT_EQ(later.torque, clamped(model->potential_gradient(q3), limits));
  EXPECT_EQ(c.internal_state(), x_c);

  c.reset();
  EXPECT_EQ(c.fault(), ControlStatus::kOk);
  const ControlOutput& again = c.update(0.0, q0);
  EXPECT_EQ(again.status, ControlStatus::kOk);
  EXPECT_EQ(again.command, first);
}

std::shared_ptr<const RobotModel> paper_model() { return std::make_shared<PaperModel>(); }
std::shared_ptr<const planning::Trajectory> circle() {
  return std::make_shared<planning::CircleTrajectory>(0.2, 10.0, 0.48);
}
const Vector kQ1 = vec3(0.06, 0.08, 1.02);  // the last good tick's q in expect_latched_fault

TEST(ControllerFaults, NanInTheMeasurement) {
  expect_latched_fault(
      paper_model(), circle(),
      [](PassivityController& c) -> const ControlOutput& {
        return c.update(0.002, vec3(0.06, kNaN, 1.0));
      },
      ControlStatus::kFaultNonFiniteInput, kQ1);
}

TEST(ControllerFaults, InfinityInTheMeasurement) {
  expect_latched_fault(
      paper_model(), circle(),
      [](PassivityController& c) -> const ControlOutput& {
        return c.update(0.002, vec3(-kInf, 0.0, 1.0));
      },
      ControlStatus::kFaultNonFiniteInput, kQ1);
}

TEST(ControllerFaults, MeasurementOfTheWrongSize) {
  for (int size : {0, 2, 4}) {
    expect_latched_fault(
        paper_model(), circle(),
        [size](PassivityController& c) -> const ControlOutput& {
          return c.update(0.002, Vector::Constant(size, 0.1));
        },
        ControlStatus::kFaultWrongSize, kQ1);
  }
}

TEST(ControllerFaults, NonFiniteTime) {
  for (double t : {kNaN, kInf, -kInf}) {
    const Vector q = vec3(0.2, 0.1, 0.9);
    // The time is bad, the measurement fine: the safe torque compensates gravity at this q.
    expect_latched_fault(
        paper_model(), circle(),
        [t, q](PassivityController& c) -> const ControlOutput& { return c.update(t, q); },
        ControlStatus::kFaultNonFiniteTime, q);
  }
}

TEST(ControllerFaults, TimeGoingBack) {
  const Vector q = vec3(0.2, 0.1, 0.9);
  expect_latched_fault(
      paper_model(), circle(),
      [q](PassivityController& c) -> const ControlOutput& { return c.update(0.0005, q); },
      ControlStatus::kFaultTimeReversed, q);
}

TEST(ControllerFaults, OverflowingCommand) {
  // The safe torque at this q would overflow too: it falls back to zero torque.
  auto model = std::make_shared<OverflowingModel>();
  const Vector q = vec3(1.5, 0.1, 0.9);
  ASSERT_FALSE(model->potential_gradient(q).allFinite());
  PassivityController c(model, circle(), paper_gains(), pera_limits(), Vector::Zero(3));
  c.update(0.0, vec3(0.05, 0.1, 1.0));
  const Vector x_c = c.internal_state();
  const ControlOutput& out = c.update(0.001, q);
  EXPECT_EQ(out.status, ControlStatus::kFaultNonFiniteCommand);
  EXPECT_EQ(out.torque, Vector::Zero(3));
  EXPECT_EQ(c.internal_state(), x_c);
  // Back at a q where gravity is finite, the safe torque compensates it, the fault stays.
  const Vector q_back = vec3(0.05, 0.1, 1.0);
  EXPECT_EQ(c.update(0.002, q_back).status, ControlStatus::kFaultNonFiniteCommand);
  EXPECT_EQ(c.update(0.003, q_back).torque,
            clamped(model->potential_gradient(q_back), pera_limits()));
  c.reset();
  EXPECT_EQ(c.update(0.0, q_back).status, ControlStatus::kOk);
}

TEST(ControllerFaults, MassMatrixNotPositiveDefinite) {
  // The feedforward factorizes M(q_d): a q_d where M is not positive definite is a model fault,
  // reported without an exception (the throwing Cholesky is not on the control path).
  auto bad_hold = std::make_shared<planning::ConstantTrajectory>(vec3(1.5, 0.0, 1.0));
  auto model = std::make_shared<FailingModel>();
  const Vector x_c0 = vec3(0.01, -0.02, 0.03);
  PassivityController c(model, bad_hold, paper_gains(), pera_limits(), x_c0);
  const Vector q = vec3(1.4, 0.0, 1.0);
  const ControlOutput& out = c.update(0.0, q);
  EXPECT_EQ(out.status, ControlStatus::kFaultModel);
  EXPECT_EQ(out.torque, clamped(model->potential_gradient(q), pera_limits()));
  EXPECT_EQ(c.internal_state(), x_c0);
  EXPECT_EQ(c.update(0.001, q).status, ControlStatus::kFaultModel);
  EXPECT_EQ(c.internal_state(), x_c0);
}

TEST(ControllerFaults, ThrowingModelIsAFaultNotATermination) {
  auto model = std::make_shared<FailingModel>();
  PassivityController c(model, circle(), paper_gains(), pera_limits(), Vector::Zero(3));
  c.update(0.0, vec3(0.05, 0.1, 1.0));
  const Vector x_c = c.internal_state();
  const ControlOutput& out = c.update(0.001, vec3(-1.5, 0.1, 1.0));
  EXPECT_EQ(out.status, ControlStatus::kFaultModel);
  // Its gravity throws there too: zero torque.
  EXPECT_EQ(out.torque, Vector::Zero(3));
  EXPECT_EQ(c.internal_state(), x_c);
}

TEST(ControllerFaults, FaultBeforeAnyFiniteMeasurementGivesZeroTorque) {
  PassivityController c(paper_model(), circle(), paper_gains(), pera_limits(), Vector::Zero(3));
  const ControlOutput& out = c.update(0.0, vec3(kNaN, 0.0, 0.0));
  EXPECT_EQ(out.status, ControlStatus::kFaultNonFiniteInput);
  EXPECT_EQ(out.torque, Vector::Zero(3));
  EXPECT_EQ(out.command, Vector::Zero(3));
}

TEST(ControllerStatus, NamesAreStable) {
  EXPECT_STREQ(to_string(ControlStatus::kOk), "ok");
  EXPECT_STREQ(to_string(ControlStatus::kClamped), "clamped");
  EXPECT_STREQ(to_string(ControlStatus::kLate), "late");
  EXPECT_STREQ(to_string(ControlStatus::kFaultNonFiniteInput), "non_finite_input");
  EXPECT_STREQ(to_string(ControlStatus::kFaultWrongSize), "wrong_size");
  EXPECT_STREQ(to_string(ControlStatus::kFaultNonFiniteTime), "non_finite_time");
  EXPECT_STREQ(to_string(ControlStatus::kFaultTimeReversed), "time_reversed");
  EXPECT_STREQ(to_string(ControlStatus::kFaultNonFiniteState), "non_finite_state");
  EXPECT_STREQ(to_string(ControlStatus::kFaultNonFiniteCommand), "non_finite_command");
  EXPECT_STREQ(to_string(ControlStatus::kFaultModel), "model_failure");
  EXPECT_FALSE(is_fault(ControlStatus::kLate));
  EXPECT_TRUE(is_fault(ControlStatus::kFaultModel));
}

TEST(ControllerStatus, ClampedIsReported) {
  auto hold = std::make_shared<planning::ConstantTrajectory>(vec3(0.0, 0.0, 0.0));
  PassivityGains g = paper_gains();
  g.alpha = vec3(100, 1.0, 1.0);  // joint 1's feedback alone exceeds its 18.77 N m
  PassivityController c(paper_model(), hold, g, pera_limits(), Vector::Zero(3));
  EXPECT_EQ(c.update(0.0, vec3(0.5, 0.0, 0.0)).status, ControlStatus::kClamped);
  c.reset();  // (x_c moved enough over 1 ms that joint 1 would stay clamped)
  EXPECT_EQ(c.update(0.0, vec3(0.0, 0.0, 0.0)).status, ControlStatus::kOk);
}

TEST(ControllerStatus, LateTicksAgainstTheNominalPeriod) {
  PassivityOptions options;
  options.nominal_period = 1e-3;
  PassivityController c(paper_model(), circle(), paper_gains(), pera_limits(), Vector::Zero(3),
                        options);
  const Vector q = vec3(0.0, 0.0, 1.4);
  EXPECT_EQ(c.update(0.0, q).status, ControlStatus::kOk);       // a first tick has no gap
  EXPECT_EQ(c.update(0.0014, q).status, ControlStatus::kOk);    // 1.4 periods: jitter
  EXPECT_EQ(c.update(0.0030, q).status, ControlStatus::kLate);  // 1.6 periods
  EXPECT_EQ(c.update(0.0040, q).status, ControlStatus::kOk);    // not latched
  EXPECT_EQ(c.update(1.0, q).status, ControlStatus::kLate);

  // Without a nominal period nothing is ever late.
  PassivityController plain(paper_model(), circle(), paper_gains(), pera_limits(), Vector::Zero(3));
  plain.update(0.0, q);
  EXPECT_EQ(plain.update(100.0, q).status, ControlStatus::kOk);

  options.nominal_period = 0.0;
  EXPECT_THROW(PassivityController(paper_model(), circle(), paper_gains(), pera_limits(),
                                   Vector::Zero(3), options),
               std::invalid_argument);
}

// x* of phi(e + x) + k x = 0 by plain bisection: an independent reference for the stiff path.
double equilibrium_by_bisection(double alpha, double beta, double k, double e) {
  double lo = -std::abs(e) - 1.0, hi = std::abs(e) + 1.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (alpha * std::tanh(beta * (e + mid)) + k * mid < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// R_c = 1e6 makes the x_c dynamics a million times stiffer (rate up to 4.4e8 /s): after a 100 s
// gap x_c must sit at the equilibrium of its held-error ODE, reached monotonically, at a cost
// that does not depend on the gap (the old RK4 rule would have taken 2e11 substeps).
TEST(ControllerStiffStep, HugeGainAndLongGapLandOnTheEquilibrium) {
  auto hold = std::make_shared<planning::ConstantTrajectory>(vec3(0.0, 0.0, 1.0));
  PassivityGains g = paper_gains();
  g.r_c = vec3(1e6, 1e6, 1e6);
  const double inf = std::numeric_limits<double>::infinity();
  const Vector x0 = vec3(0.01, -0.02, 0.03);
  const Vector q = vec3(0.05, -0.04, 1.2);
  for (double gap : {1e-3, 100.0, 1e300}) {
    PassivityController c(paper_model(), hold, g, vec3(inf, inf, inf), x0);
    c.update(0.0, q);
    EXPECT_EQ(c.update(gap, q).status, ControlStatus::kOk);
    const Vector e = q - vec3(0.0, 0.0, 1.0);
    for (int i = 0; i < 3; ++i) {
      const double x_star = equilibrium_by_bisection(g.alpha(i), g.beta(i), g.k_c(i), e(i));
      const double x = c.internal_state()(i);
      EXPECT_TRUE(std::isfinite(x));
      // Between the old x and x* (no overshoot), up to round-off of x*: measured overshoot past
      // the bisection's x* at most 7e-18 (one ulp of x* = 0.05).
      const double towards = x_star > x0(i) ? 1.0 : -1.0;
      EXPECT_LE((x - x_star) * towards, 1e-15) << "joint " << i << " gap " << gap;
      EXPECT_GE((x - x0(i)) * towards, 0.0) << "joint " << i << " gap " << gap;
      // Even 1 ms is 100 time constants of the slowest mode (R_c K_c >= 1e5 /s). Measured
      // |x - x*| <= 2.8e-17 (x* is 0.04-0.2): the round-off of the two solvers; 1e-15 is 36x that.
      EXPECT_NEAR(x, x_star, 1e-15) << "joint " << i << " gap " << gap;
    }
  }
}

// A gap of +inf (t from -1.5e308 to 1.5e308 overflows) and gains near 1e300 (their products
// overflow) still give a finite x_c and a finite torque within the limits, and no undefined
// behaviour (the sanitizer build runs this too).
TEST(ControllerStiffStep, InfiniteGapAndAbsurdGains) {
  auto hold = std::make_shared<planning::ConstantTrajectory>(vec3(0.0, 0.0, 1.0));
  const Vector q = vec3(0.05, -0.04, 1.2);
  {
    PassivityController c(paper_model(), hold, paper_gains(), pera_limits(), Vector::Zero(3));
    c.update(-1.5e308, q);
    EXPECT_EQ(c.update(1.5e308, q).status, ControlStatus::kOk);
    const Vector e = q - vec3(0.0, 0.0, 1.0);
    const PassivityGains g = paper_gains();
    for (int i = 0; i < 3; ++i) {
      // Infinite time: exactly the equilibrium, up to the solvers' round-off.
      EXPECT_NEAR(c.internal_state()(i),
                  equilibrium_by_bisection(g.alpha(i), g.beta(i), g.k_c(i), e(i)), 1e-14);
    }
  }
  PassivityGains g;
  g.alpha = Vector::Constant(3, 1e300);
  g.beta = Vector::Constant(3, 1e300);
  g.k_c = Vector::Constant(3, 1e300);
  g.r_c = Vector::Constant(3, 1e300);
  PassivityController c(paper_model(), hold, g, pera_limits(), Vector::Zero(3));
  for (double t : {0.0, 1e-3, 2e-3, 100.0}) {
    const ControlOutput& out = c.update(t, q);
    EXPECT_FALSE(is_fault(out.status)) << to_string(out.status);
    EXPECT_TRUE(c.internal_state().allFinite());
    EXPECT_TRUE(out.torque.allFinite());
    for (int i = 0; i < 3; ++i) EXPECT_LE(std::abs(out.torque(i)), pera_limits()(i));
  }
}

// A late tick with the paper's gains (1 s gap: joint 1 would need 883 RK4 substeps) takes the
// stiff path. It stays between x and x* and close to an accurate solution of the held-error
// ODE: 10^6 explicit midpoint steps (global error ~1e-10). Two errors: a small one, and one of
// (1, -2.5, 5) rad, whose tanh saturates for most of the gap (the hard case for the implicit
// steps).
TEST(ControllerStiffStep, LateTickWithThePaperGainsStaysAccurate) {
  auto hold = std::make_shared<planning::ConstantTrajectory>(vec3(0.0, 0.0, 1.0));
  const PassivityGains g = paper_gains();
  // Measured |x_c - reference| / |x*|, worst over the gaps and joints: small error 1.2e-6 (joint 2
  // at 0.2 s, still on the RK4 path: 6 substeps; the stiff path <= 5e-8); saturated error
  // 1.4e-4 (joint 2 at 10 s). Tolerances: 8x and 7x those.
  struct Case {
    Vector q;
    double tolerance;
  };
  for (const Case& run : {Case{vec3(0.02, -0.05, 1.1), 1e-5}, Case{vec3(1.0, -2.5, 6.0), 1e-3}}) {
    const Vector& q = run.q;
    for (double gap : {0.2, 1.0, 10.0}) {
      PassivityController c(paper_model(), hold, g, pera_limits(), Vector::Zero(3));
      c.update(0.0, q);
      c.update(gap, q);
      const Vector e = q - vec3(0.0, 0.0, 1.0);
      for (int i = 0; i < 3; ++i) {
        double x = 0.0;
        const int steps = 1000000;
        const double h = gap / steps;
        auto f = [&](double xc) {
          return -g.r_c(i) * (g.alpha(i) * std::tanh(g.beta(i) * (e(i) + xc)) + g.k_c(i) * xc);
        };
        for (int s = 0; s < steps; ++s) x += h * f(x + 0.5 * h * f(x));
        const double x_star = equilibrium_by_bisection(g.alpha(i), g.beta(i), g.k_c(i), e(i));
        const double got = c.internal_state()(i);
        // Between x0 = 0 and x*, up to round-off of x* (measured overshoot past the bisection's x*:
        // 7e-18, one ulp).
        const double towards = x_star > 0.0 ? 1.0 : -1.0;
        EXPECT_GE(got * towards, 0.0) << "joint " << i << " gap " << gap;
        EXPECT_LE((got - x_star) * towards, 1e-15) << "joint " << i << " gap " << gap;
        EXPECT_NEAR(got, x, run.tolerance * std::abs(x_star)) << "joint " << i << " gap " << gap;
      }
    }
  }
}

// update() never allocates: 2e5 ticks of the paper set-up at 1 kHz, with a late tick, a stiff
// 100 s gap, a fault and its latched ticks, a reset, and more ticks.
TEST(ControllerRealTime, UpdateNeverAllocates) {
  {
    const long before = g_allocations.load();
    auto probe = std::make_unique<int>(1);  // the counter does see allocations
    EXPECT_EQ(g_allocations.load(), before + 1);
  }
  auto traj = std::make_shared<planning::CircleTrajectory>(0.2, 10.0, 0.48);
  PassivityOptions options;
  options.nominal_period = 1e-3;
  PassivityController c(paper_model(), traj, paper_gains(), pera_limits(), Vector::Zero(3),
                        options);
  const Vector offset = vec3(0.01, -0.005, 0.02);
  long late = 0, faults = 0;
  const long before = g_allocations.load();
  for (long k = 0; k < 200000; ++k) {
    double t = static_cast<double>(k) * 1e-3;
    if (k >= 50000) t += 1.0;     // one late tick at k = 50000
    if (k >= 100000) t += 100.0;  // one stiff gap at k = 100000
    Vector q = traj->sample(t).q + offset;
    if (k == 150000) q(1) = kNaN;
    if (k == 160000) c.reset();
    const ControlOutput& out = c.update(t, q);
    late += out.status == ControlStatus::kLate ? 1 : 0;
    faults += is_fault(out.status) ? 1 : 0;
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_EQ(late, 2);
  EXPECT_EQ(faults, 10000);
}

// The same on a rigid chain, whose u_ff comes from recursive Newton-Euler
// (RigidChainModel::fast_inverse_dynamics) instead of the AutoDiff path: 2e4 ticks of the URDF
// PERA chain at 1 kHz, none allocating.
TEST(ControllerRealTime, UpdateOnARigidChainNeverAllocates) {
  const auto chain = urdf::make_urdf_robot_model(
      urdf::RobotDescription::load(std::string(PERA_SOURCE_DIR) + "/assets/pera/pera.urdf"));
  auto traj = std::make_shared<planning::CircleTrajectory>(0.2, 10.0, 0.48);
  PassivityController c(chain, traj, paper_gains(), pera_limits(), Vector::Zero(3));
  const Vector offset = vec3(0.01, -0.005, 0.02);
  long ok = 0;
  const long before = g_allocations.load();
  for (long k = 0; k < 20000; ++k) {
    const double t = static_cast<double>(k) * 1e-3;
    const Vector q = traj->sample(t).q + offset;
    ok += c.update(t, q).status == ControlStatus::kOk ? 1 : 0;
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_EQ(ok, 20000);
}

// The splines (waypoints, csv, cartesian_circle, cartesian_waypoints) are built before the run
// and sampled in the loop: sample() and the controller's update on them never allocate.
TEST(ControllerRealTime, SplineTrajectoriesNeverAllocate) {
  const auto waypoints = planning::make_waypoint_trajectory(
      {0.0, 1.0, 2.5, 4.0},
      {vec3(0, 0, 0.5), vec3(0.3, 0.2, 1.0), vec3(0, 0.4, 1.3), vec3(0, 0, 0.8)});
  planning::CartesianCircle circle;
  circle.center = Eigen::Vector3d(-0.43634, 0.0, -0.32);
  circle.normal = Eigen::Vector3d(-1, 0, 0);
  circle.radius = 0.2;
  circle.period = 10.0;
  const model::PaperToolKinematics kin(0.32, 0.48);
  const auto cartesian = planning::make_cartesian_circle_trajectory(circle, kin, vec3(0, 0, 1.2));
  for (const std::shared_ptr<const planning::Trajectory>& traj :
       {std::shared_ptr<const planning::Trajectory>(waypoints),
        std::shared_ptr<const planning::Trajectory>(cartesian)}) {
    PassivityOptions options;
    options.nominal_period = 1e-3;
    PassivityController c(paper_model(), traj, paper_gains(), pera_limits(), Vector::Zero(3),
                          options);
    const long before = g_allocations.load();
    double sum = 0.0;
    for (long k = 0; k < 30000; ++k) {
      const double t = static_cast<double>(k) * 1e-3;
      const planning::TrajectorySample d = traj->sample(t);
      sum += d.q_ddot(0);
      c.update(t, d.q + vec3(0.01, -0.005, 0.02));
    }
    EXPECT_EQ(g_allocations.load() - before, 0);
    EXPECT_TRUE(std::isfinite(sum));
  }
}

}  // namespace
}  // namespace pera::control
