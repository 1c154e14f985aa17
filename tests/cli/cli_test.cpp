// The pera command as a user meets it: exit codes, one-line errors, no output left behind by a
// bad scenario, and the run folder of a good one.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "pera/scenario/scenario_schema.hpp"

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int exit_code;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(PERA_TEST_OUTPUT_DIR) / "cli" / name;
  fs::remove_all(p);
  fs::create_directories(p.parent_path());
  return p;
}

Outcome run_pera(const std::string& args, const std::string& tag) {
  const fs::path dir = scratch(tag + ".streams");
  fs::create_directories(dir);
  const std::string cmd = std::string(PERA_BINARY) + " " + args + " >" + (dir / "out").string() +
                          " 2>" + (dir / "err").string() + " </dev/null";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "out"), slurp(dir / "err")};
}

std::string first_line(const std::string& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line.substr(std::string("# expect: ").size());
}

TEST(Cli, BadScenariosFailWithOneLineAndLeaveNoFolder) {
  const fs::path bad = fs::path(PERA_SOURCE_DIR) / "tests/scenarios/bad";
  int count = 0;
  for (const auto& e : fs::directory_iterator(bad)) {
    const fs::path out = scratch("bad_" + e.path().stem().string());
    const Outcome o = run_pera("run " + e.path().string() + " --out " + out.string(),
                               "bad_" + e.path().stem().string());
    EXPECT_EQ(o.exit_code, 1) << e.path();
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    EXPECT_EQ(o.err.rfind("pera: ", 0), 0u) << o.err;
    EXPECT_NE(o.err.find(first_line(e.path().string())), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(out)) << out;
    ++count;
  }
  EXPECT_GE(count, 15);
}

TEST(Cli, HelpAndUsageErrors) {
  Outcome o = run_pera("--help", "help");
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_NE(o.out.find("pera run SCENARIO.yaml"), std::string::npos);
  o = run_pera("run --help", "run_help");
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_NE(o.out.find("--set key.path=value"), std::string::npos);
  o = run_pera("", "no_command");
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(o.err.find("no command"), std::string::npos);
  o = run_pera("fly configs/paper_simulation.yaml", "bad_command");
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(o.err.find("unknown command 'fly'"), std::string::npos);
  o = run_pera("run configs/paper_simulation.yaml --sett x=1", "bad_option");
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(o.err.find("unknown option '--sett'"), std::string::npos);
  o = run_pera("run configs/paper_simulation.yaml --set controller.alpha=[1,2]", "bad_set");
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(o.err.find("--set controller.alpha=[1,2]: controller.alpha:"), std::string::npos);
}

TEST(Cli, RunWritesTheFourFilesCompletely) {
  const fs::path out = scratch("short_run");
  const Outcome o = run_pera(
      "run configs/paper_simulation.yaml --set duration=2 --set metrics.settle_time=1 --out " +
          out.string(),
      "short_run");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  for (const char* f : {"trajectory.csv", "summary.yaml", "timing.yaml", "scenario.yaml"}) {
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  }
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_NE(e.path().extension(), ".tmp") << "temporary file left: " << e.path();
  }
  const std::string csv = slurp(out / "trajectory.csv");
  EXPECT_EQ(csv.rfind("t_s,q1_rad,q2_rad,q3_rad,", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2001);  // header + 1 ms rows, 0..2 s
  EXPECT_NE(slurp(out / "summary.yaml").find("status: completed"), std::string::npos);
  // The scenario as run holds the override.
  EXPECT_NE(slurp(out / "scenario.yaml").find("duration: 2"), std::string::npos);
}

// pera check: valid, with the cost of the run; nothing is written.
TEST(Cli, CheckPrintsTheCostOfTheRun) {
  const fs::path out = scratch("check_cost");
  const Outcome o = run_pera(
      "check configs/paper_simulation.yaml --set duration=2 --set "
      "metrics.settle_time=1 --out " +
          out.string(),
      "check_cost");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  for (const char* line :
       {"configs/paper_simulation.yaml: valid\n", "  ticks:          2001 of 0.001 s over 2 s",
        "  plant:          2000 RK4 steps, 1 a tick", "  controller:     [1, 1, 1] x_c substeps",
        "  recorded:       2001 rows of 32 values, every 1 tick", "  trajectory.csv: about ",
        "  snapshots:      2 (budget.max_pictures 1000)",
        "  memory:         at most 32.3 kB of rows kept for the snapshots"}) {
    EXPECT_NE(o.out.find(line), std::string::npos) << line << "\n" << o.out;
  }
  EXPECT_FALSE(fs::exists(out));
}

