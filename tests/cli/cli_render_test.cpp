// `pera render` on run folders that are not what a run left (a trajectory.csv edited, cut or
// from another run, a scenario that does not match) and on requests that would never end: each
// is refused before anything is drawn, in one line naming the file and line, with exit code 1
// (bad input; 3 is for pictures that could not be written), and the folder is left as it was.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "test_files.hpp"

namespace {

namespace fs = std::filesystem;
using pera::tests::testing::slurp;

struct Outcome {
  int exit_code;
  std::string out, err;
};

fs::path scratch(const std::string& name) {
  return pera::tests::testing::scratch("cli_render", name);
}

// The pera command with `args`, its streams in files named by this process and a counter (ctest
// runs the tests of this file as parallel processes).
Outcome run_pera(const std::string& args) {
  static int counter = 0;
  const fs::path streams = fs::path(PERA_TEST_OUTPUT_DIR) / "cli_render" /
                           ("streams" + std::to_string(getpid()) + "_" + std::to_string(++counter));
  fs::create_directories(streams);
  const std::string cmd = std::string(PERA_BINARY) + " " + args + " >" +
                          (streams / "out").string() + " 2>" + (streams / "err").string() +
                          " </dev/null";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(streams / "out"),
          slurp(streams / "err")};
}

// A 2 s run of the paper simulation without pictures (rows every 1 ms: t_s = (line - 2) ms).
fs::path run_folder(const std::string& name) {
  const fs::path out = scratch(name);
  const Outcome o = run_pera(
      "run configs/paper_simulation.yaml --out " + out.string() +
      " --set duration=2 --set metrics.settle_time=1 --quiet --set output.snapshots.final=false "
      "--set output.figures=false --set output.snapshots.width=64 --set "
      "output.snapshots.height=48");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  return out;
}

using Lines = std::vector<std::string>;

Lines read_lines(const fs::path& file) {
  Lines lines;
  std::istringstream in(slurp(file));
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

void write_lines(const fs::path& file, const Lines& lines) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  for (const std::string& l : lines) out << l << '\n';
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::istringstream in(line);
  for (std::string c; std::getline(in, c, ',');) cells.push_back(c);
  return cells;
}

std::string join(const std::vector<std::string>& cells) {
  std::string s;
  for (std::size_t i = 0; i < cells.size(); ++i) s += (i ? "," : "") + cells[i];
  return s;
}

// Sets the cell of `column` on line `line` (1-based, as the messages count) to `value`.
void set_cell(Lines& lines, std::size_t line, const std::string& column, const std::string& value) {
  const std::vector<std::string> header = split(lines[0]);
  const auto c =
      static_cast<std::size_t>(std::find(header.begin(), header.end(), column) - header.begin());
  ASSERT_LT(c, header.size()) << column;
  std::vector<std::string> cells = split(lines[line - 1]);
  cells[c] = value;
  lines[line - 1] = join(cells);
}

// Removes `column` from the header and every row.
void drop_column(Lines& lines, const std::string& column) {
  const std::vector<std::string> header = split(lines[0]);
  const auto c =
      static_cast<std::size_t>(std::find(header.begin(), header.end(), column) - header.begin());
  ASSERT_LT(c, header.size()) << column;
  for (std::string& l : lines) {
    std::vector<std::string> cells = split(l);
    cells.erase(cells.begin() + static_cast<long>(c));
    l = join(cells);
  }
}

// `pera render <folder> <args>` must refuse with exit 1 in one line holding `expected`, and
// leave the folder's manifest as it was and no pictures.
void expect_refused(const fs::path& folder, const std::string& args, const std::string& expected) {
  const std::string manifest = slurp(folder / ".pera-run");
  const Outcome o = run_pera("render " + folder.string() + " " + args);
  EXPECT_EQ(o.exit_code, 1) << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  EXPECT_EQ(o.err.rfind("pera: render: ", 0), 0u) << o.err;
  EXPECT_NE(o.err.find(expected), std::string::npos) << o.err;
  EXPECT_EQ(slurp(folder / ".pera-run"), manifest);
  EXPECT_FALSE(fs::exists(folder / "frames"));
  EXPECT_FALSE(fs::exists(folder / "snapshots"));
}

// One run folder, then each edit of its trajectory.csv on a fresh copy of it.
void expect_edit_refused(const std::string& name, const std::function<void(Lines&)>& edit,
                         const std::string& expected, const std::string& args = "--at 1") {
  // Named by this process: ctest runs the tests of this file as parallel processes, and one
  // must not remake the folder another is copying.
  static const fs::path original = run_folder("original" + std::to_string(getpid()));
  const fs::path folder = scratch(name);
  fs::copy(original, folder, fs::copy_options::recursive);
  Lines lines = read_lines(folder / "trajectory.csv");
  ASSERT_EQ(lines.size(), 2002u);  // the header and 2001 rows
  edit(lines);
  write_lines(folder / "trajectory.csv", lines);
  expect_refused(folder, args, (folder / "trajectory.csv").string() + expected);
}

