// runs.csv's columns (docs/run_outputs.md): a vector parameter as its flow text and, beside it,
// one column an entry (key[0].., counted from 0), a scalar parameter as one column; the robot's
// joint names in joint_names[i], for a URDF robot (its file's joints) and for the paper model
// (the PERA's).
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "pera/studies/sweep.hpp"
#include "test_files.hpp"

namespace pera::tests {
namespace {

namespace fs = std::filesystem;
using testing::scratch;

// One CSV line's cells: a quoted cell ("[11, 1.7, 6]") may hold commas and doubled quotes.
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      out.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

// runs.csv of a sweep of `base` over `parameters` (the sweep file's YAML list), as rows of cells
// (the header first).
std::vector<std::vector<std::string>> sweep_rows(const std::string& name, const std::string& base,
                                                 const std::string& parameters) {
  const fs::path dir = scratch("sweep_columns", name);
  fs::create_directories(dir);
  const fs::path file = dir / "sweep.yaml";
  std::ofstream(file) << "base: " << PERA_SOURCE_DIR << "/" << base << "\nparameters:\n"
                      << parameters;
  const studies::SweepSpec spec = studies::load_sweep(file.string());
  studies::SweepOptions options;
  options.quiet = true;
  studies::run_sweep(spec, (dir / "out").string(), options);
  std::vector<std::vector<std::string>> rows;
  std::istringstream text(
      studies::format_runs_csv(spec, studies::collect_records(spec, {(dir / "out").string()})));
  for (std::string line; std::getline(text, line);) rows.push_back(cells(line));
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST(SweepColumns, AVectorParameterHasAColumnAnEntryBesideItsText) {
  const auto rows = sweep_rows("paper", "tests/sweeps/short_paper.yaml",
                               "  - key: controller.alpha\n"
                               "    values: [[11, 1.7, 6], [9, 1.5, 5]]\n"
                               "  - key: plant.parameters.I3\n"
                               "    values: [0.02]\n");
  ASSERT_EQ(rows.size(), 3u);  // the header and two runs
  const std::vector<std::string>& h = rows[0];
  // The flow text first (the column runs.csv had before), its entries right after it; the
  // scalar parameter has no entry columns.
  const std::vector<std::string> params(h.begin(), h.begin() + 7);
  EXPECT_EQ(params, (std::vector<std::string>{"run", "controller.alpha", "controller.alpha[0]",
                                              "controller.alpha[1]", "controller.alpha[2]",
                                              "plant.parameters.I3", "status"}));
  EXPECT_EQ(rows[1][1], "[11, 1.7, 6]");
  EXPECT_EQ((std::vector<std::string>(rows[2].begin() + 1, rows[2].begin() + 6)),
            (std::vector<std::string>{"[9, 1.5, 5]", "9", "1.5", "5", "0.02"}));
  // The paper's model is the PERA: its joints, named as in assets/pera/pera.urdf.
  for (std::size_t r = 1; r < rows.size(); ++r) {
    EXPECT_EQ(rows[r][column(h, "joint_names[0]")], "shoulder_pitch");
    EXPECT_EQ(rows[r][column(h, "joint_names[1]")], "shoulder_yaw");
    EXPECT_EQ(rows[r][column(h, "joint_names[2]")], "elbow_pitch");
  }
  EXPECT_EQ(std::count(h.begin(), h.end(), "joint_names[3]"), 0);
}

TEST(SweepColumns, AUrdfRobotsRowsNameItsJoints) {
  // assets/arms/planar2.urdf's moving joints are "shoulder" then "elbow" (its file, in order).
  const auto rows = sweep_rows("planar2", "configs/arms/planar2_hold.yaml",
                               "  - key: duration\n"
                               "    values: [0.2]\n"
                               "  - key: metrics.settle_time\n"
                               "    values: [0.1]\n"
                               "  - key: trajectory.q\n"
                               "    values: [[0.8, -0.6], [0.7, -0.5]]\n");
  ASSERT_EQ(rows.size(), 3u);
  const std::vector<std::string>& h = rows[0];
  EXPECT_EQ(column(h, "trajectory.q[0]"), column(h, "trajectory.q") + 1);
  EXPECT_EQ(column(h, "trajectory.q[1]"), column(h, "trajectory.q") + 2);
  EXPECT_EQ(std::count(h.begin(), h.end(), "trajectory.q[2]"), 0);
  EXPECT_EQ(rows[2][column(h, "trajectory.q[1]")], "-0.5");
  for (std::size_t r = 1; r < rows.size(); ++r) {
    EXPECT_EQ(rows[r][column(h, "status")], "completed");
    EXPECT_EQ(rows[r][column(h, "joint_names[0]")], "shoulder");
    EXPECT_EQ(rows[r][column(h, "joint_names[1]")], "elbow");
  }
}

}  // namespace
}  // namespace pera::tests
