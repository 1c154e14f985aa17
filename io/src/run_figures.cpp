#include "pera/io/run_figures.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "pera/common/atomic_file.hpp"
#include "pera/common/real_folder.hpp"
#include "pera/common/resource_paths.hpp"

extern char** environ;

namespace pera::io {

namespace {

// Runs argv[0] (searched on PATH) without a shell; true if it exits with status 0. `quiet`
// sends its output to /dev/null.
bool run(const std::vector<std::string>& args, bool quiet) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  }
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  pid_t pid = 0;
  const int err = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) return false;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return false;
  }
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace

std::string plot_script_path() { return common::tools_dir() + "/plot_run.py"; }

std::optional<std::string> find_matplotlib_python() {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("PERA_PYTHON"); env && *env) candidates.emplace_back(env);
  candidates.emplace_back("/usr/bin/python3");
  candidates.emplace_back("python3");
  for (const auto& python : candidates) {
    if (run({python, "-c", "import matplotlib"}, true)) return python;
  }
  return std::nullopt;
}

FiguresOutcome run_plot_script_for(const std::string& script, const std::string& dir,
                                   const std::string& produced,
                                   const std::vector<std::string>& arguments) {
  std::vector<std::string> args{dir};
  args.insert(args.end(), arguments.begin(), arguments.end());
  return run_plot_script(script, args, produced);
}

FiguresOutcome run_plot_script(const std::string& script, const std::vector<std::string>& args,
                               const std::string& produced) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(script, ec)) {
    return {false, "no figures: the plotting script " + script + " is missing"};
  }
  const std::optional<std::string> python = find_matplotlib_python();
  if (!python) {
    return {false,
            "no figures: no python with matplotlib (tried $PERA_PYTHON, /usr/bin/python3, python3 "
            "on PATH); install python3-matplotlib (tools/bootstrap.sh does)"};
  }
  std::vector<std::string> command{*python, script};
  command.insert(command.end(), args.begin(), args.end());
  if (!run(command, false)) {
    return {false, "no figures: " + *python + " " + script + " failed"};
  }
  return {true, produced};
}

namespace {

// The script writes into dir/name: made here as a real folder first, so that a symlink there
// is refused (common/real_folder.hpp) rather than written through; the scripts check it too.
std::optional<FiguresOutcome> refused_subfolder(const std::string& dir, const char* name) {
  try {
    common::real_subfolder(dir, name);
  } catch (const common::OutputError& e) {
    return FiguresOutcome{false, std::string("no figures: ") + e.what()};
  }
  return std::nullopt;
}

}  // namespace

FiguresOutcome make_run_figures(const std::string& run_dir, const std::string& trajectory_file) {
  if (auto refused = refused_subfolder(run_dir, "figures")) return *refused;
  return run_plot_script_for(plot_script_path(), run_dir,
                             "figures in " + (std::filesystem::path(run_dir) / "figures").string() +
                                 "/ (joints.png, errors.png, torques.png)",
                             {"--trajectory", trajectory_file});
}

FiguresOutcome make_sweep_plots(const std::string& sweep_dir) {
  if (auto refused = refused_subfolder(sweep_dir, "plots")) return *refused;
  return run_plot_script_for(
      common::tools_dir() + "/plot_sweep.py", sweep_dir,
      "plots in " + (std::filesystem::path(sweep_dir) / "plots").string() + "/");
}

}  // namespace pera::io
