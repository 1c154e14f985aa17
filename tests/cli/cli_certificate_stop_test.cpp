// A signal while the torque certificate is computed (issue 19, "signals in every phase" and
// "time bounds"): `pera run` keeps the whole recording with status interrupted and exits
// 128 + the signal; `pera check --certificate FILE` exits 130 / 143 and leaves no FILE. Both on
// a 7-joint chain (tests/scenarios/chain7_hold.yaml) whose loop takes a fraction of a second
// and whose certificate with its bounds (`metrics.certificate: full`, `--certificate`) takes a
// minute or more (its radii alone take about a second since the enclosure of the gravity
// torque), so that a signal sent a second after the loop could start lands in the certificate.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "test_files.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using pera::tests::testing::slurp;

const std::string kScenario = std::string(PERA_SOURCE_DIR) + "/tests/scenarios/chain7_hold.yaml";

// How long a signalled pera may take to exit before the test calls it hung. A hang detector,
// not a speed assertion: the promise is "within a second", measured by the benchmark
// (benchmarks/certificate_stop_latency.cpp); 20 s leaves room for a loaded machine and the
// sanitizers, while a certificate that ignored the flag would run for minutes.
constexpr auto kHangBound = std::chrono::seconds(20);

using pera::tests::testing::Child;
using pera::tests::testing::Ended;

// `pera <args>` in a child process (tests/support/child_process.hpp), its streams next to `dir`.
Child start_pera(const fs::path& dir, const std::vector<std::string>& args) {
  return pera::tests::testing::start_pera(dir.string() + ".streams", args);
}

bool signal_once_handled(const Child& c, int sig, std::chrono::milliseconds settle) {
  return pera::tests::testing::signal_when_handled(c, sig, settle);
}

// Waited for with the hang bound above.
Ended wait_bounded(const Child& c) { return pera::tests::testing::wait_for(c, kHangBound); }

long lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

std::string summary_value(const std::string& summary, const std::string& key) {
  const std::size_t at = summary.find("\n" + key + ": ");
  if (at == std::string::npos) return {};
  const std::size_t start = at + key.size() + 3;
  return summary.substr(start, summary.find('\n', start) - start);
}

std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(".pera-tmp.", 0) == 0) out.push_back(name);
  }
  return out;
}

// SIGTERM in the certificate of a run whose loop completed: the run ends as a stop in the loop
// would (status interrupted, exit 143, one line on stderr), with the whole recording committed.
TEST(CliCertificateStop, ASignalInARunsCertificateKeepsTheWholeRecording) {
  const fs::path out = pera::tests::testing::scratch("cli_certificate_stop", "run");
  const Child c = start_pera(out, {"run", kScenario, "--out", out.string(), "--quiet", "--set",
                                   "metrics.certificate=full"});
  // The handler is installed once the run folder is open, just before the loop: 200 ticks of
  // a 7-joint Bullet chain take milliseconds (tenths of a second under the sanitizers), so a
  // second later the run is in its full certificate, which takes a minute or more.
  ASSERT_TRUE(signal_once_handled(c, SIGTERM, std::chrono::milliseconds(1000)));
  const Ended e = wait_bounded(c);
  ASSERT_FALSE(e.hung) << "pera run did not end within " << kHangBound.count()
                       << " s of SIGTERM in its certificate";
  std::printf("pera run: exit %.3f s after SIGTERM in the certificate\n", e.seconds);
  EXPECT_EQ(e.exit_code, 143) << e.err;
  // One line, that says what was kept.
  EXPECT_EQ(lines(e.err), 1) << e.err;
  EXPECT_NE(e.err.find("SIGTERM: stopped in the torque certificate, after the loop"),
            std::string::npos)
      << e.err;
  EXPECT_NE(e.err.find("whole recording"), std::string::npos) << e.err;

  const std::string summary = slurp(out / "summary.yaml");
  EXPECT_EQ(summary_value(summary, "status"), "interrupted") << summary;
  EXPECT_EQ(summary_value(summary, "interruption"),
            "\"interrupted by SIGTERM in the torque certificate, after the loop\"")
      << summary;
  // No radius: the certificate did not finish, and none is made up.
  EXPECT_NE(summary.find("  tube_radius_rad: null\n"), std::string::npos) << summary;
  EXPECT_NE(summary.find("  stayed_in_tube: null\n"), std::string::npos) << summary;
  // Every tick ran (0.2 s at 1 ms: ticks 0..200) and is a row of the committed file.
  EXPECT_EQ(summary_value(summary, "ticks"), "201") << summary;
  EXPECT_EQ(summary_value(summary, "interrupted_at_s"), "0.2") << summary;
  const std::string csv = slurp(out / "trajectory.csv");
  EXPECT_EQ(lines(csv), 201 + 1);  // the header, then a row a tick
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv.back(), '\n');
  EXPECT_TRUE(temporaries(out).empty());
  EXPECT_TRUE(fs::exists(out / ".pera-run"));
}

// SIGINT in `pera check --certificate FILE`: exit 130 within the bound, one line on stderr, and
// FILE is gone: the stale one a previous check left there would pass for this check's.
TEST(CliCertificateStop, ASignalInCheckCertificateWritesNoFile) {
  const fs::path dir = pera::tests::testing::scratch("cli_certificate_stop", "check");
  fs::create_directories(dir);
  const fs::path file = dir / "certificate.yaml";
  std::ofstream(file) << "# a previous check's certificate\n";
  const Child c = start_pera(dir, {"check", kScenario, "--certificate", file.string()});
  // The handler is installed once the scenario is compiled, just before the report; the
  // certificate, the check's long part, follows within a fraction of a second.
  ASSERT_TRUE(signal_once_handled(c, SIGINT, std::chrono::milliseconds(500)));
  const Ended e = wait_bounded(c);
  ASSERT_FALSE(e.hung) << "pera check did not end within " << kHangBound.count()
                       << " s of SIGINT in its certificate";
  std::printf("pera check: exit %.3f s after SIGINT in the certificate\n", e.seconds);
  EXPECT_EQ(e.exit_code, 130) << e.err;
  EXPECT_EQ(lines(e.err), 1) << e.err;
  EXPECT_NE(e.err.find("SIGINT: the certificate was stopped before it finished; nothing written"),
            std::string::npos)
      << e.err;
  EXPECT_NE(e.err.find("was removed"), std::string::npos) << e.err;
  EXPECT_FALSE(fs::exists(file));
  EXPECT_NE(e.out.find("certificate:    not computed (interrupted)"), std::string::npos) << e.out;
  // Neither the table nor a temporary of the YAML.
  EXPECT_EQ(e.out.find("certificate written to"), std::string::npos) << e.out;
  EXPECT_TRUE(temporaries(dir).empty());
}

}  // namespace
