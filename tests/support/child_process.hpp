// The pera command in a child process, for the tests of what a command does as a whole: its
// exit code, its stderr, and what a signal or a full disk in the middle of it leaves behind.
#pragma once

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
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
  int exit_code = -1;    ///< -1 if the child was killed by a signal (said in err) or hung
  bool hung = false;     ///< it outlived the wait's hang bound and the test killed it
  double seconds = 0.0;  ///< how long the wait took
  long max_rss_kb = 0;   ///< the child's peak resident memory
  std::string out, err;
};

/// A folder for a child's streams, unique to this test process and call: ctest runs the tests
/// of one file as parallel processes, each counting from 1, and they must not write each
/// other's streams.
inline std::filesystem::path unique_streams(const std::string& suite) {
  static int counter = 0;
  return std::filesystem::path(PERA_TEST_OUTPUT_DIR) / suite /
         ("streams" + std::to_string(getpid()) + "_" + std::to_string(++counter));
}

/// Waits for the child; after `hang_after` it is killed and the result says so. The bound is a
/// hang detector for a test that would otherwise never end, not a speed assertion.
inline Ended wait_for(const Child& c, std::chrono::seconds hang_after = std::chrono::seconds(600)) {
  const auto start = std::chrono::steady_clock::now();
  const auto give_up = start + hang_after;
  int status = 0;
  bool hung = false;
  rusage usage{};
  for (;;) {
    const pid_t r = wait4(c.pid, &status, WNOHANG, &usage);
    if (r == c.pid) break;
    if (r < 0 && errno != EINTR) {
      status = -1;  // no such child (ECHILD): never read as an exit code of 0
      break;
    }
    if (!hung && std::chrono::steady_clock::now() > give_up) {
      kill(c.pid, SIGKILL);
      hung = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  Ended e;
  e.exit_code = !hung && status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  e.hung = hung;
  e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  e.max_rss_kb = usage.ru_maxrss;
  e.out = slurp(c.out);
  e.err = slurp(c.err);
  if (WIFSIGNALED(status)) e.err += "[killed by signal " + std::to_string(WTERMSIG(status)) + "]\n";
  if (hung) e.err += "[did not end within the test's hang bound: killed]\n";
  return e;
}

/// Whether the child has its own handler for `sig` (the SigCgt mask of /proc/PID/status): from
/// then on a signal is pera's to handle, not the default action's.
inline bool handles_signal(pid_t pid, int sig) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("SigCgt:", 0) == 0) {
      const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
      return (mask >> (sig - 1)) & 1u;
    }
  }
  return false;
}

/// Waits (up to `bound`) until the child handles `sig`, then `settle` more, then sends it;
/// false if it never came to handle it.
inline bool signal_when_handled(const Child& c, int sig, std::chrono::milliseconds settle,
                                std::chrono::seconds bound = std::chrono::seconds(60)) {
  const auto give_up = std::chrono::steady_clock::now() + bound;
  while (!handles_signal(c.pid, sig)) {
    if (std::chrono::steady_clock::now() > give_up) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(settle);
  return kill(c.pid, sig) == 0;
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
