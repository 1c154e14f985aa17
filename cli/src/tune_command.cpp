#include "tune_command.hpp"

#include <csignal>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "error_line.hpp"
#include "exit_codes.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/studies/tune.hpp"
#include "stop_signal.hpp"

namespace pera::cli {

int tune_command(const std::vector<std::string>& args) {
  std::string file;
  std::string out;
  int threads = 0;
  bool quiet = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--help" || args[i] == "-h") {
      std::cout << "pera tune TUNE.yaml --out DIR [--threads N] [--quiet]\n\n"
                   "Tunes the free gains of a base scenario (log scale, within bounds) to lower "
                   "the worst case of\nthe objective over the nominal run and the variations, "
                   "with no failed run, no clamped tick\nand the torque certificate holding "
                   "(NLopt COBYLA, multistart). Writes DIR/tuned.yaml,\nhistory.csv, "
                   "summary.yaml, history.png, and before/ and after/ run folders. See the "
                   "README's\n\"Tuning\" section.\n";
      return kOk;
    } else if (args[i] == "--out" && i + 1 < args.size()) {
      out = args[++i];
    } else if (args[i] == "--threads" && i + 1 < args.size()) {
      threads = std::atoi(args[++i].c_str());
      if (threads < 1 || threads > 1024) {
        print_error("tune: --threads needs a number in 1..1024");
        return kBadInput;
      }
    } else if (args[i] == "--quiet") {
      quiet = true;
    } else if (args[i].rfind("--", 0) == 0 || !file.empty()) {
      print_error("tune: unexpected argument '", args[i], "' (see pera tune --help)");
      return kBadInput;
    } else {
      file = args[i];
    }
  }
  if (file.empty() || out.empty()) {
    print_error("tune: needs TUNE.yaml and --out DIR (see pera tune --help)");
    return kBadInput;
  }
  studies::TuneSpec spec;
  try {
    spec = studies::load_tune(file);
  } catch (const scenario::ScenarioError& e) {
    print_error(e.what());
    return kBadInput;
  }
  // Claimed before the search and held to the last output: an unusable folder is found now,
  // and a second tune into it is refused while this one runs.
  std::optional<io::StudyFolder> folder;
  try {
    folder.emplace(studies::claim_tune_folder(spec, out));
  } catch (const io::StudyFolderError& e) {
    print_error("tune: ", e.what());
    return kBadInput;
  }
  // SIGINT / SIGTERM: the evaluation in progress stops, the finished ones are written.
  install_stop_handlers();
  const studies::TuneOutcome o = studies::run_tune(spec, threads, quiet, &g_stop);
  try {
    for (const std::string& l : studies::write_tune_outputs(spec, o, *folder))
      std::cout << l << "\n";
  } catch (const std::exception& e) {
    print_error("tune: the outputs could not be written: ", e.what());
    return kOutputError;
  }
  if (o.interrupted) {
    const int sig = g_signal != 0 ? static_cast<int>(g_signal) : SIGINT;
    print_error("tune: ", signal_name(sig), ": stopped after ", o.history.size(),
                " evaluations (kept in ", out, "/history.csv and summary.yaml)");
    return kSignalBase + sig;
  }
  // A signal after the search (while the before/after runs were written): the outputs are
  // complete, and the exit code still says a signal came.
  if (g_signal != 0) {
    print_error("tune: ", signal_name(g_signal), " after the search: its outputs are in ", out,
                "/");
    return kSignalBase + g_signal;
  }
  return o.best >= 0 ? kOk : kRunFailed;
}

}  // namespace pera::cli
