// The runner loop's contract, on small hand-made parts whose behaviour is known exactly.
#include "pera/scenario/run_setup.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <new>
#include <stdexcept>
#include <vector>

#include "pera/io/run_output.hpp"

#include "pera/planning/constant_trajectory.hpp"

namespace pera::tests {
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

sim::RunSettings settings(long periods, int decimation, double settle) {
  sim::RunSettings s;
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
  const planning::ConstantTrajectory zero(Vector::Zero(2));
  const sim::Result r = sim::simulate(plant, controller, zero, Vector::Zero(2), Vector::Zero(2),
                                      settings(100, 7, 0.5));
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
  const planning::ConstantTrajectory zero(Vector::Zero(2));
  const sim::Result r = sim::simulate(plant, controller, zero, Vector::Zero(2), Vector::Zero(2),
                                      settings(100, 1, 0.0));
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
  const planning::ConstantTrajectory zero(Vector::Zero(2));
  const sim::Result r = sim::simulate(plant, controller, zero, Vector::Zero(2), Vector::Zero(2),
                                      settings(100, 1, 0.0));
  EXPECT_FALSE(r.status.completed);
  ASSERT_TRUE(r.status.failure_time.has_value());
  EXPECT_NEAR(*r.status.failure_time, 0.04, 1e-12);
  EXPECT_EQ(r.status.message, "controller fault: time_reversed");
  EXPECT_EQ(r.trajectory.rows(), 4u);  // t = 0 .. 0.03, before the faulting tick
}

// The plant of ScriptedPlant's kind that throws (or raises a stop flag) in the step that ends
// at `at`: an exception in the middle of a run, or a signal arriving then.
class FaultyPlant final : public plant::Plant {
 public:
  enum class Fault { kThrow, kBadAlloc, kStop };
  FaultyPlant(double at, Fault fault, std::atomic<bool>* stop = nullptr)
      : at_(at), fault_(fault), stop_(stop) {}
  int dof() const override { return 2; }
  void reset(const Vector&, const Vector&) override {
    steps_ = 0;
    q_ = Vector::Zero(2);
    v_ = Vector::Zero(2);
  }
  void step(const Vector&, double dt) override {
    ++steps_;
    if (steps_ * dt > at_ - 1e-12) {
      if (fault_ == Fault::kThrow) throw std::runtime_error("the plant broke");
      if (fault_ == Fault::kBadAlloc) throw std::bad_alloc();
      stop_->store(true);
    }
  }
  Vector measured_positions() const override { return q_; }
  const Vector& positions() const override { return q_; }
  const Vector& velocities() const override { return v_; }
  double time() const override { return 0.0; }

