// The torque certificate's box budget (budget.certificate_boxes) and its place in a run
// (metrics.certificate), issue 17: the 3-joint certificates unchanged by the default budget, a
// 7-joint chain's certificate within a small budget and still above a dense sampling of its
// gravity torque (rigorous though not tight), the same bytes computed on one thread or two at
// once, and `off` computing none.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "pera/analysis/box_budget.hpp"
#include "pera/analysis/torque_certificate.hpp"
#include "pera/io/certificate_report.hpp"
#include "pera/io/run_output.hpp"
#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_loader.hpp"

namespace pera::tests {
namespace {

const std::string kRepo = PERA_SOURCE_DIR;
const std::string kChain7 = kRepo + "/tests/scenarios/chain7_hold.yaml";
// About two seconds of a 7-joint certificate with its bounds (27 us a box, Release): well short
// of what its exact bounds need (minutes), so the budget is reached.
const scenario::Override kSmallBudget{"budget.certificate_boxes=60000"};

// The shares never add up to more than the total, and what a search leaves goes to the next.
TEST(BoxBudget, SharesWhatIsLeftAndNeverExceedsTheTotal) {
  analysis::BoxBudget b(1000, 1'000'000, 16);
  EXPECT_EQ(b.share(), 250);  // over sqrt(16)
  b.charge(10);               // an easy search
  EXPECT_EQ(b.share(), 247);  // 990 over ceil(sqrt(15))
  b.cancel(11);               // a joint certified globally: no bisection
  EXPECT_EQ(b.share(), 495);  // 990 over sqrt(4)
  analysis::BoxBudget tight(10, 1'000'000, 9);
  EXPECT_EQ(tight.share(), 2);  // a box kept for each of the 8 others
  std::mt19937 rng(3);
  analysis::BoxBudget r(5000, 1'000'000, 133);
  for (int s = 0; s < 133; ++s) {
    const long share = r.share();
    ASSERT_GE(share, 1);
    r.charge(std::uniform_int_distribution<long>(0, share)(rng));
  }
  EXPECT_LE(r.spent(), 5000);
  analysis::BoxBudget capped(1'000'000'000, 5'000'000, 2);
  EXPECT_EQ(capped.share(), 5'000'000);
}

void expect_same_certificates(const analysis::TorqueCertificate& a,
                              const analysis::TorqueCertificate& b, const std::string& what) {
  ASSERT_EQ(a.joints.size(), b.joints.size()) << what;
  EXPECT_EQ(a.tube_radius, b.tube_radius) << what;
  EXPECT_EQ(a.tube_certified, b.tube_certified) << what;
  for (std::size_t i = 0; i < a.joints.size(); ++i) {
    const analysis::JointTorqueCertificate &x = a.joints[i], &y = b.joints[i];
    EXPECT_EQ(x.tube_radius, y.tube_radius) << what << " joint " << i;
    EXPECT_EQ(x.global_certified, y.global_certified) << what << " joint " << i;
    EXPECT_NEAR(x.feedforward, y.feedforward, 1e-9) << what << " joint " << i;
    ASSERT_EQ(x.global_gravity.has_value(), y.global_gravity.has_value()) << what;
    if (x.global_gravity) {
      EXPECT_NEAR(x.global_gravity->upper, y.global_gravity->upper, 1e-9) << what << " " << i;
      EXPECT_NEAR(*x.global_bound, *y.global_bound, 1e-9) << what << " joint " << i;
      EXPECT_NEAR(x.tube_gravity->upper, y.tube_gravity->upper, 1e-9) << what << " " << i;
      EXPECT_NEAR(*x.tube_bound, *y.tube_bound, 1e-9) << what << " joint " << i;
    }
  }
}

// The default budget leaves the 3-joint certificates as they were: equal to those of a budget
// no search can reach (1e15: every search capped at 5e6 boxes only, as before the budget), to
// 1e-9 N m, with and without the bounds, and exact.
TEST(CertificateBudget, TheDefaultLeavesTheThreeJointCertificatesUnchanged) {
  struct Case {
    const char* config;
    bool bounds;
  };
  for (const Case& c : {Case{"paper_simulation", true}, Case{"bullet_experiment", false},
                        Case{"bullet_urdf_model", true}, Case{"bullet_urdf_model", false}}) {
    const std::string file = kRepo + "/configs/" + c.config + ".yaml";
    const auto by_default = scenario::load_setup(file)->certificate(c.bounds);
    const auto unbounded =
        scenario::load_setup(file, {{"budget.certificate_boxes=1e15"}})->certificate(c.bounds);
    const std::string what = std::string(c.config) + (c.bounds ? " with bounds" : " radii");
    expect_same_certificates(*by_default, *unbounded, what);
    EXPECT_TRUE(by_default->exact) << what;
    EXPECT_EQ(by_default->box_budget, analysis::kDefaultCertificateBoxes) << what;
    EXPECT_LE(by_default->boxes, by_default->box_budget) << what;
  }
}

// The largest |gravity torque_i| over `samples` random points of the box lower..upper and its
// corners, by the model's recursive Newton-Euler inverse dynamics at rest: not the branch and
// bound, nor the gradient it evaluates.
Vector sampled_gravity_maximum(const model::RobotModel& m, const Vector& lower, const Vector& upper,
                               int samples) {
  const int n = m.dof();
  Vector best = Vector::Zero(n);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Vector zero = Vector::Zero(n);
  Vector q(n), tau(n);
  for (int s = 0; s < samples + (1 << n); ++s) {
    for (int j = 0; j < n; ++j) {
      // The corners first (extreme postures), then uniform points.
      const double t = s < (1 << n) ? ((s >> j) & 1) : unit(rng);
      q(j) = lower(j) + t * (upper(j) - lower(j));
    }
    EXPECT_TRUE(m.fast_inverse_dynamics(q, zero, zero, model::WithGravity::kYes, tau));
    best = best.cwiseMax(tau.cwiseAbs());
  }
  return best;
}

// chain7_hold's certificate with bounds within a budget far below what its exact bounds need:
// it finishes within the budget, says it is not exact, and every bound it reports (global over
// the joint-limit box, and in the tube at its radius: the hold's q_d +- r) is still at least the
// largest gravity torque a dense sampling finds there.
TEST(CertificateBudget, ASevenJointCertificateWithinItsBudgetStaysRigorous) {
  const auto setup = scenario::load_setup(kChain7, {kSmallBudget});
  const auto c = setup->certificate(true);
  ASSERT_FALSE(c->interrupted);
  ASSERT_EQ(c->joints.size(), 7u);
  EXPECT_EQ(c->box_budget, 60000);
  EXPECT_LE(c->boxes, c->box_budget);
  EXPECT_GT(c->boxes, 0);
  EXPECT_FALSE(c->exact);
  const model::RobotModel& m = *setup->controller_model();
  const Vector global = sampled_gravity_maximum(m, c->global_lower, c->global_upper, 200000);
  const Vector q_d = setup->trajectory()->sample(0.0).q;
  const Vector r = Vector::Constant(7, c->tube_radius);
  const Vector tube = sampled_gravity_maximum(m, q_d - r, q_d + r, 200000);
  for (std::size_t i = 0; i < 7; ++i) {
    const analysis::JointTorqueCertificate& j = c->joints[i];
    const auto k = static_cast<Eigen::Index>(i);
    // 1e-12 N m: the wrist's last joint carries no gravity torque (its COM on its axis), what
    // the inverse dynamics returns there is round-off.
    EXPECT_GE(j.global_gravity->upper, global(k) - 1e-12) << "joint " << i;
    EXPECT_GE(j.tube_gravity->upper, tube(k) - 1e-12) << "joint " << i;
    // The lower end is a value attained in the region: the sampling is a check of it too.
    EXPECT_LE(j.global_gravity->best, j.global_gravity->upper) << "joint " << i;
    // A joint certified globally has a bound within its limit, and the proof is rigorous.
    if (j.global_certified) {
      EXPECT_LE(*j.global_bound, j.limit) << "joint " << i;
    }
  }
  const std::string yaml = io::format_certificate_yaml(*setup, *c);
  EXPECT_NE(yaml.find("\nbound_exact: false\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("\nboxes: " + std::to_string(c->boxes) + "\n"), std::string::npos);
  const std::string table = io::format_certificate_table(*setup, *c, 0.0);
  EXPECT_NE(table.find("budget reached"), std::string::npos) << table;
}

// The budget is a count: the certificate's bytes do not depend on the threads it is computed
// on, nor on a second one computed at the same time (two threads, the machine under load).
TEST(CertificateBudget, TheSameBytesOnOneThreadAndOnTwo) {
  const auto setup = scenario::load_setup(kChain7, {{"budget.certificate_boxes=20000"}});
  const auto kept = setup->certificate(true);
  const std::string one = io::format_certificate_yaml(*setup, *kept);
  analysis::TorqueCertificateSettings s;
  s.alpha = setup->scenario().controller.gains.alpha;
  s.torque_limit = setup->scenario().torque_limits;
  s.control_period = setup->scenario().control_period;
  s.periods = setup->scenario().periods();
  s.box_budget = 20000;
  const analysis::JointBox region(kept->global_lower, kept->global_upper);
  std::vector<analysis::TorqueCertificate> two(2);
  std::vector<std::thread> threads;
  for (auto& out : two) {
    threads.emplace_back([&] {
      out = analysis::certify_torque_limits(*setup->controller_model(), *setup->trajectory(),
                                            region, s);
    });
  }
  for (std::thread& t : threads) t.join();
  for (const auto& c : two) EXPECT_EQ(io::format_certificate_yaml(*setup, c), one);
}

// `off`: the run computes no certificate, and its summary says so with nulls.
TEST(CertificateMode, OffComputesNone) {
  const scenario::Scenario s = scenario::load_scenario(
      kRepo + "/configs/paper_simulation.yaml",
      {{"duration=0.5"}, {"metrics.settle_time=0"}, {"metrics.certificate=off"}});
  const long before = scenario::build_counts().certificates.load();
  const sim::Result r = scenario::run_scenario(s);
  EXPECT_EQ(scenario::build_counts().certificates.load(), before);
  ASSERT_TRUE(r.certificate.has_value());
  EXPECT_FALSE(r.certificate->tube_radius.has_value());
  const std::string summary = io::format_summary_yaml(s, r);
  EXPECT_NE(summary.find("  tube_radius_rad: null\n"), std::string::npos) << summary;
  EXPECT_NE(summary.find("  stayed_in_tube: null\n"), std::string::npos) << summary;
  EXPECT_NE(summary.find("  note: \"not computed: metrics.certificate is off\"\n"),
            std::string::npos)
      << summary;
}

// `full`: the run's radius is that of the certificate with bounds; `radius` (the default) that
// of the radii, as before; a budget reached says so in the summary.
TEST(CertificateMode, FullAndRadiusRunsReportTheirCertificatesRadius) {
  const std::vector<scenario::Override> o{{"duration=0.5"}, {"metrics.settle_time=0"}};
  const std::string file = kRepo + "/configs/bullet_urdf_model.yaml";
  std::vector<scenario::Override> full = o;
  full.push_back({"metrics.certificate=full"});
  const auto setup = scenario::load_setup(file, full);
  const sim::Result r = scenario::run_scenario(*setup);
  EXPECT_EQ(*r.certificate->tube_radius, setup->certificate(true)->tube_radius);
  const auto radius = scenario::load_setup(file, o);
  EXPECT_EQ(*scenario::run_scenario(*radius).certificate->tube_radius,
            radius->certificate(false)->tube_radius);
  EXPECT_EQ(io::format_summary_yaml(radius->scenario(), scenario::run_scenario(*radius))
                .find("bound_exact"),
            std::string::npos);

  const auto chain = scenario::load_setup(kChain7, {{"budget.certificate_boxes=2000"}});
  const sim::Result cr = scenario::run_scenario(*chain);
  ASSERT_TRUE(cr.certificate->tube_radius.has_value());
  const std::string summary = io::format_summary_yaml(chain->scenario(), cr);
  EXPECT_NE(summary.find("  bound_exact: false\n"), std::string::npos) << summary;
  EXPECT_NE(summary.find("budget reached"), std::string::npos) << summary;
}

}  // namespace
}  // namespace pera::tests
