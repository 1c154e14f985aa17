#include "pera/sim/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace pera::sim {

std::vector<std::string> trajectory_columns(int n) {
  std::vector<std::string> c{"t_s"};
  auto group = [&](const char* stem, const char* unit) {
    for (int i = 1; i <= n; ++i) c.push_back(std::string(stem) + std::to_string(i) + "_" + unit);
  };
  group("q", "rad");       // ground truth
  group("q_meas", "rad");  // what the controller read
  group("q_d", "rad");
  group("e", "rad");        // q - q_d (ground truth)
  group("q_dot", "rad_s");  // ground truth
  group("q_d_dot", "rad_s");
  group("u_cmd", "Nm");  // the law's torque before clamping
  group("u", "Nm");      // applied
  group("x_c", "rad");
  group("clamped", "flag");
  c.push_back("H_J");  // the controller's Lyapunov function (NaN if it has none)
  return c;
}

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
  result.trajectory = RecordedTable(trajectory_columns(n));
  const std::size_t cols = result.trajectory.cols();
  MetricsAccumulator metrics = metrics_for(n, settings);
  // The row being recorded when the rows are not kept (one allocation for the run).
  std::vector<double> row_buffer(settings.keep_rows ? 0 : cols);
  const double h = settings.control_period;
  auto start = std::chrono::steady_clock::now();
  double t = 0.0;

  try {
    if (settings.keep_rows) {
      result.trajectory.reserve(
          static_cast<std::size_t>(settings.periods / settings.decimation + 1));
    }
    plant.reset(q0, q_dot0);
    controller.reset();
    start = std::chrono::steady_clock::now();
    for (long k = 0; k <= settings.periods; ++k) {
      // k * h rather than a running sum: tick times stay exact multiples of the period.
      t = static_cast<double>(k) * h;
      const Vector q_measured = plant.measured_positions();
      const control::ControlOutput& out = controller.update(t, q_measured);
      if (control::is_fault(out.status)) {
        result.status = {false, false,
                         std::string("controller fault: ") + control::to_string(out.status), t};
        break;
      }
      if (!out.command.allFinite()) {
        result.status = {false, false, "the controller's command is not finite", t};
        break;
      }
      const Vector& q = plant.positions();
      const Vector& v = plant.velocities();
      const planning::TrajectorySample desired = trajectory.sample(t);
      const Vector error = q - desired.q;
      const std::optional<double> lyapunov =
          settings.lyapunov ? controller.lyapunov(q, v) : std::nullopt;
      metrics.add_tick(t, error, out.command, out.torque, out.clamped_joints, lyapunov);
      metrics.add_measured_error(out.error);

      if (k % settings.decimation == 0) {
        const Vector x_c = controller.internal_state();
        double* const first =
            settings.keep_rows ? result.trajectory.append_row() : row_buffer.data();
        double* row = first;
        *row++ = t;
        auto put = [&row](const Vector& x) {
          for (Eigen::Index i = 0; i < x.size(); ++i) *row++ = x(i);
        };
        put(q);
        put(q_measured);
        put(desired.q);
        put(error);
        put(v);
        put(desired.q_dot);
        put(out.command);
        put(out.torque);
        put(x_c);
        for (int i = 0; i < n; ++i) *row++ = (out.clamped_joints >> i) & 1u ? 1.0 : 0.0;
        *row = lyapunov ? *lyapunov : std::nan("");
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

  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.metrics = metrics.result();
  result.metrics.lyapunov_recorded = settings.lyapunov;
  return result;
}

}  // namespace pera::sim
