#include "sweep_command.hpp"

#include <atomic>
#include <charconv>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "error_line.hpp"
#include "exit_codes.hpp"
#include "pera/common/atomic_file.hpp"
#include "pera/io/study_folder.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/studies/sweep.hpp"
#include "stop_signal.hpp"

namespace pera::cli {
namespace {

constexpr const char* kHelp =
    R"(pera sweep: run a scenario over a grid or random draws of its parameters

Usage:
  pera sweep SWEEP.yaml [--out DIR] [--threads N] [--shard K/N] [--quiet]
  pera sweep merge SHARD_DIR... --out DIR

A sweep file names a base scenario and the parameters to vary (any scenario key path, as for
--set): `values: [...]` (a grid; several parameters make the product), or `uniform: [lo, hi]`,
`log_uniform: [lo, hi]`, `normal: [mean, sd]` with `samples: N` and `seed`. See the README's
"Sweeps" section.

Options:
  --out DIR       the sweep folder (default: sweeps/<sweep file name>); a rerun into it resumes
  --threads N     runs in parallel (default: every core)
  --shard K/N     run only the runs i with i % N == K (K = 0..N-1, e.g. SLURM_ARRAY_TASK_ID) into
                  a shard folder; `pera sweep merge` joins the shards
  --quiet         no progress

DIR holds runs.csv (a row a run: parameters, status, the summary's metrics), summary.yaml (runs
that passed, the worst run), worst.yaml (a scenario that reruns the worst run) and plots/.

Exit codes: 0 done, 1 bad sweep file or folder (a bad record included), 3 outputs not written,
130/143 interrupted (the runs done are kept: rerun to resume).
)";

bool parse_count(const std::string& s, long& out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

int merge_command(const std::vector<std::string>& args) {
  std::vector<std::string> shards;
  std::optional<std::string> out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--help" || args[i] == "-h") {
      std::cout << kHelp;
      return kOk;
    } else if (args[i] == "--out" && i + 1 < args.size()) {
      out = args[++i];
    } else if (args[i].rfind("--", 0) == 0) {
      print_error("sweep merge: unknown option '", args[i], "'");
      return kBadInput;
    } else {
      shards.push_back(args[i]);
    }
  }
  if (shards.empty() || !out || out->empty()) {
    print_error("sweep merge: needs shard folders and --out DIR (see pera sweep --help)");
    return kBadInput;
  }
  studies::SweepSpec spec;
  std::optional<io::StudyFolder> folder;
  try {
    spec = studies::load_sweep(studies::sweep_file_of(shards.front()));
    folder.emplace(studies::merge_records(spec, shards, *out));
  } catch (const common::OutputError& e) {
    print_error("sweep merge: the records could not be copied: ", e.what());
    return kOutputError;
  } catch (const std::exception& e) {
    print_error("sweep merge: ", e.what());
    return kBadInput;
  }
  try {
    for (const std::string& line :
         studies::write_sweep_outputs(spec, studies::collect_records(spec, {*out}), *out)) {
      std::cout << line << "\n";
    }
  } catch (const std::exception& e) {
    print_error("sweep merge: the outputs could not be written: ", e.what());
    return kOutputError;
  }
  return kOk;
}

// What the command line asks for (a sweep, not a merge).
struct SweepArgs {
  std::string file;
  std::optional<std::string> out;
  studies::SweepOptions options;
};

// --shard K/N into options; false when it is not that.
bool parse_shard(const std::string& v, studies::SweepOptions& options) {
  const auto slash = v.find('/');
  return slash != std::string::npos && parse_count(v.substr(0, slash), options.shard) &&
         parse_count(v.substr(slash + 1), options.shards) && options.shards >= 1 &&
         options.shard >= 0 && options.shard < options.shards;
}

