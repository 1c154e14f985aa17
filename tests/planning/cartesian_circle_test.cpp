// The tool frame on a circle by inverse kinematics: the splined joints' forward kinematics on
// the circle within 1e-6 m between the samples too, derivatives consistent, C2, periodic; for
// the PERA (3 joints) and a redundant 4-joint arm; unreachable and singular circles are errors
// that say where.
#include <gtest/gtest.h>

#include <Eigen/SVD>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "pera/planning/cartesian_circle_trajectory.hpp"
#include "pera/planning/inverse_kinematics.hpp"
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

// The distance of the tool from the circle's point at t, over two periods at a step that is
// not a multiple of the sample step (so that most times fall between samples).
double worst_distance(const Trajectory& traj, const model::ToolKinematics& kin,
                      const CartesianCircle& c) {
  double worst = 0.0;
  for (double t = 0.0; t < 2 * c.period; t += c.period / 3001.0) {
    worst = std::max(worst, (kin.position(traj.sample(t).q) - circle_point(c, t)).norm());
  }
  return worst;
}

// Central differences of q and q_dot against q_dot and q_ddot (h = 1e-5 s, motions of period
// >= 5 s: truncation h^2 |q'''| / 6 ~ 1e-11; the sixth-order jumps at knots are far smaller).
void expect_consistent_derivatives(const Trajectory& traj, double t_end) {
  const double h = 1e-5;
  for (double t = h; t < t_end; t += t_end / 997.0) {
    const TrajectorySample a = traj.sample(t - h), b = traj.sample(t + h), x = traj.sample(t);
    EXPECT_LE(((b.q - a.q) / (2 * h) - x.q_dot).cwiseAbs().maxCoeff(), 1e-8) << "t = " << t;
    EXPECT_LE(((b.q_dot - a.q_dot) / (2 * h) - x.q_ddot).cwiseAbs().maxCoeff(), 1e-7)
        << "t = " << t;
  }
}

// Just before and after knot times (eps = 1e-9 s: a C2 function's gaps are eps |q'''|).
void expect_c2_at_knots(const Trajectory& traj, double period) {
  const double h = period / kCircleSamplesPerPeriod;
  for (int k : {1, 2, 100, 359, kCircleSamplesPerPeriod - 1, kCircleSamplesPerPeriod}) {
    const TrajectorySample l = traj.sample(k * h - 1e-9), r = traj.sample(k * h + 1e-9);
    EXPECT_LE((l.q - r.q).cwiseAbs().maxCoeff(), 1e-8) << k;
    EXPECT_LE((l.q_dot - r.q_dot).cwiseAbs().maxCoeff(), 1e-7) << k;
    EXPECT_LE((l.q_ddot - r.q_ddot).cwiseAbs().maxCoeff(), 1e-6) << k;
  }
}

TEST(CartesianCircle, AxesAreOrthonormalAndStartAtTheBottom) {
  CartesianCircle c;
  c.normal = Eigen::Vector3d(-2.0, 0.0, 0.0);
  Eigen::Vector3d u, v;
  circle_axes(c, u, v);
  EXPECT_LE((u - Eigen::Vector3d(0, 0, -1)).norm(), 1e-15);  // world -z in a vertical plane
  EXPECT_LE((v - Eigen::Vector3d(0, -1, 0)).norm(), 1e-15);  // n x u, n = -x
  c.normal = Eigen::Vector3d(0, 0, 1);                       // horizontal: +x
  circle_axes(c, u, v);
  EXPECT_LE((u - Eigen::Vector3d(1, 0, 0)).norm(), 1e-15);
  EXPECT_LE((v - Eigen::Vector3d(0, 1, 0)).norm(), 1e-15);
}