 private:
  double at_;
  Fault fault_;
  std::atomic<bool>* stop_;
  int steps_ = 0;
  Vector q_, v_;
};

TEST(Runner, AnExceptionInTheLoopFailsTheRunAndKeepsTheRecording) {
  for (const auto fault : {FaultyPlant::Fault::kThrow, FaultyPlant::Fault::kBadAlloc}) {
    FaultyPlant plant(0.2, fault);
    EchoController controller;
    const planning::ConstantTrajectory zero(Vector::Zero(2));
    const sim::Result r = sim::simulate(plant, controller, zero, Vector::Zero(2), Vector::Zero(2),
                                        settings(100, 1, 0.0));
    EXPECT_FALSE(r.status.completed);
    EXPECT_FALSE(r.status.interrupted);
    EXPECT_EQ(r.status.message,
              fault == FaultyPlant::Fault::kThrow ? "exception: the plant broke" : "out of memory");
    // The step from t = 0.19 threw: ticks 0..0.19 are recorded and measured.
    EXPECT_EQ(r.trajectory.rows(), 20u);
    EXPECT_EQ(r.metrics.ticks, 20);
    ASSERT_TRUE(r.status.failure_time.has_value());
    EXPECT_NEAR(*r.status.failure_time, 0.19, 1e-12);
  }
}

// A stop flag raised during the step that ends at t = 0.2 ends the run after the tick at 0.2:
// the flag is read once a tick, after the tick is recorded. Its settle time (0.5) was never
// reached, so the summary has no after-settle figures rather than zeros.
TEST(Runner, AStopFlagInterruptsAtTheNextTick) {
  std::atomic<bool> stop{false};
  FaultyPlant plant(0.2, FaultyPlant::Fault::kStop, &stop);
  EchoController controller;
  const planning::ConstantTrajectory zero(Vector::Zero(2));
  sim::RunSettings s = settings(100, 1, 0.5);
  s.stop = &stop;
  const sim::Result r = sim::simulate(plant, controller, zero, Vector::Zero(2), Vector::Zero(2), s);
  EXPECT_FALSE(r.status.completed);
  EXPECT_TRUE(r.status.interrupted);
  EXPECT_EQ(r.trajectory.rows(), 21u);  // t = 0 .. 0.2
  EXPECT_NEAR(*r.status.failure_time, 0.2, 1e-12);
  EXPECT_EQ(r.metrics.ticks_after_settle, 0);
  scenario::Scenario scenario;
  scenario.name = "stopped";
  scenario.control_period = 0.01;
  const std::string summary = io::format_summary_yaml(scenario, r);
  EXPECT_NE(summary.find("status: interrupted\n"), std::string::npos) << summary;
  EXPECT_NE(summary.find("max_abs_after_settle_rad: null\n"), std::string::npos) << summary;
  EXPECT_NE(summary.find("rms_after_settle_rad: null\n"), std::string::npos) << summary;
}

// Collects what a sink is given.
class CollectingSink final : public sim::RowSink {
 public:
  explicit CollectingSink(long accept) : accept_(accept) {}
  bool add_row(const double* row, std::size_t cols) override {
    values.insert(values.end(), row, row + cols);
    return --accept_ > 0;
  }
  std::vector<double> values;

 private:
  long accept_;
};

TEST(Runner, ASinkGetsTheRowsTheTableWouldHold) {
  ScriptedPlant plant(1e9);
  EchoController controller;
  const planning::ConstantTrajectory zero(Vector::Zero(2));
  const sim::Result kept = sim::simulate(plant, controller, zero, Vector::Zero(2), Vector::Zero(2),
                                         settings(100, 7, 0.5));
  CollectingSink sink(1000);
  sim::RunSettings s = settings(100, 7, 0.5);
  s.rows = &sink;
  s.keep_rows = false;
  const sim::Result streamed =
      sim::simulate(plant, controller, zero, Vector::Zero(2), Vector::Zero(2), s);
  EXPECT_TRUE(streamed.status.completed);
  EXPECT_EQ(streamed.trajectory.rows(), 0u);
  ASSERT_EQ(sink.values.size(), kept.trajectory.rows() * kept.trajectory.cols());
  for (std::size_t i = 0; i < sink.values.size(); ++i) {
    const double a = sink.values[i], b = kept.trajectory.row(0)[i];
    EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << i;
  }
  // A sink that refuses (a full disk) stops the run.
  CollectingSink full(3);
  s.rows = &full;
  const sim::Result refused =
      sim::simulate(plant, controller, zero, Vector::Zero(2), Vector::Zero(2), s);
  EXPECT_FALSE(refused.status.completed);
  EXPECT_EQ(refused.status.message, "the recording could not be written");
  EXPECT_EQ(full.values.size(), 3 * kept.trajectory.cols());
}

// q_d(t) = (t, -t), q_d_dot = (1, -1), counting its samples.
class CountingTrajectory final : public planning::Trajectory {
 public:
  int dof() const override { return 2; }
  planning::TrajectorySample sample(double t) const override {
    ++samples;
    planning::TrajectorySample s;
    s.q = Vector::Constant(2, t);
    s.q(1) = -t;
    s.q_dot = Vector::Ones(2);
    s.q_dot(1) = -1.0;
    s.q_ddot = Vector::Zero(2);
    return s;
  }
  mutable int samples = 0;
};

// A controller that samples its trajectory every tick and hands the sample out, as the
// passivity law does (Controller::desired_sample), with a zero torque.
class SamplingController final : public control::Controller {
 public:
  explicit SamplingController(const planning::Trajectory& own) : own_(own) {}
  int dof() const override { return 2; }
  void reset() override { sampled_ = false; }
  const control::ControlOutput& update(double t, const Vector& q) override {
    desired_ = own_.sample(t);
    t_ = t;
    sampled_ = true;
    out_.command = Vector::Zero(2);
    out_.torque = out_.command;
    out_.error = q - desired_.q;
    return out_;
  }
  const planning::TrajectorySample* desired_sample(const planning::Trajectory& trajectory,
                                                   double t) const noexcept override {
    return sampled_ && &trajectory == &own_ && t == t_ ? &desired_ : nullptr;
  }
  Vector internal_state() const override { return Vector::Zero(2); }
  std::optional<double> lyapunov(const Vector&, const Vector&) const override {
    return std::nullopt;
  }

