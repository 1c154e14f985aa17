// A finished run folder read back (io/run_folder_reader.hpp): the summary's figures with their
// joint names (the URDF's joints for a URDF robot, the PERA's for the paper model, as the
// Setup gives them), list entries by index from 0, the trajectory from .csv or .npy; what is not
// a run folder is refused, naming the file.
#include "pera/io/run_folder_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "pera/io/run_output.hpp"
#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "test_files.hpp"

namespace pera::tests {
namespace {

namespace fs = std::filesystem;
using testing::scratch;
using testing::slurp;

const std::vector<scenario::Override> kShort = {{"duration=0.2"}, {"metrics.settle_time=0.1"}};

// Runs `config` (shortened) into a fresh folder; returns the folder and the run's Setup.
std::shared_ptr<const scenario::Setup> run_into(const fs::path& dir, const std::string& config,
                                                std::vector<scenario::Override> set = kShort) {
  const auto setup = scenario::load_setup(std::string(PERA_SOURCE_DIR) + "/" + config, set);
  io::write_run_folder(dir.string(), setup->scenario(), scenario::run_scenario(*setup));
  return setup;
}

TEST(RunFolderReader, ThePaperModelsJointsAreThePeras) {
  const fs::path dir = scratch("run_folder_reader", "paper");
  const auto setup = run_into(dir, "configs/paper_simulation.yaml");
  // Named as in assets/pera/pera.urdf, the arm the paper's model stands for.
  const std::vector<std::string> pera{"shoulder_pitch", "shoulder_yaw", "elbow_pitch"};
  EXPECT_EQ(setup->joint_names(), pera);
  EXPECT_NE(slurp(dir / "summary.yaml")
                .find("\njoint_names: [\"shoulder_pitch\", \"shoulder_yaw\", \"elbow_pitch\"]\n"),
            std::string::npos);
  const io::FinishedRun run = io::read_run_folder(dir.string());
  EXPECT_EQ(run.joint_names, pera);
  EXPECT_EQ(run.status, "completed");
  EXPECT_EQ(run.trajectory_file, (dir / "trajectory.csv").string());
  EXPECT_EQ(run.trajectory.rows(), 201u);  // ticks at 0, 1 ms, ..., 0.2 s
  EXPECT_EQ(run.number("ticks"), 201.0);
  // A list's entry by its index from 0: the same number as the list's.
  const std::vector<double> limits = run.numbers("torque.limit_Nm");
  EXPECT_EQ(limits, (std::vector<double>{18.77, 3.32, 7.72}));
  EXPECT_EQ(run.number("torque.limit_Nm[2]"), 7.72);
  EXPECT_FALSE(run.number("torque.limit_Nm[3]"));
  EXPECT_FALSE(run.number("joint_names[0]"));  // a text, not a number
  EXPECT_FALSE(run.number("no.such.figure"));
  // The summary's largest error is that of the rows it was computed from (the CSV's numbers
  // round-trip), joint by joint: e1_rad is joint [0].
  const std::vector<double> whole = run.numbers("tracking_error.max_abs_whole_run_rad");
  ASSERT_EQ(whole.size(), 3u);
  for (std::size_t j = 0; j < 3; ++j) {
    double largest = 0.0;
    std::string name = "e";  // built with += (GCC 12 warns falsely on "e" + std::string chains)
    name += std::to_string(j + 1);
    name += "_rad";
    for (const double e : run.trajectory.column(name)) {
      largest = std::max(largest, std::abs(e));
    }
    EXPECT_EQ(largest, whole[j]) << "joint " << j;
  }
}

TEST(RunFolderReader, AUrdfRobotsJointsAreItsFiles) {
  const fs::path dir = scratch("run_folder_reader", "arm6");
  std::vector<scenario::Override> set = kShort;
  set.push_back({"output.format=npy"});
  const auto setup = run_into(dir, "configs/arms/arm6_hold.yaml", set);
  // assets/arms/arm6.urdf's moving joints, in the file's order (its fixed tool0_joint is not).
  const std::vector<std::string> arm6{"waist",      "shoulder",    "elbow",
                                      "wrist_roll", "wrist_pitch", "tool_roll"};
  EXPECT_EQ(setup->joint_names(), arm6);
  const io::FinishedRun run = io::read_run_folder(dir.string());
  EXPECT_EQ(run.joint_names, arm6);
  EXPECT_EQ(run.trajectory_file, (dir / "trajectory.npy").string());
  EXPECT_EQ(run.trajectory.column("q6_rad").size(), run.trajectory.rows());
}

TEST(RunFolderReader, RefusesWhatIsNotARunFolder) {
  const fs::path dir = scratch("run_folder_reader", "not_a_run");
  fs::create_directories(dir);
  std::ofstream(dir / "summary.yaml") << "status: completed\n";
  EXPECT_THROW(io::read_run_folder(dir.string()), std::runtime_error);  // no manifest

  const fs::path run = scratch("run_folder_reader", "no_trajectory");
  run_into(run, "configs/paper_simulation.yaml");
  fs::remove(run / "trajectory.csv");
  try {
    io::read_run_folder(run.string());
    ADD_FAILURE() << "a run folder without its trajectory was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no trajectory.csv or trajectory.npy"), std::string::npos)
        << e.what();
  }
  std::ofstream(run / "summary.yaml") << "status: [unclosed\n";
  try {
    io::read_run_folder(run.string());
    ADD_FAILURE() << "a summary that is not YAML was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("summary.yaml:"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pera::tests
