// The runner loop's contract, on small hand-made parts whose behaviour is known exactly.
#include "pera/app/runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "pera/controller/constant_trajectory.hpp"

namespace pera::app {
namespace {

// A plant that records what it was given and whose state is q = t (every joint), v = 1, until
// it "breaks" at a given time and reports NaN.
class ScriptedPlant final : public plant::Plant {
 public:
  explicit ScriptedPlant(double nan_after) : nan_after_(nan_after) {}
  int dof() const override { return 2; }
  void reset(const Vector& q0, const Vector&) override {
    t_ = 0.0;
    q_ = q0;
    v_ = Vector::Ones(2);
    steps = 0;
  }
  void step(const Vector& u, double dt) override {
    last_u = u;
    ++steps;
    t_ = steps * dt;  // exact multiples, like the runner's tick times
    q_ = Vector::Constant(2, t_);
    if (t_ > nan_after_) q_(1) = std::numeric_limits<double>::quiet_NaN();
  }
  Vector measured_positions() const override { return q_; }
  const Vector& positions() const override { return q_; }
  const Vector& velocities() const override { return v_; }
  double time() const override { return t_; }
  Vector last_u;
  int steps = 0;

 private:
  double nan_after_;
  double t_ = 0.0;
  Vector q_, v_;
};

// A controller that returns u = -q (so the applied torque shows what it measured), clamped at
// 0.505 (between two ticks' q, so that no tick sits on the limit).
class EchoController final : public control::Controller {
 public:
  int dof() const override { return 2; }
  void reset() override { ticks = 0; }
  const control::ControlOutput& update(double, const Vector& q) override {
    ++ticks;
    out_.command = -q;
    out_.torque = out_.command.cwiseMax(-0.505).cwiseMin(0.505);
    out_.clamped_joints = 0;
    for (int i = 0; i < 2; ++i)
      if (out_.torque(i) != out_.command(i)) out_.clamped_joints |= 1u << i;
    out_.error = q;
    return out_;
  }
  Vector internal_state() const override { return Vector::Zero(2); }
  std::optional<double> lyapunov(const Vector&, const Vector&) const override {
    return std::nullopt;
  }
  int ticks = 0;

