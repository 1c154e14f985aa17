#include "pera/cli/check_report.hpp"

#include <cstdio>
#include <sstream>

#include "pera/common/number_text.hpp"
#include "pera/control/passivity_controller.hpp"
#include "pera/scenario/scenario_cost.hpp"

namespace pera::cli {
namespace {

std::string count(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, x < 1e7 ? "%.0f" : "%.3g", x);
  return buf;
}

// "[1, 1, 1] RK4 substeps a tick", with "implicit" for a joint past the RK4 path.
std::string x_c_cost(const scenario::Setup& setup) {
  const scenario::Scenario& scenario = setup.scenario();
  const auto controller = setup.make_controller();
  const auto* law = dynamic_cast<const control::PassivityController*>(controller.get());
  if (law == nullptr) return "";
  std::string s = "[";
  for (int i = 0; i < law->dof(); ++i) {
    const int k = law->x_c_substeps(i, scenario.control_period);
    s += (i ? ", " : "") + (k == 0 ? std::string("implicit") : std::to_string(k));
  }
  return s + "] x_c substeps a tick (RK4 up to " +
         std::to_string(control::PassivityController::kMaxRk4Substeps) +
         ", then a bounded implicit step)";
}

}  // namespace

std::string check_report(const scenario::Setup& setup) {
  const scenario::Scenario& s = setup.scenario();
  const scenario::ScenarioCost c = scenario::scenario_cost(s, s.dof(), scenario::pictures_asked(s));
  const scenario::BudgetSpec& b = s.budget;
  std::ostringstream out;
  out << s.source << ": valid\n";
  out << "  ticks:          " << count(c.ticks) << " of " << common::format_number(s.control_period)
      << " s over " << common::format_number(s.duration) << " s (budget.max_ticks "
      << count(b.max_ticks) << ")\n";
  out << "  plant:          " << count(c.plant_steps) << " "
      << (s.plant.kind == scenario::PlantKind::kBullet   ? "Bullet"
          : s.plant.kind == scenario::PlantKind::kMuJoCo ? "MuJoCo"
                                                         : "RK4")
      << " steps, " << count(c.plant_steps_per_tick) << " a tick (budget.max_plant_steps_per_tick "
      << count(b.max_plant_steps_per_tick) << ")\n";
  const std::string xc = x_c_cost(setup);
  if (!xc.empty()) out << "  controller:     " << xc << "\n";
  out << "  recorded:       " << count(c.rows) << " rows of " << c.columns << " values, every "
      << s.output.decimation << (s.output.decimation == 1 ? " tick" : " ticks") << "\n";
  const bool npy = s.output.format == scenario::TrajectoryFormat::kNpy;
  out << (npy ? "  trajectory.npy: " : "  trajectory.csv: about ")
      << (npy ? "" : common::format_bytes(c.csv_bytes_typical) + ", at most ")
      << common::format_bytes(c.csv_bytes_at_most) << " (budget.max_output_bytes "
      << common::format_bytes(b.max_output_bytes) << ")\n";
  if (c.pictures > 0.0) {
    out << "  snapshots:      " << count(c.pictures) << " (budget.max_pictures "
        << count(b.max_pictures) << ")\n";
  }
  if (c.kept_rows_bytes > 0.0) {
    out << "  memory:         at most " << common::format_bytes(c.kept_rows_bytes)
        << " of rows kept for the snapshots\n";
  }
  out << "  outputs to:     " << s.output.dir << "/\n";
  return out.str();
}

}  // namespace pera::cli