 private:
  const planning::Trajectory& own_;
  planning::TrajectorySample desired_;
  double t_ = 0.0;
  bool sampled_ = false;
  control::ControlOutput out_;
};

// The tick samples q_d(t) once: the controller's sample is recorded when it hands one out for
// the runner's trajectory; the runner samples its own when the controller hands none (the echo
// law) or samples another trajectory. Either way the rows hold the runner's trajectory.
TEST(Runner, TheDesiredSampleIsTakenOnceATick) {
  const auto recorded_q_d_is_the_trajectory = [](const sim::Result& r) {
    ASSERT_EQ(r.trajectory.rows(), 11u);
    for (std::size_t k = 0; k < r.trajectory.rows(); ++k) {
      const double t = r.trajectory.at(k, r.trajectory.column_index("t_s"));
      EXPECT_EQ(r.trajectory.at(k, r.trajectory.column_index("q_d1_rad")), t);
      EXPECT_EQ(r.trajectory.at(k, r.trajectory.column_index("q_d2_rad")), -t);
      EXPECT_EQ(r.trajectory.at(k, r.trajectory.column_index("q_d_dot2_rad_s")), -1.0);
      EXPECT_EQ(r.trajectory.at(k, r.trajectory.column_index("e2_rad")),
                r.trajectory.at(k, r.trajectory.column_index("q2_rad")) + t);
    }
  };
  {
    ScriptedPlant plant(1e9);
    CountingTrajectory trajectory;
    SamplingController controller(trajectory);
    const sim::Result r = sim::simulate(plant, controller, trajectory, Vector::Zero(2),
                                        Vector::Zero(2), settings(10, 1, 0.0));
    ASSERT_TRUE(r.status.completed);
    EXPECT_EQ(trajectory.samples, 11);  // the controller's, one a tick; none of the runner's
    recorded_q_d_is_the_trajectory(r);
  }
  {
    ScriptedPlant plant(1e9);
    CountingTrajectory trajectory;
    EchoController controller;
    const sim::Result r = sim::simulate(plant, controller, trajectory, Vector::Zero(2),
                                        Vector::Zero(2), settings(10, 1, 0.0));
    EXPECT_EQ(trajectory.samples, 11);  // the runner's
    recorded_q_d_is_the_trajectory(r);
  }
  {
    ScriptedPlant plant(1e9);
    CountingTrajectory trajectory, other;
    SamplingController controller(other);
    const sim::Result r = sim::simulate(plant, controller, trajectory, Vector::Zero(2),
                                        Vector::Zero(2), settings(10, 1, 0.0));
    EXPECT_EQ(other.samples, 11);       // the controller's own
    EXPECT_EQ(trajectory.samples, 11);  // the runner's: another object, not taken from the law
    recorded_q_d_is_the_trajectory(r);
  }
}

TEST(Runner, ColumnsCarryUnits) {
  const auto c = sim::trajectory_columns(2);
  EXPECT_EQ(c.front(), "t_s");
  EXPECT_EQ(c.back(), "H_J");
  EXPECT_EQ(c.size(), 1u + 10u * 2u + 1u);
  EXPECT_EQ(c[1], "q1_rad");
  EXPECT_EQ(c[9], "q_dot1_rad_s");
}

}  // namespace
}  // namespace pera::tests