 private:
  control::ControlOutput out_;
};

RunSettings settings(long periods, int decimation, double settle) {
  RunSettings s;
  s.control_period = 0.01;
  s.periods = periods;
  s.decimation = decimation;
  s.settle_time = settle;
  s.torque_limits = Vector::Constant(2, 0.505);
  return s;
}

TEST(Runner, TicksRecordsAndMeasuresEveryTick) {
  ScriptedPlant plant(1e9);
  EchoController controller;
  const control::ConstantTrajectory zero(Vector::Zero(2));
  const Result r =
      simulate(plant, controller, zero, Vector::Zero(2), Vector::Zero(2), settings(100, 7, 0.5));
  ASSERT_TRUE(r.status.completed);
  EXPECT_EQ(controller.ticks, 101);  // k = 0..100
  EXPECT_EQ(plant.steps, 100);       // no step after the last tick
  EXPECT_EQ(r.metrics.ticks, 101);
  EXPECT_DOUBLE_EQ(r.metrics.simulated_time, 1.0);
  // Rows at k = 0, 7, ..., 98.
  ASSERT_EQ(r.trajectory.rows(), 15u);
  EXPECT_DOUBLE_EQ(r.trajectory.at(14, r.trajectory.column_index("t_s")), 0.98);
  // Metrics see every tick, not only recorded ones: the largest error is at t = 1.0 (q = 1),
  // which no row holds; after settle (t >= 0.5) the RMS of q = t over 0.5..1.0 in 0.01 steps.
  EXPECT_DOUBLE_EQ(r.metrics.max_abs_error_after_settle(0), 1.0);
  double sum = 0.0;
  for (int k = 50; k <= 100; ++k) sum += (k * 0.01) * (k * 0.01);
  EXPECT_NEAR(r.metrics.rms_error_after_settle(0), std::sqrt(sum / 51.0), 1e-12);
  // u = -q clamps at 0.505 from q = 0.51 on: ticks 51..100 on both joints.
  EXPECT_EQ(r.metrics.clamp_count[0], 50);
  EXPECT_NEAR(*r.metrics.first_clamp_time, 0.51, 1e-12);
  EXPECT_DOUBLE_EQ(r.metrics.max_abs_command(0), 1.0);
  EXPECT_DOUBLE_EQ(r.metrics.max_abs_torque(0), 0.505);
  // The recorded applied torque is the clamped one.
  EXPECT_DOUBLE_EQ(r.trajectory.at(14, r.trajectory.column_index("u1_Nm")), -0.505);
  EXPECT_DOUBLE_EQ(r.trajectory.at(14, r.trajectory.column_index("u_cmd1_Nm")), -98 * 0.01);
  EXPECT_DOUBLE_EQ(r.trajectory.at(14, r.trajectory.column_index("clamped1_flag")), 1.0);
  EXPECT_TRUE(std::isnan(r.trajectory.at(0, r.trajectory.column_index("H_J"))));
}

TEST(Runner, NonFiniteStateStopsTheRunAndKeepsTheRecording) {
  ScriptedPlant plant(0.305);
  EchoController controller;
  const control::ConstantTrajectory zero(Vector::Zero(2));
  const Result r =
      simulate(plant, controller, zero, Vector::Zero(2), Vector::Zero(2), settings(100, 1, 0.0));
  EXPECT_FALSE(r.status.completed);
  ASSERT_TRUE(r.status.failure_time.has_value());
  EXPECT_NEAR(*r.status.failure_time, 0.31, 1e-12);
  EXPECT_NE(r.status.message.find("joint 2 state is not finite"), std::string::npos)
      << r.status.message;
  EXPECT_EQ(r.trajectory.rows(), 31u);  // t = 0 .. 0.30, all before the failure
}

// A controller that reports a fault from its fifth tick on, with a finite (safe) torque: the
// runner must stop on the status, not only on a non-finite command.
class FaultingController final : public control::Controller {
 public:
  int dof() const override { return 2; }
  void reset() override { ticks_ = 0; }
  const control::ControlOutput& update(double, const Vector&) override {
    out_.command = out_.torque = out_.error = Vector::Zero(2);
    out_.status =
        ++ticks_ >= 5 ? control::ControlStatus::kFaultTimeReversed : control::ControlStatus::kOk;
    return out_;
  }
  Vector internal_state() const override { return Vector::Zero(2); }
  std::optional<double> lyapunov(const Vector&, const Vector&) const override {
    return std::nullopt;
  }

 private:
  int ticks_ = 0;
  control::ControlOutput out_;
};

TEST(Runner, ControllerFaultStopsTheRun) {
  ScriptedPlant plant(1e9);
  FaultingController controller;
  const control::ConstantTrajectory zero(Vector::Zero(2));
  const Result r =
      simulate(plant, controller, zero, Vector::Zero(2), Vector::Zero(2), settings(100, 1, 0.0));
  EXPECT_FALSE(r.status.completed);
  ASSERT_TRUE(r.status.failure_time.has_value());
  EXPECT_NEAR(*r.status.failure_time, 0.04, 1e-12);
  EXPECT_EQ(r.status.message, "controller fault: time_reversed");
  EXPECT_EQ(r.trajectory.rows(), 4u);  // t = 0 .. 0.03, before the faulting tick
}

TEST(Runner, ColumnsCarryUnits) {
  const auto c = trajectory_columns(2);
  EXPECT_EQ(c.front(), "t_s");
  EXPECT_EQ(c.back(), "H_J");
  EXPECT_EQ(c.size(), 1u + 10u * 2u + 1u);
  EXPECT_EQ(c[1], "q1_rad");
  EXPECT_EQ(c[9], "q_dot1_rad_s");
}

}  // namespace
}  // namespace pera::app
