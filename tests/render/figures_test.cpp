// `pera run` of the paper scenario gives its figures (joints, errors, torques) and snapshots:
// non-empty PNGs of the expected size.
#include <gtest/gtest.h>

#include <filesystem>

#include "pera/app/run_figures.hpp"
#include "pera/app/run_output.hpp"
#include "pera/app/runner.hpp"
#include "pera/app/scenario_loader.hpp"
#include "pera/render/run_pictures.hpp"
#include "render_test_support.hpp"

namespace pera::render {
namespace {

TEST(RunPictures, PaperScenarioGetsFiguresAndSnapshots) {
  testing::forget_display();
  if (!app::find_matplotlib_python()) {
    GTEST_SKIP() << "no python with matplotlib ($PERA_PYTHON, /usr/bin/python3, python3): "
                    "install python3-matplotlib (tools/bootstrap.sh does) to run this test";
  }
  const std::filesystem::path dir =
      std::filesystem::path(PERA_TEST_OUTPUT_DIR) / "paper_simulation_pictures";
  std::filesystem::remove_all(dir);
  const app::Scenario scenario =
      app::load_scenario(std::string(PERA_SOURCE_DIR) + "/configs/paper_simulation.yaml");
  const app::Result result = app::run_scenario(scenario);
  ASSERT_TRUE(result.status.completed);
  app::write_run_folder(dir.string(), scenario, result);
  const RunPicturesReport report = make_run_pictures(dir.string(), scenario, result.trajectory);
  ASSERT_FALSE(report.failed) << report.lines.front();
  for (const char* name : {"joints.png", "errors.png", "torques.png"}) {
    const auto path = dir / "figures" / name;
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    EXPECT_GT(std::filesystem::file_size(path), 10000u) << path;  // plots, not an empty canvas
    // tools/plot_run.py's default: 1200 x 900 px (12 x 9 in at 100 dpi).
    EXPECT_EQ(testing::png_size(path), std::make_pair(1200u, 900u)) << path;
  }
  for (const char* name : {"3d_final.png", "side_final.png"}) {
    const auto path = dir / "snapshots" / name;
    EXPECT_EQ(testing::png_size(path), std::make_pair(1280u, 720u)) << path;
  }
}

}  // namespace
}  // namespace pera::render
