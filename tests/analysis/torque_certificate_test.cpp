// The torque certificate of the saturated law against independent computations: the paper's
// gravity torque maximized in closed form, a URDF chain's by a dense grid refined by a local
// search, the feedforward from Christoffel inverse dynamics at the ticks, the tube at radius 0
// as a plain maximum over the ticks. And that it fails when it must: alpha raised past the
// limit is flagged, and the tube radius found is the largest that certifies.
#include "pera/analysis/torque_certificate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "../control/coupled_test_model.hpp"
#include "../control/paper_setup.hpp"
#include "pera/analysis/gravity_torque_bound.hpp"
#include "pera/analysis/trajectory_tube.hpp"
#include "pera/model/paper_model.hpp"
#include "pera/model/robot_dynamics.hpp"
#include "pera/planning/circle_trajectory.hpp"
#include "pera/urdf/robot_description.hpp"
#include "pera/urdf/urdf_robot_model.hpp"

namespace pera::analysis {
namespace {

using control::testing::paper_gains;
using control::testing::pera_limits;
using control::testing::vec3;

const std::string kRepo = PERA_SOURCE_DIR;
constexpr double kTolerance = 1e-6;  // what the certificate promises: upper - sup <= 1e-6 N m

// The paper's constants: V = -k1 cos q1 + k2 (cos q2 sin q1 sin q3 - cos q1 cos q3).
struct PaperConstants {
  double k1, k2;
  explicit PaperConstants(const model::PaperModelParameters& p)
      : k1((p.m1 / 3 + p.m2) * p.g * p.L1), k2(p.m2 * p.g * p.L2 / 3) {}
};

// sup over the torus of |dV/dq_i| in closed form, derived here by hand:
//   dV/dq1 = k1 s1 + k2 (c2 c1 s3 + s1 c3): |.| <= k1 |s1| + k2 sqrt(c2^2 c1^2 + s1^2) <= k1 + k2
//            (Cauchy-Schwarz on (c2 c1, s1).(s3, c3)), reached at q = (pi/2, any, 0);
//   dV/dq2 = -k2 s1 s2 s3: at most k2, reached at q = (pi/2, pi/2, pi/2);
//   dV/dq3 = k2 (c2 s1 c3 + c1 s3): |.| <= k2 sqrt(c2^2 s1^2 + c1^2) <= k2, reached at
//            q = (0, any, pi/2).
Vector closed_form_maximum(const PaperConstants& k) { return vec3(k.k1 + k.k2, k.k2, k.k2); }

TEST(GravityTorqueBound, PapersModelEqualsTheClosedFormMaximum) {
  const model::PaperModel model;
  const Vector expected = closed_form_maximum(PaperConstants(model.parameters()));
  for (int i = 0; i < 3; ++i) {
    const GravityTorqueBound b = gravity_torque_bound(model, i, JointBox::torus(3));
    EXPECT_TRUE(b.converged);
    // Rigorous: never below the true maximum (1e-12: round-off of the closed form).
    EXPECT_GE(b.upper, expected(i) - 1e-12) << "joint " << i;
    // Tight: within the tolerance above it; the best point is a real value, so not above it.
    EXPECT_LE(b.upper - expected(i), kTolerance) << "joint " << i;
    EXPECT_LE(b.best, expected(i) + 1e-12) << "joint " << i;
    EXPECT_NEAR(std::abs(model.potential_gradient(b.best_q)(i)), b.best, 1e-15);
  }
}

// The same with other parameters, so that the agreement is no coincidence of Table 1 (joints 1
// and 2: joint 3's maxima lie on curves and take longest, its case is above).
TEST(GravityTorqueBound, PapersModelWithOtherParametersEqualsTheClosedForm) {
  model::PaperModelParameters p;
  p.g = 9.0;
  p.L1 = 0.25;
  p.L2 = 0.6;
  p.m1 = 1.5;
  p.m2 = 2.0;
  const model::PaperModel model(p);
  const Vector expected = closed_form_maximum(PaperConstants(p));
  for (int i = 0; i < 2; ++i) {
    const GravityTorqueBound b = gravity_torque_bound(model, i, JointBox::torus(3));
    EXPECT_GE(b.upper, expected(i) - 1e-12) << "joint " << i;
    EXPECT_LE(b.upper - expected(i), kTolerance) << "joint " << i;
  }
}

// An independent maximization over a box: a grid, then from its best points a projected
// coordinate search with halving steps down to 1e-10 rad (a local maximum of a smooth function
// to ~1e-12 N m: the gradient is O(1) and the curvature O(10) N m).
double dense_search_maximum(const model::RobotModel& m, int joint, const Vector& lower,
                            const Vector& upper, int points_per_joint) {
  const int n = m.dof();
  auto value = [&](const Vector& q) { return std::abs(m.potential_gradient(q)(joint)); };
  std::vector<std::pair<double, Vector>> grid;
  Vector index = Vector::Zero(n);
  const Vector step = (upper - lower) / (points_per_joint - 1);
  while (true) {
    const Vector q = lower + step.cwiseProduct(index);
    grid.emplace_back(value(q), q);
    int j = 0;
    while (j < n && ++index(j) >= points_per_joint) index(j++) = 0;
    if (j == n) break;
  }
  std::partial_sort(grid.begin(), grid.begin() + 40, grid.end(),
                    [](const auto& a, const auto& b) { return a.first > b.first; });
  double best = 0.0;
  for (int s = 0; s < 40; ++s) {
    Vector q = grid[static_cast<std::size_t>(s)].second;
    double v = grid[static_cast<std::size_t>(s)].first;
    for (double h = step.maxCoeff(); h > 1e-10; h *= 0.5) {
      for (bool improved = true; improved;) {
        improved = false;
        for (int j = 0; j < n; ++j)
          for (double sign : {1.0, -1.0}) {
            Vector trial = q;
            trial(j) = std::clamp(trial(j) + sign * h, lower(j), upper(j));
            const double tv = value(trial);
            if (tv > v) {
              v = tv;
              q = trial;
              improved = true;
            }
          }
      }
    }
    best = std::max(best, v);
  }
  return best;
}

// The PERA URDF over its joint-limit box (the elbow's +-2.8 rad is not a whole turn). The search
// maximizes the paper's closed-form dV/dq, which the URDF's chain reproduces to 1e-12 N m
// (urdf_robot_model_test): an implementation independent of the chain's kinematics. The
// certificate must be above the search's maximum (1e-9: the search's maximum is a real value,
// and the two models agree to 1e-12) and within its tolerance plus the search's own accuracy
// (~1e-12 at a local maximum, 1e-8 allowed) of it.
TEST(GravityTorqueBound, UrdfChainAgreesWithADenseSearch) {
  const auto pera =
      urdf::make_urdf_robot_model(urdf::RobotDescription::load(kRepo + "/assets/pera/pera.urdf"));
  const model::PaperModel paper;
  const auto& limits = pera->parameters().limits;
  const JointBox box = JointBox::revolute_limits(limits.lower, limits.upper);
  EXPECT_EQ(box.upper()(2), 2.8);
  EXPECT_EQ(box.upper()(0), std::numbers::pi);
  for (int i = 0; i < 3; ++i) {
    const GravityTorqueBound b = gravity_torque_bound(*pera, i, box);
    const double search = dense_search_maximum(paper, i, box.lower(), box.upper(), 41);
    EXPECT_GE(b.upper, search - 1e-9) << "joint " << i;
    EXPECT_LE(b.upper - search, kTolerance + 1e-8) << "joint " << i;
  }
}

// A chain with offsets and rotated frames (2 joints), whose bound comes from the triangle
// inequality: against a dense search on its own gravity torque (the search method is the
// independent part; that torque is checked against finite differences in model_tests).
TEST(GravityTorqueBound, GeneralChainAgreesWithADenseSearch) {
  const auto chain = urdf::make_urdf_robot_model(
      urdf::RobotDescription::load(kRepo + "/tests/data/urdf/lumped.urdf"));
  const auto& limits = chain->parameters().limits;
  const JointBox box = JointBox::revolute_limits(limits.lower, limits.upper);
  for (int i = 0; i < chain->dof(); ++i) {
    const GravityTorqueBound b = gravity_torque_bound(*chain, i, box);
    const double search = dense_search_maximum(*chain, i, box.lower(), box.upper(), 201);
    EXPECT_GE(b.upper, search - 1e-12) << "joint " << i;
    EXPECT_LE(b.upper - search, kTolerance + 1e-8) << "joint " << i;
  }
}

TEST(GravityTorqueBound, RefusesAModelWithoutDerivativeBounds) {
  const control::testing::CoupledTestModel model(3);
  EXPECT_THROW(gravity_torque_bound(model, 0, JointBox::torus(3)), std::invalid_argument);
  const model::PaperModel paper;
  EXPECT_THROW(gravity_torque_bound(paper, 3, JointBox::torus(3)), std::invalid_argument);
}

// The paper's simulation set-up over one period of the circle (the feedforward is periodic).
struct PaperRun {
  std::shared_ptr<const model::PaperModel> model = std::make_shared<model::PaperModel>();
  planning::CircleTrajectory trajectory{0.2, 10.0, 0.48};
  double h = 1e-3;
  long periods = 10000;