// pera check --keys is the schema as a user reads it: every key once, a key's type, range, unit
// and default on its line, its help below; a prefix narrows it; an unknown key is exit 1.
TEST(Cli, CheckKeysListsTheSchema) {
  const Outcome all = run_pera("check --keys", "keys_all");
  ASSERT_EQ(all.exit_code, 0) << all.err;
  std::size_t blocks = 0;
  for (std::size_t at = all.out.find("\n    "); at != std::string::npos;
       at = all.out.find("\n    ", at + 1)) {
    ++blocks;
  }
  EXPECT_EQ(blocks, pera::scenario::scenario_keys().size());
  for (const pera::scenario::ScenarioKey& k : pera::scenario::scenario_keys()) {
    EXPECT_NE(all.out.find(k.path + "  ("), std::string::npos) << k.path;
    EXPECT_NE(all.out.find("\n    " + k.help + "\n"), std::string::npos) << k.path;
  }
  const Outcome alpha = run_pera("check --keys controller.alpha", "keys_alpha");
  ASSERT_EQ(alpha.exit_code, 0) << alpha.err;
  EXPECT_EQ(alpha.out.substr(0, alpha.out.find('\n')),
            "controller.alpha  (numbers, one per joint, > 0 [N m])  default: required, unless "
            "`gains: auto`");
  const Outcome sensors = run_pera("check --keys plant.sensors", "keys_sensors");
  ASSERT_EQ(sensors.exit_code, 0) << sensors.err;
  EXPECT_NE(sensors.out.find("plant.sensors.delay_ticks  (whole number, 0..1000)  default: 0\n"),
            std::string::npos)
      << sensors.out;
  EXPECT_EQ(sensors.out.find("plant.substep"), std::string::npos) << "outside the prefix";
  const Outcome unknown = run_pera("check --keys controller.alph", "keys_unknown");
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_EQ(unknown.err,
            "pera: no scenario key 'controller.alph' (pera check --keys lists them all)\n");
  EXPECT_EQ(run_pera("run --keys", "keys_run").exit_code, 1);
}

// What an error echoes is the user's text (a command name, a file name, an option's value) and
// may hold a line break or an escape sequence: every error is still one printable line, the
// control characters written as \xNN (print_error, cli/src/error_line.hpp).
TEST(Cli, EveryErrorIsOnePrintableLine) {
  const std::pair<std::string, std::string> cases[] = {
      {"'ru\nn'",
       "pera: unknown command 'ru\\x0an' (expected run, check, render, sweep, tune or "
       "compare; see pera --help)\n"},
      {"run 'a\nb\x1b[2J.yaml'", "pera: a\\x0ab\\x1b[2J.yaml: cannot open the scenario file\n"},
      {"sweep x.yaml --shard '1\n/2'",
       "pera: sweep: --shard needs K/N with 0 <= K < N (not "
       "'1\\x0a/2')\n"},
      {"render 'no\rsuch'", ""},
      {"tune 't\t.yaml' --out 'o\n'", ""},
  };
  int i = 0;
  for (const auto& [args, expected] : cases) {
    const Outcome o = run_pera(args, "one_line_" + std::to_string(i++));
    EXPECT_NE(o.exit_code, 0) << args;
    ASSERT_FALSE(o.err.empty()) << args;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << args << ": " << o.err;
    for (const char c : o.err.substr(0, o.err.size() - 1)) {
      EXPECT_TRUE(c >= 0x20 && c != 0x7f) << args << ": a control character in " << o.err;
    }
    if (!expected.empty()) {
      EXPECT_EQ(o.err, expected) << args;
    }
  }
}

// A numerically hopeless set-up: enormous gains, no torque limit to speak of, and one RK4 step of
// 50 ms per period. It must stop with exit code 2, say when, and keep what it recorded.
TEST(Cli, DivergenceStopsTheRunAndKeepsTheRecording) {
  const fs::path out = scratch("diverge");
  const Outcome o = run_pera(
      "run configs/paper_simulation.yaml --set control_period=0.05 --set plant.substep=0.05 "
      "--set controller.alpha=[1e6,1e6,1e6] --set controller.beta=[1e3,1e3,1e3] "
      "--set torque_limits=[1e9,1e9,1e9] --out " +
          out.string(),
      "diverge");
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_NE(o.err.find("run stopped at t = "), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("diverged"), std::string::npos) << o.err;
  const std::string summary = slurp(out / "summary.yaml");
  EXPECT_NE(summary.find("status: failed"), std::string::npos) << summary;
  EXPECT_NE(summary.find("failure_time_s: "), std::string::npos);
  const std::string csv = slurp(out / "trajectory.csv");
  EXPECT_GE(std::count(csv.begin(), csv.end(), '\n'), 2);  // header and at least the first tick
}

}  // namespace
