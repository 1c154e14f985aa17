// A Cartesian waypoint path by inverse kinematics: the splined joints' tool position on the
// Cartesian spline within 1e-6 m, through the points, at rest at both ends and holding, C2,
// and an unreachable point named by its time.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "pera/planning/cartesian_waypoint_trajectory.hpp"
#include "pera/urdf/robot_description.hpp"
#include "pera/urdf/urdf_tool_kinematics.hpp"

namespace pera::planning {
namespace {

const std::string kRepo = PERA_SOURCE_DIR;

Vector vec(std::initializer_list<double> x) {
  Vector v(static_cast<Eigen::Index>(x.size()));
  Eigen::Index i = 0;
  for (double e : x) v(i++) = e;
  return v;
}

void expect_follows_the_path(const model::ToolKinematics& kin, const Vector& posture,
                             const std::vector<double>& times,
                             const std::vector<Eigen::Vector3d>& points) {
  const auto traj = make_cartesian_waypoint_trajectory(times, points, kin, posture);
  const auto path = make_cartesian_path(times, points);
  double worst = 0.0;
  for (double t = 0.0; t <= times.back() + 1.0; t += 0.000317) {  // between the 2.5 ms samples
    const Eigen::Vector3d x = path->sample(t).q.head<3>();
    worst = std::max(worst, (kin.position(traj->sample(t).q) - x).norm());
  }
  EXPECT_LE(worst, 1e-6);
  std::printf("cartesian waypoints (%d joints): worst tool distance from the path %.3g m\n",
              kin.dof(), worst);
  for (std::size_t i = 0; i < times.size(); ++i) {
    EXPECT_LE((kin.position(traj->sample(times[i]).q) - points[i]).norm(), 1e-12) << i;
  }
  for (double t : {0.0, times.back(), times.back() + 5.0}) {
    const TrajectorySample s = traj->sample(t);
    EXPECT_EQ(s.q_dot.norm(), 0.0) << t;
    EXPECT_EQ(s.q_ddot.norm(), 0.0) << t;
  }
  // Central differences of q and q_dot (h = 1e-5 s: truncation h^2 |q'''| / 6 ~ 1e-10 for
  // these second-long moves) and C2 across the 2.5 ms knots (eps = 1e-9 s).
  const double h = 1e-5;
  for (double t = 0.013; t < times.back(); t += 0.0371) {
    const TrajectorySample a = traj->sample(t - h), b = traj->sample(t + h), x = traj->sample(t);
    EXPECT_LE(((b.q - a.q) / (2 * h) - x.q_dot).cwiseAbs().maxCoeff(), 1e-8) << t;
    EXPECT_LE(((b.q_dot - a.q_dot) / (2 * h) - x.q_ddot).cwiseAbs().maxCoeff(), 1e-6) << t;
    const double knot = std::round(t / kCartesianPathStep) * kCartesianPathStep;
    const TrajectorySample l = traj->sample(knot - 1e-9), r = traj->sample(knot + 1e-9);
    EXPECT_LE((l.q_ddot - r.q_ddot).cwiseAbs().maxCoeff(), 1e-5) << knot;
  }
}

TEST(CartesianWaypoints, PeraTipFollowsThePath) {
  const model::PaperToolKinematics kin(0.32, 0.48);
  expect_follows_the_path(
      kin, vec({0.0, 0.0, 1.2}), {0.0, 1.5, 3.0, 4.0},
      {{-0.44, 0.0, -0.5}, {-0.4, 0.15, -0.35}, {-0.3, -0.1, -0.3}, {-0.45, 0.0, -0.45}});
}

TEST(CartesianWaypoints, RedundantArmFollowsThePath) {
  const urdf::RobotDescription d =
      urdf::RobotDescription::load(kRepo + "/tests/data/urdf/four_joint_arm.urdf");
  const auto kin = urdf::make_urdf_tool_kinematics(d, "flange");
  expect_follows_the_path(*kin, vec({0.0, 0.4, 0.9, 0.6}), {0.0, 2.0, 3.0},
                          {{0.45, 0.0, 0.5}, {0.4, 0.2, 0.6}, {0.5, -0.1, 0.45}});
}

TEST(CartesianWaypoints, AnUnreachablePointIsNamedByItsTime) {
  const model::PaperToolKinematics kin(0.32, 0.48);
  try {
    make_cartesian_waypoint_trajectory({0.0, 2.0}, {{-0.44, 0.0, -0.5}, {-0.9, 0.0, -0.5}}, kin,
                                       vec({0.0, 0.0, 1.2}));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("cartesian_waypoints: ", 0), 0u) << m;
    EXPECT_NE(m.find("s on the path (the point ["), std::string::npos) << m;
  }
}

TEST(CartesianWaypoints, APathTooLongToSampleIsRefused) {
  const model::PaperToolKinematics kin(0.32, 0.48);
  try {
    make_cartesian_waypoint_trajectory({0.0, 2000.0}, {{-0.44, 0.0, -0.5}, {-0.4, 0.1, -0.4}}, kin,
                                       vec({0.0, 0.0, 1.2}));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "cartesian_waypoints: a path of 2000 s takes 800000 samples of 0.0025 s, more "
                 "than 400000");
  }
}

}  // namespace
}  // namespace pera::planning
