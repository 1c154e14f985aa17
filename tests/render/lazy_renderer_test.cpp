// The pera command loads the renderer module only for pictures: a run without them neither
// links nor loads OSMesa, a run with them finds the module next to the executable, and a
// missing module is one line with exit code 3 for `pera run` (its files kept) and 1 for
// `pera render`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_support.hpp"
#include "render_test_support.hpp"

namespace pera::render {
namespace {

namespace fs = std::filesystem;

// Two seconds of the paper circle, small pictures: enough to draw, quick to run.
const char* const kScenario = R"(
duration: 2.0
plant: {type: model, model: paper}
initial_state: {q: [0, 0, 0]}
trajectory: {type: circle, radius: 0.2, period: 10.0}
controller:
  type: saturated
  model: paper
  alpha: [11.0, 1.7, 6.0]
  beta: [40.0, 30.0, 30.0]
  K_c: [1.0, 2.0, 0.1]
  R_c: [0.4, 0.11, 0.5]
output:
  figures: false
  snapshots: {final: true, views: [side], width: 320, height: 180}
)";

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(PERA_TEST_OUTPUT_DIR) / "lazy_renderer" / name;
  fs::remove_all(p);
  fs::create_directories(p.parent_path());
  return p;
}

fs::path scenario_file() {
  const fs::path p = fs::path(PERA_TEST_OUTPUT_DIR) / "lazy_renderer" / "short.yaml";
  fs::create_directories(p.parent_path());
  std::ofstream(p) << kScenario;
  return p;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

long lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

TEST(LazyRenderer, RunWithoutPicturesWritesItsFilesAndNoSnapshots) {
  const fs::path out = scratch("no_pictures");
  const testing::Outcome o = testing::run_command(
      std::string(PERA_BINARY) + " run " + scenario_file().string() +
          " --set output.snapshots.final=false" + " --quiet --out " + out.string(),
      out.string() + ".streams");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.err, "");
  for (const char* f : {"trajectory.csv", "summary.yaml", "timing.yaml", "scenario.yaml"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  EXPECT_FALSE(fs::exists(out / "snapshots"));
}

TEST(LazyRenderer, CommandDoesNotLinkOsmesaOrLlvm) {
  if (std::system("command -v ldd >/dev/null 2>&1") != 0) GTEST_SKIP() << "no ldd here";
  const fs::path streams = scratch("ldd.streams");
  const testing::Outcome o = testing::run_command("ldd " + std::string(PERA_BINARY), streams);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  ASSERT_NE(o.out.find("libc.so"), std::string::npos) << o.out;  // ldd did list the libraries
  EXPECT_EQ(lower(o.out).find("osmesa"), std::string::npos) << o.out;
  EXPECT_EQ(lower(o.out).find("llvm"), std::string::npos) << o.out;
}

TEST(LazyRenderer, PicturesLoadTheModuleNextToTheCommand) {
  testing::forget_display();
  const fs::path out = scratch("pictures");
  const testing::Outcome run =
      testing::run_command(std::string(PERA_BINARY) + " run " + scenario_file().string() +
                               " --quiet --out " + out.string(),
                           out.string() + ".streams");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(testing::png_size(out / "snapshots" / "side_final.png"), std::make_pair(320u, 180u));

  const testing::Outcome render = testing::run_command(
      std::string(PERA_BINARY) + " render " + out.string() + " --at 1 --view side",
      out.string() + ".render.streams");
  ASSERT_EQ(render.exit_code, 0) << render.err;
  EXPECT_EQ(testing::png_size(out / "snapshots" / "side_t0001.000.png"),
            std::make_pair(320u, 180u));
}

TEST(LazyRenderer, MissingModuleIsOneLineAndKeepsTheRun) {
  // A copy of the command alone in a folder: no module next to it, none in ../lib/pera/.
  const fs::path alone = scratch("alone");
  fs::create_directories(alone / "bin");
  fs::copy_file(PERA_BINARY, alone / "bin" / "pera");
  const std::string pera = (alone / "bin" / "pera").string();

  const fs::path out = alone / "run";
  const testing::Outcome run = testing::run_command(
      pera + " run " + scenario_file().string() + " --quiet --out " + out.string(),
      alone / "run.streams");
  EXPECT_EQ(run.exit_code, 3) << run.err;
  EXPECT_EQ(lines(run.err), 1) << run.err;
  EXPECT_NE(run.err.find("cannot load the renderer"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("pera_render.so"), std::string::npos) << run.err;
  EXPECT_TRUE(fs::exists(out / "trajectory.csv"));
  EXPECT_TRUE(fs::exists(out / "summary.yaml"));

  const testing::Outcome render =
      testing::run_command(pera + " render " + out.string(), alone / "render.streams");
  EXPECT_EQ(render.exit_code, 1) << render.err;
  EXPECT_EQ(lines(render.err), 1) << render.err;
  EXPECT_NE(render.err.find("cannot load the renderer"), std::string::npos) << render.err;
}

}  // namespace
}  // namespace pera::render