// A run with output.lyapunov: false has no H_J column: the renderer draws it like any other run
// (only the time, q, q_d and e columns are drawn).
TEST(CliRender, ARunWithoutTheLyapunovFunctionRenders) {
  const fs::path out = scratch("no_lyapunov");
  const Outcome run = run_pera("run configs/paper_simulation.yaml --out " + out.string() +
                               " --set duration=2 --set metrics.settle_time=1 --quiet"
                               " --set output.lyapunov=false --set output.snapshots.final=false"
                               " --set output.figures=false --set output.snapshots.width=64"
                               " --set output.snapshots.height=48");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Lines lines = read_lines(out / "trajectory.csv");
  ASSERT_EQ(lines.size(), 2002u);
  EXPECT_EQ(split(lines[0]).back(), "clamped3_flag");
  EXPECT_EQ(split(lines[1]).size(), split(lines[0]).size());
  EXPECT_NE(slurp(out / "summary.yaml").find("\nlyapunov: null"), std::string::npos);
  const Outcome render = run_pera("render " + out.string() + " --at 1");
  EXPECT_EQ(render.exit_code, 0) << render.err;
  bool drawn = false;
  for (const auto& e : fs::directory_iterator(out / "snapshots")) {
    drawn = drawn || e.path().extension() == ".png";
  }
  EXPECT_TRUE(drawn);
}

// The same run recorded as trajectory.csv and as trajectory.npy (output.format): `pera render`
// draws the same pictures from either, byte for byte; and with only the columns the pictures
// read (output.columns: [q, q_d, e]) the same again.
TEST(CliRender, TheSamePicturesFromCsvAndFromNpy) {
  std::map<std::string, std::string> first;  // picture -> bytes, of the CSV run
  for (const char* variant : {"csv", "npy", "npy_columns"}) {
    const fs::path out = scratch(std::string("format_") + variant);
    std::string set = std::string(" --set output.format=") + (variant[0] == 'c' ? "csv" : "npy");
    if (std::string(variant) == "npy_columns") set += " --set output.columns=[q,q_d,e]";
    const Outcome run =
        run_pera("run configs/paper_simulation.yaml --out " + out.string() +
                 " --set duration=2 --set metrics.settle_time=1 --quiet" + set +
                 " --set output.snapshots.final=false --set output.figures=false"
                 " --set output.snapshots.width=64 --set output.snapshots.height=48");
    ASSERT_EQ(run.exit_code, 0) << variant << ": " << run.err;
    EXPECT_EQ(fs::exists(out / "trajectory.npy"), variant[0] == 'n') << variant;
    EXPECT_EQ(fs::exists(out / "trajectory.csv"), variant[0] == 'c') << variant;
    const Outcome render = run_pera("render " + out.string() + " --at 1.5");
    ASSERT_EQ(render.exit_code, 0) << variant << ": " << render.err;
    std::map<std::string, std::string> pictures;
    for (const auto& e : fs::directory_iterator(out / "snapshots")) {
      pictures[e.path().filename().string()] = slurp(e.path());
    }
    ASSERT_FALSE(pictures.empty()) << variant;
    if (first.empty()) {
      first = pictures;
    } else {
      EXPECT_TRUE(pictures == first) << variant << ": other pictures than from trajectory.csv";
    }
  }
}

// Was exit 3 ("pictures not written") with the table's own message; the renderer needs each
// joint's q, q_d and e, and the time.
TEST(CliRender, AMissingColumnIsNamed) {
  expect_edit_refused(
      "no_q2", [](Lines& l) { drop_column(l, "q2_rad"); },
      ":1: no column q2_rad (the scenario's robot 'pera' has 3 joints)");
  expect_edit_refused(
      "no_q_d3", [](Lines& l) { drop_column(l, "q_d3_rad"); },
      ":1: no column q_d3_rad (the scenario's robot 'pera' has 3 joints)");
  expect_edit_refused(
      "no_t", [](Lines& l) { drop_column(l, "t_s"); }, ":1: no t_s column");
}

TEST(CliRender, ColumnsMatchTheRobotsJointsAndAreNamedOnce) {
  expect_edit_refused(
      "q4",
      [](Lines& l) {
        l[0] += ",q4_rad";
        for (std::size_t i = 1; i < l.size(); ++i) l[i] += ",0";
      },
      ":1: column 33 (q4_rad) is a joint angle, but the scenario's robot 'pera' has 3 joints");
  expect_edit_refused(
      "twice", [](Lines& l) { l[0].replace(l[0].find("q_meas1_rad"), 11, "q1_rad"); },
      ":1: column 5 (q1_rad) repeats column 2");
}

TEST(CliRender, NonFiniteNumbersAreRefusedWhereverTheyAre) {
  // q2 feeds the pictures; u2 does not, but a nan there is still not a run's file.
  expect_edit_refused(
      "nan_q2", [](Lines& l) { set_cell(l, 100, "q2_rad", "nan"); },
      ":100: column 3 (q2_rad) is nan, not a finite number");
  expect_edit_refused(
      "inf_u2", [](Lines& l) { set_cell(l, 1500, "u2_Nm", "-inf"); },
      ":1500: column 24 (u2_Nm) is -inf, not a finite number");
}

