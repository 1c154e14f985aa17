// `pera compare RUN_A RUN_B` as a user or a CI script meets it: a run against itself and
// against a rerun reports 0 and exits 0; run folders edited by a known offset report that
// offset, when it happens and when it first exceeds the tolerance, and exit 4; a run that
// stopped early compares up to where it stopped; bad arguments and runs that cannot be compared
// are exit 1 with one line; an --out that cannot be written is exit 3.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "pera/common/number_text.hpp"
#include "pera/io/run_figures.hpp"
#include "test_files.hpp"

namespace pera::tests {
namespace {

namespace fs = std::filesystem;
using testing::Ended;
using testing::scratch;
using testing::slurp;

const std::string kPaper = std::string(PERA_SOURCE_DIR) + "/configs/paper_simulation.yaml";

Ended pera(const std::vector<std::string>& args, const testing::ChildOptions& options = {}) {
  return testing::run_pera(testing::unique_streams("cli_compare"), args, options);
}

// A 2 s run of `config` (no pictures: the comparison reads trajectory.csv and the YAML files)
// into a fresh folder; `sets` are more --set overrides.
fs::path make_run(const std::string& name, const std::vector<std::string>& sets = {},
                  const std::string& config = kPaper) {
  const fs::path dir = scratch("cli_compare", name);
  std::vector<std::string> args{"run",
                                config,
                                "--quiet",
                                "--out",
                                dir.string(),
                                "--set",
                                "duration=2",
                                "--set",
                                "metrics.settle_time=1",
                                "--set",
                                "output.snapshots=false",
                                "--set",
                                "output.figures=false"};
  for (const std::string& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  const Ended e = pera(args);
  EXPECT_EQ(e.exit_code, 0) << name << ": " << e.err;
  return dir;
}

// A copy of a run folder, to be edited.
fs::path copy_run(const fs::path& from, const std::string& name) {
  const fs::path to = scratch("cli_compare", name);
  fs::copy(from, to, fs::copy_options::recursive);
  return to;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
  return cells;
}

// Rewrites trajectory.csv: `edit(t, cells, header)` changes a row's cells; rows past `keep_rows`
// are dropped.
template <class Edit>
void edit_trajectory(const fs::path& run, Edit edit, std::size_t keep_rows = SIZE_MAX) {
  std::istringstream in(slurp(run / "trajectory.csv"));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  std::string out = line + "\n";
  for (std::size_t r = 0; r < keep_rows && std::getline(in, line); ++r) {
    std::vector<std::string> cells = split(line);
    edit(std::stod(cells[0]), cells, header);
    for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
    out += "\n";
  }
  std::ofstream(run / "trajectory.csv", std::ios::trunc) << out;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
}

void add_to(std::vector<std::string>& cells, const std::vector<std::string>& header,
            const std::string& name, double delta) {
  std::string& cell = cells[column(header, name)];
  cell = common::format_number(std::stod(cell) + delta);
}

YAML::Node compare_yaml(const fs::path& out) {
  return YAML::LoadFile((out / "compare.yaml").string());
}

std::vector<double> numbers(const YAML::Node& list) {
  std::vector<double> v;
  for (const auto& x : list) v.push_back(x.IsNull() ? NAN : x.as<double>());
  return v;
}

void expect_one_line_error(const Ended& e, const std::string& words) {
  EXPECT_EQ(e.exit_code, 1) << e.err;
  EXPECT_EQ(std::count(e.err.begin(), e.err.end(), '\n'), 1) << e.err;
  EXPECT_EQ(e.err.rfind("pera: compare: ", 0), 0u) << e.err;
  EXPECT_NE(e.err.find(words), std::string::npos) << "expected '" << words << "' in " << e.err;
}

TEST(CliCompare, ARunAgainstItselfAndAgainstItsRerunIsZero) {
  const fs::path a = make_run("self_a");
  const fs::path rerun = make_run("self_rerun");
  const fs::path out = scratch("cli_compare", "self_out");
  // Against itself, with a zero tolerance: every |q_A - q_B| must be exactly 0.
  Ended e = pera({"compare", a.string(), a.string(), "--tolerance", "0", "--out", out.string()});
  ASSERT_EQ(e.exit_code, 0) << e.out << e.err;
  EXPECT_NE(e.out.find("max |q_A - q_B|:       [0, 0, 0] rad"), std::string::npos) << e.out;
  EXPECT_NE(e.out.find("the runs agree"), std::string::npos) << e.out;
  const YAML::Node y = compare_yaml(out);
  EXPECT_EQ(numbers(y["q_difference"]["max_abs_rad"]), (std::vector<double>{0, 0, 0}));
  for (const auto& x : y["q_difference"]["first_exceeded_s"]) EXPECT_TRUE(x.IsNull());
  EXPECT_TRUE(y["agree"].as<bool>());
  EXPECT_EQ(y["rows_compared"].as<long>(), 2001);  // 0..2 s at 1 ms
  EXPECT_EQ(y["robot"].as<std::string>(), "pera");
  // A rerun of the same scenario: the same binary gives the same doubles (summary.yaml is
  // bit-identical for the same scenario and binary), so 0 again at a zero tolerance.
  e = pera({"compare", a.string(), rerun.string(), "--tolerance", "0"});
  EXPECT_EQ(e.exit_code, 0) << e.out << e.err;
  EXPECT_NE(e.out.find("status: completed  (both)"), std::string::npos) << e.out;
}

// B = A with two known edits of its recorded q: joint 2 drifts by 1e-6 rad/s from t = 1 s
// (1e-6 rad at the last row, t = 2 s), joint 3 has one spike of 5e-7 rad at t = 0.5 s. The
// expected figures come from the edit, not from the comparison's code.
TEST(CliCompare, KnownOffsetsAreReportedWithWhenTheyHappen) {
  const fs::path a = make_run("offset_a");
  const fs::path b = copy_run(a, "offset_b");
  edit_trajectory(
      b, [](double t, std::vector<std::string>& cells, const std::vector<std::string>& header) {
        if (t >= 1.0) add_to(cells, header, "q2_rad", 1e-6 * (t - 1.0));
        if (t == 0.5) add_to(cells, header, "q3_rad", 5e-7);
      });
  const fs::path out = scratch("cli_compare", "offset_out");
  // 2.5e-9 rad: the drift passes it between 1.002 s (2e-9 rad) and 1.003 s (3e-9 rad).
  const Ended e =
      pera({"compare", a.string(), b.string(), "--tolerance", "2.5e-9", "--out", out.string()});
  EXPECT_EQ(e.exit_code, 4) << e.out << e.err;
  EXPECT_NE(e.out.find("the runs differ: beyond 2.5e-09 rad: 1e-06 rad on joint 2 (shoulder_yaw) "
                       "at t = 2 s"),
            std::string::npos)
      << e.out;
  const YAML::Node y = compare_yaml(out);
  const std::vector<double> max = numbers(y["q_difference"]["max_abs_rad"]);
  const std::vector<double> at = numbers(y["q_difference"]["max_at_s"]);
  const std::vector<double> first = numbers(y["q_difference"]["first_exceeded_s"]);
  ASSERT_EQ(max.size(), 3u);
  EXPECT_EQ(max[0], 0.0);
  EXPECT_TRUE(std::isnan(at[0]) && std::isnan(first[0]));
  // Each edited cell is q + delta rounded to a double and written back in its shortest text:
  // |q| < 4 rad, so the difference read back is delta to within an ulp of q (8.9e-16 rad).
  EXPECT_NEAR(max[1], 1e-6, 1e-15);
  EXPECT_NEAR(max[2], 5e-7, 1e-15);
  // The drift's largest value is at its last row (1e-6 rad, above any rounding of the others).
  EXPECT_EQ(at[1], 2.0);
  EXPECT_EQ(at[2], 0.5);
  EXPECT_DOUBLE_EQ(first[1], 1.003);
  EXPECT_EQ(first[2], 0.5);
  EXPECT_FALSE(y["agree"].as<bool>());
  // The same runs with a tolerance above both offsets agree: exit 0.
  const Ended loose = pera({"compare", a.string(), b.string(), "--tolerance", "2e-6"});
  EXPECT_EQ(loose.exit_code, 0) << loose.out << loose.err;
  // The figure of both runs' errors and their difference, where matplotlib is.
  if (io::find_matplotlib_python()) {
    EXPECT_TRUE(fs::is_regular_file(out / "figures" / "compare_errors.png")) << e.out;
  } else {
    EXPECT_NE(e.out.find("no figures: no python with matplotlib"), std::string::npos) << e.out;
  }
}

// Two real runs that differ (another alpha): compare's figures against the test's own reading
// of both trajectory.csv files.
TEST(CliCompare, TwoRealRunsDifferByWhatTheirFilesSay) {
  const fs::path a = make_run("real_a");
  const fs::path b = make_run("real_b", {"controller.alpha=[10,1.7,6]"});
  const fs::path out = scratch("cli_compare", "real_out");
  const Ended e = pera({"compare", a.string(), b.string(), "--out", out.string()});
  EXPECT_EQ(e.exit_code, 4) << e.out << e.err;
  std::vector<double> expected(3, 0.0);
  std::istringstream fa(slurp(a / "trajectory.csv")), fb(slurp(b / "trajectory.csv"));
  std::string la, lb;
  std::getline(fa, la);
  std::getline(fb, lb);
  const std::vector<std::string> header = split(la);
  const std::vector<std::size_t> cols{column(header, "q1_rad"), column(header, "q2_rad"),
                                      column(header, "q3_rad")};
  while (std::getline(fa, la) && std::getline(fb, lb)) {
    const std::vector<std::string> ca = split(la), cb = split(lb);
    for (std::size_t j = 0; j < 3; ++j) {
      const double d = std::abs(std::stod(ca[cols[j]]) - std::stod(cb[cols[j]]));
      expected[j] = std::max(expected[j], d);
    }
  }
  // The same doubles read back from the same text, subtracted the same way: equal exactly.
  EXPECT_EQ(numbers(compare_yaml(out)["q_difference"]["max_abs_rad"]), expected);
  EXPECT_GT(expected[0], 1e-6);  // alpha_1 lowered by 1 N m: a real difference on joint 1
  // The summaries side by side: the alpha change shows in the errors, both completed.
  const YAML::Node y = compare_yaml(out);
  EXPECT_EQ(y["summary"]["status"][0].as<std::string>(), "completed");
  EXPECT_NE(y["summary"]["tracking_error.max_abs_whole_run_rad"][0][0].as<double>(),
            y["summary"]["tracking_error.max_abs_whole_run_rad"][1][0].as<double>());
  EXPECT_TRUE(y["timing"]["ns_per_tick"].IsSequence());
}

// B stopped at t = 1 s (its recording cut there, its summary saying failed): the rows both have
// are compared, and a run that stopped where the other went on is a difference (exit 4). The
// same cut with status completed is another tick grid (exit 1).
TEST(CliCompare, ARunThatStoppedEarlyIsComparedUpToWhereItStopped) {
  const fs::path a = make_run("stopped_a");
  const fs::path b = copy_run(a, "stopped_b");
  edit_trajectory(
      b, [](double, std::vector<std::string>&, const std::vector<std::string>&) {}, 1001);
  const fs::path out = scratch("cli_compare", "stopped_out");
  Ended e = pera({"compare", a.string(), b.string()});
  expect_one_line_error(e, "different tick grids: A has 2001 rows to t = 2 s");
  std::string summary = slurp(b / "summary.yaml");
  summary.replace(summary.find("status: completed"), 17,
                  "status: failed\nfailure: \"diverged\"\nfailure_time_s: 1");
  std::ofstream(b / "summary.yaml", std::ios::trunc) << summary;
  e = pera({"compare", a.string(), b.string(), "--out", out.string()});
  EXPECT_EQ(e.exit_code, 4) << e.out << e.err;
  EXPECT_NE(e.out.find("B stopped before the other (failed at t = 1 s: diverged): compared up to "
                       "t = 1 s; within 1e-09 rad"),
            std::string::npos)
      << e.out;
  const YAML::Node y = compare_yaml(out);
  EXPECT_EQ(y["rows_compared"].as<long>(), 1001);
  EXPECT_EQ(y["compared_until_s"].as<double>(), 1.0);
  EXPECT_EQ(numbers(y["q_difference"]["max_abs_rad"]), (std::vector<double>{0, 0, 0}));
  EXPECT_EQ(y["stopped"][1].as<std::string>(), "failed at t = 1 s: diverged");
}

// A run that really failed (the divergent set-up of cli_test.cpp: enormous gains, 50 ms ticks)
// against the same grid with the paper's gains: its recording is read up to where it stopped.
TEST(CliCompare, ARunThatDivergedIsComparedUpToWhereItStopped) {
  const std::vector<std::string> grid{"control_period=0.05", "plant.substep=0.05",
                                      "torque_limits=[1e9,1e9,1e9]"};
  const fs::path a = make_run("diverged_a", grid);
  const fs::path dir = scratch("cli_compare", "diverged_b");
  std::vector<std::string> args{"run",
                                kPaper,
                                "--quiet",
                                "--out",
                                dir.string(),
                                "--set",
                                "duration=2",
                                "--set",
                                "metrics.settle_time=1",
                                "--set",
                                "output.snapshots=false",
                                "--set",
                                "output.figures=false",
                                "--set",
                                "controller.alpha=[1e6,1e6,1e6]",
                                "--set",
                                "controller.beta=[1e3,1e3,1e3]"};
  for (const std::string& s : grid) args.insert(args.end(), {"--set", s});
  ASSERT_EQ(pera(args).exit_code, 2);
  const Ended e = pera({"compare", a.string(), dir.string()});
  EXPECT_EQ(e.exit_code, 4) << e.out << e.err;
  EXPECT_NE(e.out.find("B stopped before the other (failed at t = "), std::string::npos) << e.out;
  EXPECT_NE(e.out.find("status:\n    A completed\n    B failed"), std::string::npos) << e.out;
}

TEST(CliCompare, BadArgumentsAreOneLineAndWriteNothing) {
  const fs::path a = make_run("bad_a");
  const fs::path out = scratch("cli_compare", "bad_out");
  const fs::path empty = scratch("cli_compare", "bad_empty");
  fs::create_directories(empty);
  const fs::path no_csv = copy_run(a, "bad_no_csv");
  fs::remove(no_csv / "trajectory.csv");
  const std::string o = out.string();
  expect_one_line_error(pera({"compare", a.string(), "--out", o}), "needs two run folders");
  expect_one_line_error(pera({"compare", a.string(), a.string(), a.string()}),
                        "needs two run folders");
  expect_one_line_error(pera({"compare", a.string(), "/nonexistent/run", "--out", o}),
                        "/nonexistent/run is not a pera run folder");
  expect_one_line_error(pera({"compare", empty.string(), a.string(), "--out", o}),
                        "is not a pera run folder (it has no .pera-run)");
  expect_one_line_error(pera({"compare", a.string(), no_csv.string(), "--out", o}),
                        "trajectory.csv");
  for (const char* tol : {"-1", "abc", "nan", "1e-9x"}) {
    expect_one_line_error(pera({"compare", a.string(), a.string(), "--tolerance", tol}),
                          "--tolerance must be a number >= 0");
  }
  expect_one_line_error(pera({"compare", a.string(), a.string(), "--frobnicate"}),
                        "unknown option '--frobnicate'");
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliCompare, RunsThatCannotBeComparedAreRefused) {
  const fs::path a = make_run("refused_a");
  const std::string arms = std::string(PERA_SOURCE_DIR) + "/configs/arms/";
  const fs::path planar2 = make_run("refused_planar2", {}, arms + "planar2_hold.yaml");
  const fs::path planar3 = make_run("refused_planar3", {}, arms + "planar3_cartesian_circle.yaml");
  const fs::path decimated = make_run("refused_decimated", {"output.decimation=2"});
  const fs::path longer = make_run("refused_longer", {"duration=3"});
  const fs::path out = scratch("cli_compare", "refused_out");
  const std::string o = out.string();
  expect_one_line_error(pera({"compare", a.string(), planar2.string(), "--out", o}),
                        "different joint counts: A (" + a.string() +
                            ") is pera (shoulder_pitch, shoulder_yaw, elbow_pitch), 3 joints; B");
  // Three joints each, another arm.
  expect_one_line_error(pera({"compare", a.string(), planar3.string(), "--out", o}),
                        "different robots: A (" + a.string() +
                            ") is pera (shoulder_pitch, shoulder_yaw, elbow_pitch), B (" +
                            planar3.string() + ") is planar3 (shoulder, elbow, wrist)");
  expect_one_line_error(pera({"compare", a.string(), decimated.string(), "--out", o}),
                        "different tick grids: trajectory.csv line 3 is at t = 0.001 s in A, "
                        "0.002 s in B");
  expect_one_line_error(pera({"compare", a.string(), longer.string(), "--out", o}),
                        "different tick grids: A's scenario lasts 2 s, B's 3 s");
  EXPECT_FALSE(fs::exists(out));
}

// The paper's model is the PERA (its joints named as in pera.urdf): a model-plant run of it and
// the PERA URDF on Bullet are one robot, compared (their model mismatch: exit 4), not refused.
TEST(CliCompare, ThePaperModelAndThePeraUrdfAreOneRobot) {
  const fs::path paper = make_run("one_robot_paper");
  const fs::path bullet = make_run(
      "one_robot_bullet", {}, std::string(PERA_SOURCE_DIR) + "/configs/bullet_paper_model.yaml");
  const Ended e = pera({"compare", paper.string(), bullet.string()});
  EXPECT_EQ(e.exit_code, 4) << e.out << e.err;
  EXPECT_NE(e.out.find("robot pera (shoulder_pitch, shoulder_yaw, elbow_pitch); 2001 rows"),
            std::string::npos)
      << e.out;
}

TEST(CliCompare, AnOutThatCannotBeWrittenIsExit3) {
  const fs::path a = make_run("out_a");
  const fs::path file = scratch("cli_compare", "out_file");
  std::ofstream(file) << "a file, not a folder";
  // Under a regular file: the folder cannot be made.
  Ended e = pera({"compare", a.string(), a.string(), "--out", (file / "sub").string()});
  EXPECT_EQ(e.exit_code, 3) << e.err;
  EXPECT_EQ(e.err.rfind("pera: compare: --out ", 0), 0u) << e.err;
  EXPECT_EQ(std::count(e.err.begin(), e.err.end(), '\n'), 1) << e.err;
  // A user's folder: refused and left as it was.
  const fs::path users = scratch("cli_compare", "out_users");
  fs::create_directories(users);
  std::ofstream(users / "thesis.tex") << "mine";
  e = pera({"compare", a.string(), a.string(), "--out", users.string()});
  EXPECT_EQ(e.exit_code, 3) << e.err;
  EXPECT_FALSE(fs::exists(users / "compare.yaml"));
  // A previous comparison's figures/ turned into a symlink: never written through.
  const fs::path linked = scratch("cli_compare", "out_linked");
  const fs::path outside = scratch("cli_compare", "out_outside");
  fs::create_directories(outside);
  ASSERT_EQ(pera({"compare", a.string(), a.string(), "--out", linked.string()}).exit_code, 0);
  fs::remove_all(linked / "figures");
  fs::create_directory_symlink(outside, linked / "figures");
  e = pera({"compare", a.string(), a.string(), "--out", linked.string()});
  EXPECT_EQ(e.exit_code, 3) << e.err;
  EXPECT_NE(e.err.find("symlink"), std::string::npos) << e.err;
  EXPECT_TRUE(fs::is_empty(outside));
  // A full disk (RLIMIT_FSIZE of 1 kB: the folder's marker fits, compare.yaml does not).
  const fs::path full = scratch("cli_compare", "out_full");
  testing::ChildOptions small;
  small.file_size_limit = 1024;
  e = pera({"compare", a.string(), a.string(), "--out", full.string()}, small);
  EXPECT_EQ(e.exit_code, 3) << e.err;
  EXPECT_FALSE(fs::exists(full / "compare.yaml"));
}

TEST(CliCompare, HelpGivesTheUsageAndTheExitCodes) {
  const Ended e = pera({"compare", "--help"});
  EXPECT_EQ(e.exit_code, 0);
  EXPECT_NE(e.out.find("pera compare RUN_A RUN_B [--out DIR] [--tolerance RAD]"), std::string::npos)
      << e.out;
  EXPECT_NE(e.out.find("4 the runs differ"), std::string::npos) << e.out;
  const Ended main_help = pera({"--help"});
  EXPECT_NE(main_help.out.find("pera compare RUN_A RUN_B"), std::string::npos);
}

}  // namespace
}  // namespace pera::tests
