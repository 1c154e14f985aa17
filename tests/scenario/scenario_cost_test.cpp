// What `pera check` says a run will cost, against what runs produce: the rows and columns
// exactly, the size of trajectory.csv within its stated bound.
#include "pera/scenario/scenario_cost.hpp"

#include <gtest/gtest.h>

#include <string>

#include "pera/io/trajectory_csv_writer.hpp"
#include "pera/scenario/picture_rows.hpp"
#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_loader.hpp"

namespace pera::tests {
namespace {

const std::string kConfigs = std::string(PERA_SOURCE_DIR) + "/configs/";

// The bytes of trajectory.csv for this result, as the run's writer formats them.
double csv_bytes(const sim::Result& r) {
  std::string text;
  io::append_csv_header(text, r.trajectory.columns());
  for (std::size_t i = 0; i < r.trajectory.rows(); ++i) {
    io::append_csv_row(text, r.trajectory.row(i), r.trajectory.cols());
  }
  return static_cast<double>(text.size());
}

void expect_cost_matches_the_run(const std::string& config,
                                 const std::vector<scenario::Override>& set) {
  SCOPED_TRACE(config);
  const scenario::Scenario s = scenario::load_scenario(kConfigs + config, set);
  const scenario::ScenarioCost c = scenario::scenario_cost(s, s.dof(), true);
  const sim::Result r = scenario::run_scenario(s);
  ASSERT_TRUE(r.status.completed) << r.status.message;
  EXPECT_EQ(c.ticks, static_cast<double>(s.periods() + 1));
  EXPECT_EQ(c.rows, static_cast<double>(r.trajectory.rows()));
  EXPECT_EQ(c.columns, static_cast<int>(r.trajectory.cols()));
  // The rows a run keeps for its snapshots, fed the run's rows, within the stated bound.
  scenario::PictureRows kept(r.trajectory.columns(), s.dof(), scenario::kPictureRowSpacing,
                             scenario::snapshot_times(s));
  for (std::size_t i = 0; i < r.trajectory.rows(); ++i) {
    kept.add_row(r.trajectory.row(i), r.trajectory.cols());
  }
  const sim::RecordedTable kept_table = kept.table();
  EXPECT_LE(8.0 * kept_table.rows() * kept_table.cols(), c.kept_rows_bytes);
  const double bytes = csv_bytes(r);
  // "At most" is a bound: it must hold for every run. "About" is an estimate: within a factor of
  // 1.5 of the real size, or it would mislead more than it tells.
  EXPECT_LE(bytes, c.csv_bytes_at_most);
  EXPECT_GT(bytes, c.csv_bytes_typical / 1.5);
  EXPECT_LT(bytes, c.csv_bytes_typical * 1.5);
}

TEST(ScenarioCost, PaperModelRun) {
  expect_cost_matches_the_run("paper_simulation.yaml",
                              {{"duration=2"}, {"metrics.settle_time=1"}, {"output.decimation=3"}});
}

TEST(ScenarioCost, BulletRunWithSensorsAndFriction) {
  expect_cost_matches_the_run("bullet_experiment.yaml",
                              {{"duration=1"}, {"metrics.settle_time=0.5"}});
}

TEST(ScenarioCost, PlantStepsPerTick) {
  const scenario::Scenario model = scenario::load_scenario(
      kConfigs + "paper_simulation.yaml", {{"plant.substep=3e-4"}, {"control_period=1e-3"}});
  EXPECT_EQ(scenario::scenario_cost(model, 3, false).plant_steps_per_tick,
            4.0);  // ceil(1e-3 / 3e-4)
  EXPECT_EQ(scenario::scenario_cost(model, 3, false).kept_rows_bytes, 0.0);
  const scenario::Scenario bullet =
      scenario::load_scenario(kConfigs + "bullet_experiment.yaml", {{"plant.physics_step=2.5e-4"}});
  EXPECT_EQ(scenario::scenario_cost(bullet, 3, false).plant_steps_per_tick, 4.0);
  EXPECT_EQ(scenario::scenario_cost(bullet, 3, false).plant_steps, 4.0 * bullet.periods());
}

}  // namespace
}  // namespace pera::tests
