#include "pera/sim/runner.hpp"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace pera::sim {

namespace {

// Empty when the state is fine. The check runs every tick: no stream is built unless it fails.
std::string format_state_problem(const Vector& q, const Vector& v, double limit) {
  const bool finite = q.allFinite() && v.allFinite();
  if (finite && v.cwiseAbs().maxCoeff() <= limit) return {};
  std::ostringstream msg;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    if (!finite && (!std::isfinite(q(i)) || !std::isfinite(v(i)))) {
      msg << "joint " << i + 1 << " state is not finite (q = " << q(i) << ", q_dot = " << v(i)
          << ")";
      return msg.str();
    }
    if (finite && std::abs(v(i)) > limit) {
      msg << "joint " << i + 1 << " speed " << std::abs(v(i)) << " rad/s exceeds " << limit
          << " rad/s";
      return msg.str();
    }
  }
  return "state check failed";
}

// Empty when the controller's output may go to the plant.
std::string command_problem(const control::ControlOutput& out) {
  if (control::is_fault(out.status)) {
    return std::string("controller fault: ") + control::to_string(out.status);
  }
  if (!out.command.allFinite()) return "the controller's command is not finite";
  return {};
}

double thread_cpu_seconds() {
  timespec t{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The loop's wall and thread CPU time, from when it is made to stop().
struct LoopClock {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  double cpu = thread_cpu_seconds();
  void stop(Result& r) const {
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
    r.loop_cpu_time_s = thread_cpu_seconds() - cpu;
  }
};

// Writes the recorded groups of one row from `row` on (trajectory_columns' order).
struct RowValues {
  double t;
  const Vector &q, &q_measured, &q_d, &error, &v, &q_d_dot, &command, &torque;
  const control::Controller& controller;
  unsigned clamped;
  std::optional<double> lyapunov;
};

void fill_row(double* row, const RowValues& x, ColumnGroups groups, int n) {
  *row++ = x.t;
  auto put = [&row, &groups](ColumnGroup g, const Vector& values) {
    if (!groups.has(g)) return;
    for (Eigen::Index i = 0; i < values.size(); ++i) *row++ = values(i);
  };
  put(ColumnGroup::kQ, x.q);
  put(ColumnGroup::kQMeas, x.q_measured);
  put(ColumnGroup::kQD, x.q_d);
  put(ColumnGroup::kE, x.error);
  put(ColumnGroup::kQDot, x.v);
  put(ColumnGroup::kQDDot, x.q_d_dot);
  put(ColumnGroup::kUCmd, x.command);
  put(ColumnGroup::kU, x.torque);
  // Vector has a fixed largest size (model/types.hpp): this copy allocates nothing.
  if (groups.has(ColumnGroup::kXC)) put(ColumnGroup::kXC, x.controller.internal_state());
  if (groups.has(ColumnGroup::kClamped)) {
    for (int i = 0; i < n; ++i) *row++ = (x.clamped >> i) & 1u ? 1.0 : 0.0;
  }
  if (groups.has(ColumnGroup::kHJ)) *row = x.lyapunov ? *x.lyapunov : std::nan("");
}

// q_d(t): the controller's own sample when it hands one out (the same trajectory at the same t:
// the same numbers), else one taken into `own`. Sampled once a tick either way.
const planning::TrajectorySample& desired_at(const control::Controller& controller,
                                             const planning::Trajectory& trajectory, double t,
                                             planning::TrajectorySample& own) {
  if (const planning::TrajectorySample* handed = controller.desired_sample(trajectory, t)) {
    return *handed;
  }
  own = trajectory.sample(t);
  return own;
}

// The run's metrics, with the error's spectrum sized for the ticks k = 0..periods at k h that
// come at or after the settle time (the metrics' tolerance).
MetricsAccumulator metrics_for(int n, const RunSettings& settings) {
  MetricsAccumulator metrics(n, settings.settle_time, settings.torque_limits);
  const double first =
      std::max(0.0, std::ceil((settings.settle_time - 1e-9) / settings.control_period));
  const double after = static_cast<double>(settings.periods) + 1.0 - first;
  metrics.measure_spectrum(after > 0.0 ? static_cast<long>(std::min(after, 1e15)) : 0,
                           settings.control_period, 2.0 * settings.trajectory_frequency);
  return metrics;
}

}  // namespace

Result simulate(plant::Plant& plant, control::Controller& controller,
                const planning::Trajectory& trajectory, const Vector& q0, const Vector& q_dot0,
                const RunSettings& settings) {
  const int n = plant.dof();
  Result result;
  result.trajectory = RecordedTable(trajectory_columns(n, settings.columns));
  const std::size_t cols = result.trajectory.cols();
  MetricsAccumulator metrics = metrics_for(n, settings);
  // The row being recorded when the rows are not kept (one allocation for the run).
  std::vector<double> row_buffer(settings.keep_rows ? 0 : cols);
  const double h = settings.control_period;
  LoopClock clock;
  double t = 0.0;
  planning::TrajectorySample own_sample;  // q_d(t) when the controller hands none out

  try {
    if (settings.keep_rows) {
      result.trajectory.reserve(
          static_cast<std::size_t>(settings.periods / settings.decimation + 1));
    }
    plant.reset(q0, q_dot0);
    controller.reset();
    clock = LoopClock();  // the loop only, not the reset
    for (long k = 0; k <= settings.periods; ++k) {
      // k * h rather than a running sum: tick times stay exact multiples of the period.
      t = static_cast<double>(k) * h;
      const Vector q_measured = plant.measured_positions();
      const control::ControlOutput& out = controller.update(t, q_measured);
      if (std::string problem = command_problem(out); !problem.empty()) {
        result.status = {false, false, std::move(problem), t};
        break;
      }
      const Vector& q = plant.positions();
      const Vector& v = plant.velocities();
      const planning::TrajectorySample& desired = desired_at(controller, trajectory, t, own_sample);
      const Vector error = q - desired.q;
      const std::optional<double> lyapunov =
          settings.lyapunov ? controller.lyapunov(q, v) : std::nullopt;
      metrics.add_tick(t, error, out.command, out.torque, out.clamped_joints, lyapunov);
      metrics.add_measured_error(out.error);
      if (k % settings.decimation == 0) {
        double* const first =
            settings.keep_rows ? result.trajectory.append_row() : row_buffer.data();
        fill_row(first,
                 {t, q, q_measured, desired.q, error, v, desired.q_dot, out.command, out.torque,
                  controller, out.clamped_joints, lyapunov},
                 settings.columns, n);
        if (settings.rows && !settings.rows->add_row(first, cols)) {
          result.status = {false, false, "the recording could not be written", t};
          break;
        }
      }

      if (k == settings.periods) break;
      if (settings.stop && settings.stop->load(std::memory_order_relaxed)) {
        result.status = {false, true, "interrupted", t};
        break;
      }
      plant.step(out.torque, h);
      const std::string problem =
          format_state_problem(plant.positions(), plant.velocities(), settings.divergence_speed);
      if (!problem.empty()) {
        result.status = {false, false, "diverged: " + problem, t + h};
        break;
      }
    }
  } catch (const std::bad_alloc&) {
    result.status = {false, false, "out of memory", t};
  } catch (const std::exception& e) {
    result.status = {false, false, std::string("exception: ") + e.what(), t};
  } catch (...) {
    result.status = {false, false, "an unknown exception", t};
  }

  clock.stop(result);
  result.metrics = metrics.result();
  result.metrics.lyapunov_recorded = settings.lyapunov;
  return result;
}

}  // namespace pera::sim