TEST(CliRender, TimeMustIncreaseRowByRow) {
  // Line 10 holds t = 8 ms; a repeat of line 9's 7 ms, then lines 20 and 21 swapped (the times
  // as the run wrote them, k * 1e-3: 18 * 1e-3 is 0.018000000000000002).
  expect_edit_refused(
      "repeat", [](Lines& l) { set_cell(l, 10, "t_s", "0.007"); },
      ":10: t_s = 0.007 s does not come after 0.007 s of line 9");
  expect_edit_refused(
      "swapped", [](Lines& l) { std::swap(l[19], l[20]); },
      ":21: t_s = 0.018000000000000002 s does not come after 0.019 s of line 20");
}

TEST(CliRender, TimesBeyondTheScenariosDurationAreNotThisRun) {
  // The last row (line 2002) moved to 1e7 s: as a frame sequence at 1000 a second, 1e10
  // frames; the previous version started writing them.
  expect_edit_refused(
      "late", [](Lines& l) { set_cell(l, 2002, "t_s", "1e7"); },
      ":2002: t_s = 1e+07 s, after the scenario's duration (2 s)", "--frames 1000");
}

TEST(CliRender, ATrajectoryTooLargeOrNotAFileIsNotRead) {
  const fs::path folder = run_folder("too_large");
  // Sparse: one byte over the documented 1 GiB costs no disk, and is refused from its size.
  fs::resize_file(folder / "trajectory.csv", (std::uintmax_t{1} << 30) + 1);
  expect_refused(folder, "",
                 "trajectory.csv: 1073741825 bytes, more than the 1073741824 a trajectory may "
                 "have to be read back (record fewer rows: output.decimation)");
  fs::remove(folder / "trajectory.csv");
  fs::create_symlink("/dev/zero", folder / "trajectory.csv");
  expect_refused(folder, "", "trajectory.csv: is not a regular file");
}

// The frame count is computed before rendering and held to a budget that --max-frames raises.
TEST(CliRender, AFrameSequenceOverTheBudgetIsRefused) {
  const fs::path folder = run_folder("budget");
  // 0..2 s at 5 frames a second: 11 frames.
  expect_refused(folder, "--frames 5 --max-frames 10",
                 "--frames 5 over 0..2 s is 11 frames, more than the 10 allowed (raise the limit "
                 "on purpose with --max-frames 11)");
  const Outcome o = run_pera("render " + folder.string() + " --frames 5 --max-frames 11");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_TRUE(fs::is_regular_file(folder / "frames/frame_00010.png"));
  EXPECT_FALSE(fs::exists(folder / "frames/frame_00011.png"));

  for (const char* bad : {"0", "-3", "1e3", "1000001", "ten"}) {
    expect_refused(
        run_folder("budget_args"), std::string("--frames 5 --max-frames ") + bad,
        std::string("--max-frames expects a whole number in 1..1000000, not '") + bad + "'");
  }
  expect_refused(run_folder("budget_alone"), "--max-frames 5", "--max-frames goes with --frames");
}

// The brief's case: a run whose last time is 1e7 s (a scenario of 1e7 s at a 1 s period; the
// folder is made by hand, simulating it would take hours). --frames 1 would be 1e7 + 1 frames:
// refused by the default budget, and above what --max-frames may allow.
TEST(CliRender, ALongRunAsAFrameSequenceIsRefusedByDefault) {
  const fs::path folder = run_folder("long");
  std::string scenario = slurp(folder / "scenario.yaml");
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"duration: 2\n", "duration: 10000000\n"},
        {"control_period: 1.0e-3\n", "control_period: 1\n"}}) {
    const std::size_t at = scenario.find(from);
    ASSERT_NE(at, std::string::npos) << from << " in " << scenario;
    scenario.replace(at, from.size(), to);
  }
  std::ofstream(folder / "scenario.yaml", std::ios::trunc) << scenario;
  Lines lines = read_lines(folder / "trajectory.csv");
  lines.push_back(lines.back());
  set_cell(lines, lines.size(), "t_s", "1e7");
  write_lines(folder / "trajectory.csv", lines);
  expect_refused(folder, "--frames 1",
                 "--frames 1 over 0..1e+07 s is 10000001 frames, more than the 100000 allowed "
                 "(at most 1000000 with --max-frames: ask for fewer frames a second)");
  // 1e7 s at one frame every 1e5 s would be 101 frames; at 0.01 a second 100001, just over.
  expect_refused(folder, "--frames 0.01",
                 "is 100001 frames, more than the 100000 allowed (raise the limit on purpose with "
                 "--max-frames 100001)");
}

TEST(CliRender, HelpStatesTheLimits) {
  const Outcome o = run_pera("render --help");
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_NE(o.out.find("--max-frames N"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("default 100000, at most 1000000"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("at most 1 GiB"), std::string::npos) << o.out;
}

}  // namespace
