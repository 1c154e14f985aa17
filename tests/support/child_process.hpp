// The pera command in a child process, for the tests of what a command does as a whole: its
// exit code, its stderr, and what a signal or a full disk in the middle of it leaves behind.
#pragma once

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "test_files.hpp"

namespace pera::tests::testing {

struct Child {
  pid_t pid = -1;
  std::filesystem::path out, err;  ///< the child's stdout and stderr, as files
};

struct ChildOptions {
  /// RLIMIT_FSIZE in the child, SIGXFSZ ignored: a write past it fails with EFBIG, as on a
  /// full disk.
  std::optional<rlim_t> file_size_limit;
};

/// `pera args...` started in a child, its streams in `streams`/out and /err (the folder is
/// emptied first: a caller that polls the child's stderr must not read a previous child's lines).
inline Child start_pera(const std::filesystem::path& streams, const std::vector<std::string>& args,
                        const ChildOptions& options = {}) {
  std::filesystem::remove_all(streams);
  std::filesystem::create_directories(streams);
  std::vector<std::string> argv{PERA_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  const std::string out = (streams / "out").string(), err = (streams / "err").string();
  const pid_t pid = fork();
  if (pid == 0) {
    const int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in = open("/dev/null", O_RDONLY);
    dup2(o, 1);
    dup2(e, 2);
    dup2(in, 0);
    unsetenv("DISPLAY");
    if (options.file_size_limit) {
      signal(SIGXFSZ, SIG_IGN);
      const rlimit lim{*options.file_size_limit, *options.file_size_limit};
      setrlimit(RLIMIT_FSIZE, &lim);
    }
    std::vector<char*> c;
    for (auto& a : argv) c.push_back(a.data());
    c.push_back(nullptr);
    execv(c[0], c.data());
    _exit(127);
  }
  return {pid, streams / "out", streams / "err"};
}

struct Ended {
  int exit_code = -1;  ///< -1 if the child was killed by a signal (said in err)
  std::string out, err;
};

/// Waits for the child; after `hang_after` it is killed and the result says so. The bound is a
/// hang detector for a test that would otherwise never end, not a speed assertion.
inline Ended wait_for(const Child& c, std::chrono::seconds hang_after = std::chrono::seconds(600)) {
  const auto give_up = std::chrono::steady_clock::now() + hang_after;
  int status = 0;
  bool hung = false;
  for (;;) {
    const pid_t r = waitpid(c.pid, &status, WNOHANG);
    if (r == c.pid) break;
    if (r < 0 && errno != EINTR) break;
    if (!hung && std::chrono::steady_clock::now() > give_up) {
      kill(c.pid, SIGKILL);
      hung = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  Ended e{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(c.out), slurp(c.err)};
  if (WIFSIGNALED(status)) e.err += "[killed by signal " + std::to_string(WTERMSIG(status)) + "]\n";
  if (hung) e.err += "[did not end within the test's hang bound: killed]\n";
  return e;
}

/// Runs `pera args...` to its end.
inline Ended run_pera(const std::filesystem::path& streams, const std::vector<std::string>& args,
                      const ChildOptions& options = {}) {
  return wait_for(start_pera(streams, args, options));
}

/// Waits until `text` is in the file (a child's progress line), up to `bound`; false if not.
inline bool wait_for_text(const std::filesystem::path& file, const std::string& text,
                          std::chrono::seconds bound = std::chrono::seconds(120)) {
  const auto give_up = std::chrono::steady_clock::now() + bound;
  while (std::chrono::steady_clock::now() < give_up) {
    if (slurp(file).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

}  // namespace pera::tests::testing