TEST(CartesianCircle, PeraTipStaysOnTheCircle) {
  // Roughly the paper's circle: r = 0.2 m in the vertical plane x = -0.44 m, T = 10 s.
  const model::PaperToolKinematics kin(0.32, 0.48);
  CartesianCircle c;
  c.center = Eigen::Vector3d(-0.44, 0.0, -0.32);
  c.normal = Eigen::Vector3d(-1, 0, 0);
  c.radius = 0.2;
  c.period = 10.0;
  const auto traj = make_cartesian_circle_trajectory(c, kin, vec({0.0, 0.0, 1.2}));
  const double d = worst_distance(*traj, kin, c);
  EXPECT_LE(d, 1e-6);  // the brief's tolerance
  RecordProperty("pera_worst_distance_m", std::to_string(d));
  std::printf("PERA circle: worst tool distance from the circle %.3g m\n", d);
  expect_consistent_derivatives(*traj, 20.0);
  expect_c2_at_knots(*traj, c.period);
  // Periodic: a period later the same (the spline repeats).
  for (double t : {0.3, 4.1, 9.99}) {
    EXPECT_LE((traj->sample(t).q - traj->sample(t + 30.0).q).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(CartesianCircle, RedundantArmStaysOnTheCircleNearItsPosture) {
  const urdf::RobotDescription d =
      urdf::RobotDescription::load(kRepo + "/tests/data/urdf/four_joint_arm.urdf");
  const auto kin = urdf::make_urdf_tool_kinematics(d, "flange");
  CartesianCircle c;
  c.center = Eigen::Vector3d(0.45, 0.0, 0.5);
  c.normal = Eigen::Vector3d(1, 0.3, 0);
  c.radius = 0.15;
  c.period = 5.0;
  c.start_angle = 1.0;
  const Vector posture = vec({0.0, 0.4, 0.9, 0.6});
  const auto traj = make_cartesian_circle_trajectory(c, *kin, posture);
  const double dist = worst_distance(*traj, *kin, c);
  EXPECT_LE(dist, 1e-6);
  std::printf("4-joint arm circle: worst tool distance from the circle %.3g m\n", dist);
  expect_consistent_derivatives(*traj, 10.0);
  expect_c2_at_knots(*traj, c.period);
  // The null-space posture task: at a knot the posture error has no component in J's null
  // space (what the converged solver guarantees, to its 1e-11 rad tolerance).
  const Vector q = traj->sample(0.0).q;
  const Eigen::MatrixXd j = kin->jacobian(q);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(j, Eigen::ComputeFullV);
  const Eigen::VectorXd null = svd.matrixV().col(3);
  EXPECT_LE(std::abs(null.dot(posture - q)), 1e-9);
}

TEST(CartesianCircle, OutOfReachSaysWhere) {
  const model::PaperToolKinematics kin(0.32, 0.48);
  CartesianCircle c;
  c.center = Eigen::Vector3d(-0.44, 0.0, -0.32);
  c.normal = Eigen::Vector3d(-1, 0, 0);
  c.radius = 0.6;  // its far side is 1.1 m from the shoulder, the arm reaches 0.8 m
  c.period = 10.0;
  try {
    make_cartesian_circle_trajectory(c, kin, vec({0.0, 0.0, 1.2}));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("out of reach at"), std::string::npos) << m;
    EXPECT_NE(m.find("deg on the circle (t = "), std::string::npos) << m;
  }
}

TEST(CartesianCircle, SingularPointSaysWhere) {
  // The circle touches the edge of the PERA's workspace (the arm stretched, 0.8 m from the
  // shoulder) at 90 degrees: in the plane y = 0, (-0.6, 0, 0) + 0.2 (-sin th, 0, -cos th) is
  // 0.8 m away at th = 90 deg and closer everywhere else. (Points far off that plane are out
  // of the PERA's reach altogether: its upper arm turns in the x-z plane only.)
  const model::PaperToolKinematics kin(0.32, 0.48);
  CartesianCircle c;
  c.center = Eigen::Vector3d(-0.6, 0.0, 0.0);
  c.normal = Eigen::Vector3d(0, 1, 0);  // u = -z, v = n x u = -x
  c.radius = 0.2;
  c.period = 10.0;
  try {
    make_cartesian_circle_trajectory(c, kin, vec({1.2, 0.0, 0.5}));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    const auto at = m.find(" at ");
    ASSERT_NE(at, std::string::npos) << m;
    const double deg = std::stod(m.substr(at + 4));
    // At the touching point, or just before it where the arm is already nearly stretched.
    EXPECT_GE(deg, 85.0) << m;
    EXPECT_LE(deg, 90.0) << m;
    EXPECT_NE(m.find("singular"), std::string::npos) << m;
  }
}

TEST(InverseKinematics, ReachesAPointToTolerance) {
  const model::PaperToolKinematics kin(0.32, 0.48);
  const Vector q_true = vec({0.3, -0.4, 1.1});
  const IkResult r =
      solve_position_ik(kin, kin.position(q_true), vec({0.1, 0.0, 0.9}), vec({0.1, 0.0, 0.9}));
  ASSERT_TRUE(r.converged);
  EXPECT_LE(r.residual, 1e-13);
  EXPECT_LE((r.q - q_true).cwiseAbs().maxCoeff(), 1e-10);  // the same branch: the same q
}

}  // namespace
}  // namespace pera::planning