  TorqueCertificateSettings settings(const Vector& alpha, bool bounds) const {
    TorqueCertificateSettings s;
    s.alpha = alpha;
    s.torque_limit = pera_limits();
    s.control_period = h;
    s.periods = periods;
    s.bounds = bounds;
    return s;
  }
  // Independent: M(q_d) q_d_ddot + C(q_d, q_d_dot) q_d_dot (Christoffel symbols) at each tick.
  Vector feedforward_maximum() const {
    Vector largest = Vector::Zero(3);
    for (long k = 0; k <= periods; ++k) {
      const planning::TrajectorySample d = trajectory.sample(static_cast<double>(k) * h);
      const Vector u =
          model->mass_matrix(d.q) * d.q_ddot + model::coriolis_forces(*model, d.q, d.q_dot);
      largest = largest.cwiseMax(u.cwiseAbs());
    }
    return largest;
  }
};

TEST(TorqueCertificate, TermsAgreeWithIndependentComputations) {
  const PaperRun run;
  const TorqueCertificate c = certify_torque_limits(*run.model, run.trajectory, JointBox::torus(3),
                                                    run.settings(paper_gains().alpha, true));
  const Vector ff = run.feedforward_maximum();
  const Vector gravity = closed_form_maximum(PaperConstants(run.model->parameters()));
  ASSERT_EQ(c.joints.size(), 3u);
  EXPECT_EQ(c.ticks, 10001);
  for (int i = 0; i < 3; ++i) {
    const JointTorqueCertificate& j = c.joints[static_cast<std::size_t>(i)];
    // The pH feedforward equals the Christoffel one to 1e-9 (port_hamiltonian_test).
    EXPECT_NEAR(j.feedforward, ff(i), 1e-9) << "joint " << i;
    ASSERT_TRUE(j.global_bound.has_value());
    const double expected = gravity(i) + paper_gains().alpha(i) + ff(i);
    EXPECT_GE(*j.global_bound, expected - 1e-9) << "joint " << i;
    EXPECT_LE(*j.global_bound - expected, kTolerance + 1e-9) << "joint " << i;
    EXPECT_EQ(j.global_certified, expected <= pera_limits()(i)) << "joint " << i;
  }
  // The finding docs/torque_certificate.md reports: with the paper's simulation gains the
  // shoulder yaw's global bound (k2 + 1.7 + 0.072 = 3.341 N m) is above its 3.32 N m motor.
  EXPECT_TRUE(c.joints[0].global_certified);
  EXPECT_FALSE(c.joints[1].global_certified);
  EXPECT_TRUE(c.joints[2].global_certified);
  EXPECT_EQ(c.joints[0].tube_radius, std::numbers::pi);
  EXPECT_LT(c.joints[1].tube_radius, std::numbers::pi);
  EXPECT_EQ(c.tube_radius, c.joints[1].tube_radius);
  for (const JointTorqueCertificate& j : c.joints) {
    ASSERT_TRUE(j.tube_bound.has_value());
    EXPECT_LE(*j.tube_bound, j.limit) << "every joint is certified at the certificate's radius";
  }
}

// A joint's global bound is its closed-form sup + alpha_i + max |u_ff,i|: alpha_i a hair (1e-5
// N m, ten times the tolerance) below limit - sup - max |u_ff,i| is certified, a hair above is
// flagged. The shoulder pitch is then still certified in a tube (on the circle q1 = 0, where its
// gravity torque is small), with a radius below pi; the elbow in none, since the circle itself
// passes through the elbow's largest gravity torque k2 (q1 = 0, q3 = pi/2: forearm horizontal).
TEST(TorqueCertificate, FlagsAlphaRaisedPastTheLimit) {
  const PaperRun run;
  const Vector sup = closed_form_maximum(PaperConstants(run.model->parameters()));
  const Vector ff = run.feedforward_maximum();
  for (int joint : {0, 2}) {
    const double critical = pera_limits()(joint) - sup(joint) - ff(joint);
    for (double margin : {-1e-5, 1e-5}) {
      Vector alpha = paper_gains().alpha;
      alpha(joint) = critical + margin;
      const TorqueCertificate c = certify_torque_limits(
          *run.model, run.trajectory, JointBox::torus(3), run.settings(alpha, false));
      const JointTorqueCertificate& j = c.joints[static_cast<std::size_t>(joint)];
      EXPECT_EQ(j.global_certified, margin < 0) << "joint " << joint << ", margin " << margin;
      if (margin < 0) {
        EXPECT_EQ(j.tube_radius, std::numbers::pi);
      } else if (joint == 0) {
        EXPECT_TRUE(j.tube_certified);
        EXPECT_GT(j.tube_radius, 0.0);
        EXPECT_LT(j.tube_radius, std::numbers::pi);
      } else {
        EXPECT_FALSE(j.tube_certified);
        EXPECT_EQ(j.tube_radius, 0.0);
        EXPECT_FALSE(c.tube_certified);
      }
    }
  }
  // Far past it: alpha alone above the limit.
  Vector alpha = paper_gains().alpha;
  alpha(1) = 3.5;
  const TorqueCertificate c = certify_torque_limits(*run.model, run.trajectory, JointBox::torus(3),
                                                    run.settings(alpha, false));
  EXPECT_FALSE(c.joints[1].global_certified);
  EXPECT_FALSE(c.joints[1].tube_certified);
  EXPECT_EQ(c.tube_radius, 0.0);
}

// The tube's bound grows with the radius (the tube does), the radius found certifies, and
// 2e-4 rad more (twice the resolution) does not: a point of that tube is above the threshold.
TEST(TorqueCertificate, TubeRadiusIsMonotoneAndCertifiedAtTheRadiusFound) {
  const PaperRun run;
  const TorqueCertificate c = certify_torque_limits(*run.model, run.trajectory, JointBox::torus(3),
                                                    run.settings(paper_gains().alpha, false));
  const JointTorqueCertificate& yaw = c.joints[1];
  const double threshold = yaw.limit - yaw.alpha - yaw.feedforward;
  const TrajectoryTube tube(run.trajectory, run.h, run.periods);
  double previous_best = 0.0;
  for (double radius : {0.0, 0.3, 0.6, 0.9, 1.2, yaw.tube_radius}) {
    const GravityTorqueBound b = gravity_torque_bound(*run.model, 1, tube.region(radius));
    // sup(radius) >= sup(smaller radius) >= the best point found there.
    EXPECT_GE(b.upper, previous_best) << "radius " << radius;
    previous_best = b.best;
  }
  EXPECT_LE(gravity_torque_bound(*run.model, 1, tube.region(yaw.tube_radius)).upper, threshold);
  EXPECT_EQ(
      decide_gravity_torque_bound(*run.model, 1, tube.region(yaw.tube_radius + 2e-4), threshold),
      BoundDecision::kAbove);
}

// The shoulder yaw's tube radius in closed form. dV/dq2 = -k2 sin q1 sin q2 sin q3 and on the
// circle q1 = 0, so in the tube |sin q1| <= sin(delta) (delta <= pi/2). The tick at t = 2.5 s has
// q_d = (0, A, pi/2), A = asin(0.2 / 0.48), and no tick has |q_d2| > A: over the tube
// |sin q2 sin q3| reaches sin(min(A + delta, pi/2)) there. So the sup over the tube is
// k2 sin(delta) sin(min(A + delta, pi/2)), increasing in delta, and the radius solves
// sup = limit - alpha_2 - max |u_ff,2|: found here by bisection on that formula, to 1e-12. The
// certificate's radius is below it (certified from below) by at most its resolution, 1e-4 rad.
TEST(TorqueCertificate, TubeRadiusEqualsTheClosedForm) {
  const PaperRun run;
  const double k2 = PaperConstants(run.model->parameters()).k2;
  const double a = std::asin(0.2 / 0.48);
  for (double alpha2 : {1.7, 2.0}) {
    Vector alpha = paper_gains().alpha;
    alpha(1) = alpha2;
    const TorqueCertificate c = certify_torque_limits(
        *run.model, run.trajectory, JointBox::torus(3), run.settings(alpha, false));
    const double threshold = pera_limits()(1) - alpha2 - run.feedforward_maximum()(1);
    auto sup = [&](double d) {
      return k2 * std::sin(d) * std::sin(std::min(a + d, std::numbers::pi / 2));
    };
    double lo = 0.0, hi = std::numbers::pi / 2;
    ASSERT_GT(sup(hi), threshold);
    while (hi - lo > 1e-12) ((sup(0.5 * (lo + hi)) <= threshold) ? lo : hi) = 0.5 * (lo + hi);
    EXPECT_LE(c.joints[1].tube_radius, lo + 1e-12) << "alpha_2 = " << alpha2;
    EXPECT_GE(c.joints[1].tube_radius, lo - 1e-4) << "alpha_2 = " << alpha2;
  }
}

// At radius 0 the tube is the ticks' configurations: its sup is a plain maximum over them. At a
// radius > 0 no configuration of the tube (random ticks, random offsets within the radius) may
// exceed the bound.
TEST(TrajectoryTube, BoundsAgreeWithTheTicks) {
  const PaperRun run;
  const TrajectoryTube tube(run.trajectory, run.h, run.periods);
  EXPECT_EQ(tube.ticks(), 10001u);
  std::mt19937 rng(9);
  std::uniform_int_distribution<long> tick(0, run.periods);
  std::uniform_real_distribution<double> offset(-0.3, 0.3);
  for (int i = 0; i < 3; ++i) {
    double direct = 0.0;
    for (long k = 0; k <= run.periods; ++k) {
      const Vector q = run.trajectory.sample(static_cast<double>(k) * run.h).q;
      direct = std::max(direct, std::abs(run.model->potential_gradient(q)(i)));
    }
    const GravityTorqueBound at_zero = gravity_torque_bound(*run.model, i, tube.region(0.0));
    EXPECT_GE(at_zero.upper, direct - 1e-12) << "joint " << i;
    EXPECT_LE(at_zero.upper - direct, kTolerance) << "joint " << i;

    const GravityTorqueBound wide = gravity_torque_bound(*run.model, i, tube.region(0.3));
    for (int s = 0; s < 20000; ++s) {
      const Vector q = run.trajectory.sample(static_cast<double>(tick(rng)) * run.h).q +
                       vec3(offset(rng), offset(rng), offset(rng));
      ASSERT_LE(std::abs(run.model->potential_gradient(q)(i)), wide.upper) << q.transpose();
    }
  }
}

// A box meets the tube exactly when it meets one tick's box; the witness is in both. The same
// whatever the leaves: one tick each, or a thousand ticks each.
TEST(TrajectoryTube, MeetsBoxesNearTheTicksOnly) {
  const PaperRun run;
  const TrajectoryTube exact(run.trajectory, run.h, run.periods, 1 << 20, 1);
  EXPECT_EQ(exact.leaves(), 10001u);
  const TrajectoryTube coarse_tube(run.trajectory, run.h, run.periods, 10);
  EXPECT_EQ(coarse_tube.leaves(), 10u);
  EXPECT_EQ(coarse_tube.ticks_per_leaf(), 1001u);
  std::vector<Vector> ticks;
  for (long k = 0; k <= run.periods; ++k) {
    ticks.push_back(run.trajectory.sample(static_cast<double>(k) * run.h).q);
  }
  const double radius = 0.05;
  const Vector r = Vector::Constant(3, 0.02);
  const TrajectoryTube::Region region = exact.region(radius);
  const TrajectoryTube::Region coarse = coarse_tube.region(radius);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u1(-0.1, 0.1), u2(-0.6, 0.6), u3(0.9, 2.3);
  int met = 0;
  for (int s = 0; s < 2000; ++s) {
    const Vector c = vec3(u1(rng), u2(rng), u3(rng));
    double distance = 1e9;  // from the centre to the nearest tick, in the max norm
    bool expected = false;  // by brute force over the ticks
    for (const Vector& q : ticks) {
      expected = expected || ((c - q).cwiseAbs().array() <= radius + r.array()).all();
    }
    Vector witness;
    const bool meets = region.meets(c, r, witness);
    EXPECT_EQ(meets, expected) << c.transpose();
    if (!meets) continue;
    ++met;
    EXPECT_LE((witness - c).cwiseAbs().maxCoeff(), r(0) + 1e-15);
    for (const Vector& q : ticks)
      distance = std::min(distance, (witness - q).cwiseAbs().maxCoeff());
    EXPECT_LE(distance, radius + 1e-15);
    Vector coarse_witness;
    EXPECT_TRUE(coarse.meets(c, r, coarse_witness));
  }
  for (int s = 0; s < 2000; ++s) {  // and where the exact tree says no, the coarse one too
    const Vector c = vec3(u1(rng), u2(rng), u3(rng));
    Vector w1, w2;
    EXPECT_EQ(region.meets(c, r, w1), coarse.meets(c, r, w2));
  }
  EXPECT_GT(met, 100);  // the samples do reach the tube (and miss it: expected is false often)
  EXPECT_LT(met, 1900);
}

// A stop flag already set: the certificate returns at once, marked interrupted, with no figures
// (a certificate of a cut-short search would be made-up numbers). The full one takes about a
// second here (docs/torque_certificate.md): 0.2 s is far below it and far above the few
// microseconds a stopped one takes, so a certificate that ignored the flag fails it.
TEST(TorqueCertificate, AStopFlagAlreadySetReturnsInterruptedAtOnce) {
  const PaperRun run;
  const std::atomic<bool> stop{true};
  for (const bool bounds : {false, true}) {
    TorqueCertificateSettings s = run.settings(paper_gains().alpha, bounds);
    s.stop = &stop;
    const auto start = std::chrono::steady_clock::now();
    const TorqueCertificate c =
        certify_torque_limits(*run.model, run.trajectory, JointBox::torus(3), s);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_TRUE(c.interrupted);
    EXPECT_TRUE(c.joints.empty());
    EXPECT_FALSE(c.tube_certified);
    EXPECT_LT(seconds, 0.2);
  }
  // A flag that stays clear changes nothing: the same radius as with no flag.
  const std::atomic<bool> clear{false};
  TorqueCertificateSettings s = run.settings(paper_gains().alpha, false);
  const TorqueCertificate without =
      certify_torque_limits(*run.model, run.trajectory, JointBox::torus(3), s);
  s.stop = &clear;
  const TorqueCertificate with =
      certify_torque_limits(*run.model, run.trajectory, JointBox::torus(3), s);
  EXPECT_FALSE(with.interrupted);
  EXPECT_EQ(with.tube_radius, without.tube_radius);
  EXPECT_EQ(with.tube_certified, without.tube_certified);
}

// The searches read the flag before every split: set, they stop after the first box (the whole
// region's), and say so instead of giving a bound or a decision.
TEST(GravityTorqueBound, AStopFlagEndsTheSearchAfterOneBox) {
  const model::PaperModel model;
  const std::atomic<bool> stop{true};
  GravityTorqueBoundOptions options;
  options.stop = &stop;
  const GravityTorqueBound b = gravity_torque_bound(model, 0, JointBox::torus(3), options);
  EXPECT_TRUE(b.stopped);
  EXPECT_FALSE(b.converged);
  EXPECT_EQ(b.boxes, 1);
  // A threshold between the best point and the first box's bound, so that the search needs
  // more than one box: 1 N m (the sup is k1 + k2, several N m).
  EXPECT_EQ(decide_gravity_torque_bound(model, 0, JointBox::torus(3), 1.0, 5'000'000, &stop),
            BoundDecision::kStopped);
}

}  // namespace
}  // namespace pera::analysis
