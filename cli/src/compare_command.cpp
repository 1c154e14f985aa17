#include "compare_command.hpp"

#include <charconv>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>

#include "error_line.hpp"
#include "exit_codes.hpp"
#include "pera/common/atomic_file.hpp"
#include "pera/common/printable_text.hpp"
#include "pera/studies/compare_report.hpp"
#include "pera/studies/run_comparison.hpp"

namespace pera::cli {
namespace {

constexpr const char* kHelp =
    R"(pera compare: two run folders of the same robot, joint by joint

Usage:
  pera compare RUN_A RUN_B [--out DIR] [--tolerance RAD]

Reads both run folders (nothing is simulated) and prints, per joint, the largest |q_A - q_B|
(ground-truth joint angles) and when it happens, the first time it exceeds the tolerance, and
the two summaries side by side (errors, commands, clamps, certificate, the loop's timing). A run
that stopped early (failed, interrupted) is compared up to where it stopped. The runs must be of
the same robot (the plant's URDF robot name and joint names; the paper's model is the PERA),
the same number of joints and the same tick grid (scenario duration, recorded row times); the
engine, gains, sensors and code version may differ. See docs/compare.md.

Options:
  --out DIR        also write DIR/compare.yaml and DIR/figures/compare_errors.png (both runs'
                   errors overlaid, and |q_A - q_B|); DIR must be new, empty or a previous
                   comparison's (its outputs are replaced)
  --tolerance RAD  the largest |q_A - q_B| that counts as the same run (default 1e-9)
  -h, --help       this text

Exit codes: 0 the runs agree (within the tolerance on every joint at every compared row, and the
same rows); 1 bad arguments, not a run folder, or runs of different robots, joint counts or tick
grids; 3 --out cannot be used or written; 4 the runs differ (beyond the tolerance, or one
stopped before the other): a regression check against a stored run.
)";

struct CompareArgs {
  std::vector<std::string> runs;
  std::optional<std::string> out;
  double tolerance = 1e-9;
};

// Returns "" when the arguments are usable, else the error.
std::string parse(const std::vector<std::string>& args, CompareArgs& a, bool& help) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& s = args[i];
    auto value = [&](const std::string& name) -> std::optional<std::string> {
      if (s.rfind(name + "=", 0) == 0) return s.substr(name.size() + 1);
      if (s == name && i + 1 < args.size()) return args[++i];
      return std::nullopt;
    };
    if (s == "--help" || s == "-h") {
      help = true;
    } else if (s == "--out" || s.rfind("--out=", 0) == 0) {
      a.out = value("--out");
      if (!a.out || a.out->empty()) return "--out needs a folder";
    } else if (s == "--tolerance" || s.rfind("--tolerance=", 0) == 0) {
      const std::optional<std::string> t = value("--tolerance");
      if (!t) return "--tolerance needs a value in rad";
      const auto r = std::from_chars(t->data(), t->data() + t->size(), a.tolerance);
      if (r.ec != std::errc() || r.ptr != t->data() + t->size() || !(a.tolerance >= 0.0) ||
          a.tolerance > 1e300) {
        return "--tolerance must be a number >= 0 in rad (not '" + *t + "')";
      }
    } else if (!s.empty() && s[0] == '-') {
      return "unknown option '" + s + "' (see pera compare --help)";
    } else {
      a.runs.push_back(s);
    }
  }
  if (!help && a.runs.size() != 2) {
    return "needs two run folders, RUN_A and RUN_B (got " + std::to_string(a.runs.size()) +
           "; see pera compare --help)";
  }
  return {};
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// With --out: the folder claimed and written; the exit code of that part (kOk or kOutputError).
int write_outputs(const CompareArgs& args, const studies::ComparedRun& a,
                  const studies::ComparedRun& b, const studies::RunComparison& c) {
  try {
    const io::StudyFolder folder = studies::claim_compare_folder(*args.out, a, b);
    for (const std::string& line : studies::write_compare_outputs(folder, a, b, c)) {
      std::cout << common::without_control_characters(line) << "\n";
    }
  } catch (const std::exception& e) {
    // A folder that cannot be used (someone else's, not creatable, a symlinked figures/) or a
    // file that cannot be written: the comparison was made, its outputs are not there.
    print_error("compare: --out ", *args.out, ": ", e.what());
    return kOutputError;
  }
  return kOk;
}

}  // namespace

int compare_command(const std::vector<std::string>& args) {
  CompareArgs a;
  bool help = false;
  if (const std::string error = parse(args, a, help); !error.empty()) {
    print_error("compare: ", error);
    return kBadInput;
  }
  if (help) {
    std::cout << kHelp;
    return kOk;
  }
  const auto start = std::chrono::steady_clock::now();
  std::optional<studies::ComparedRun> run_a, run_b;
  std::optional<studies::RunComparison> c;
  double read_s = 0.0;
  try {
    run_a.emplace(studies::read_compared_run(a.runs[0]));
    run_b.emplace(studies::read_compared_run(a.runs[1]));
    read_s = seconds_since(start);
    c.emplace(studies::compare_runs(*run_a, *run_b, a.tolerance));
  } catch (const studies::ComparisonError& e) {
    print_error("compare: ", e.what());
    return kBadInput;
  }
  const double total_s = seconds_since(start);
  for (const std::string& line : studies::compare_report_lines(*run_a, *run_b, *c)) {
    std::cout << common::without_control_characters(line) << "\n";
  }
  char cost[160];
  std::snprintf(cost, sizeof cost,
                "compared in %.3f s (reading both folders %.3f s, the difference %.2f ms)", total_s,
                read_s, 1e3 * (total_s - read_s));
  std::cout << cost << "\n";
  if (a.out) {
    if (const int code = write_outputs(a, *run_a, *run_b, *c); code != kOk) return code;
  }
  return c->agree() ? kOk : kRunsDiffer;
}

}  // namespace pera::cli