// The arguments into s; an exit code when the command ends here (--help, or an error said on
// stderr), nullopt when it goes on.
std::optional<int> parse_args(const std::vector<std::string>& args, SweepArgs& s) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool has_value = i + 1 < args.size();
    if (a == "--help" || a == "-h") {
      std::cout << kHelp;
      return kOk;
    } else if (a == "--quiet") {
      s.options.quiet = true;
    } else if (a == "--out" && has_value) {
      s.out = args[++i];
    } else if (a == "--threads" && has_value) {
      long n = 0;
      if (!parse_count(args[++i], n) || n < 1 || n > 1024) {
        print_error("sweep: --threads needs a number in 1..1024");
        return kBadInput;
      }
      s.options.threads = static_cast<int>(n);
    } else if (a == "--shard" && has_value) {
      const std::string v = args[++i];
      if (!parse_shard(v, s.options)) {
        print_error("sweep: --shard needs K/N with 0 <= K < N (not '", v, "')");
        return kBadInput;
      }
    } else if (a.rfind("--", 0) == 0) {
      print_error("sweep: unknown option '", a, "' (see pera sweep --help)");
      return kBadInput;
    } else if (s.file.empty()) {
      s.file = a;
    } else {
      print_error("sweep: one sweep file only (got '", s.file, "' and '", a, "')");
      return kBadInput;
    }
  }
  if (s.file.empty()) {
    print_error("sweep: no sweep file given (see pera sweep --help)");
    return kBadInput;
  }
  if (s.out && s.out->empty()) {
    print_error("sweep: --out needs a folder, not an empty string");
    return kBadInput;
  }
  return std::nullopt;
}

// runs.csv, summary.yaml, worst.yaml and plots/ of a whole (unsharded) sweep, and what to say.
int write_outputs(const studies::SweepSpec& spec, const studies::SweepProgress& progress,
                  const std::string& dir, const studies::SweepOptions& options) {
  try {
    const auto lines =
        studies::write_sweep_outputs(spec, studies::collect_records(spec, {dir}), dir);
    if (!options.quiet) {
      const long ran = progress.done - progress.resumed;
      char line[160];
      std::snprintf(line, sizeof line, "%ld runs in %.2f s (%.1f runs/s on %d threads)", ran,
                    progress.wall_s, progress.wall_s > 0 ? ran / progress.wall_s : 0.0,
                    progress.threads);
      std::cout << line;
      if (progress.resumed > 0) std::cout << "; " << progress.resumed << " found from before";
      std::cout << "\n";
      for (const std::string& l : lines) std::cout << l << "\n";
    }
  } catch (const studies::SweepError& e) {
    // A record that is missing or bad: the folder, not the disk (the message says the way out).
    print_error("sweep: ", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    print_error("sweep: the outputs could not be written: ", e.what());
    return kOutputError;
  }
  return kOk;
}

}  // namespace

int sweep_command(const std::vector<std::string>& args) {
  if (!args.empty() && args[0] == "merge") {
    return merge_command(std::vector<std::string>(args.begin() + 1, args.end()));
  }
  SweepArgs s;
  if (const std::optional<int> done = parse_args(args, s)) return *done;
  studies::SweepOptions& options = s.options;
  // From here a signal stops the sweep: checking a large grid's points is long work too.
  install_stop_handlers();
  options.stop = &g_stop;
  studies::SweepSpec spec;
  try {
    spec = studies::load_sweep(s.file, &g_stop);
  } catch (const scenario::ScenarioError& e) {
    print_error(e.what());
    return kBadInput;
  } catch (const studies::StudyInterrupted& e) {
    const int sig = g_signal != 0 ? static_cast<int>(g_signal) : SIGINT;
    print_error("sweep: ", signal_name(sig), ": ", e.what(), "; nothing was run or written");
    return kSignalBase + sig;
  }
  const std::string dir =
      s.out ? *s.out : "sweeps/" + std::filesystem::path(s.file).stem().string();
  // Claimed before the first run and held to the last output: a second sweep into the folder
  // is refused while this one runs.
  std::optional<io::StudyFolder> folder;
  try {
    folder.emplace(studies::claim_sweep_folder(spec, dir, options.shard, options.shards));
  } catch (const studies::SweepError& e) {
    print_error("sweep: ", e.what());
    return kBadInput;
  }
  studies::SweepProgress progress;
  try {
    progress = studies::run_sweep(spec, *folder, options);
  } catch (const studies::SweepError& e) {
    print_error("sweep: ", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    print_error("sweep: ", e.what());
    return kOutputError;
  }
  if (progress.interrupted || g_signal != 0) {
    print_error("sweep: interrupted; ", progress.done, " runs are recorded in ", dir,
                "/ (rerun the same command to resume)");
    return kSignalBase + (g_signal != 0 ? static_cast<int>(g_signal) : SIGINT);
  }
  if (options.shards > 1) {
    if (!options.quiet) {
      std::cout << "shard " << options.shard << "/" << options.shards << ": " << progress.done
                << " runs recorded in " << dir << "/ (" << progress.resumed
                << " from before); join the shards with pera sweep merge\n";
    }
    return kOk;
  }
  return write_outputs(spec, progress, dir, options);
}

}  // namespace pera::cli
