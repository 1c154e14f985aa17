// `pera run` of the paper scenario gives its figures (joints, errors, torques) and snapshots:
// non-empty PNGs of the expected size. Through the command, so that the renderer module is
// found and loaded as a user's run loads it.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_support.hpp"
#include "pera/io/run_figures.hpp"
#include "render_test_support.hpp"

namespace pera::render {
namespace {

TEST(RunPictures, PaperScenarioGetsFiguresAndSnapshots) {
  testing::forget_display();
  if (!io::find_matplotlib_python()) {
    GTEST_SKIP() << "no python with matplotlib ($PERA_PYTHON, /usr/bin/python3, python3): "
                    "install python3-matplotlib (tools/bootstrap.sh does) to run this test";
  }
  const std::filesystem::path dir =
      std::filesystem::path(PERA_TEST_OUTPUT_DIR) / "paper_simulation_pictures";
  std::filesystem::remove_all(dir);
  const testing::Outcome o =
      testing::run_command(std::string(PERA_BINARY) + " run " + PERA_SOURCE_DIR +
                               "/configs/paper_simulation.yaml" + " --quiet --out " + dir.string(),
                           dir.string() + ".streams");
  ASSERT_EQ(o.exit_code, 0) << o.err;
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
