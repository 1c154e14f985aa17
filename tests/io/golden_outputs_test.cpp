// Every committed config gives the same bytes as it did before the compile-once restructure:
// trajectory.csv and summary.yaml of each scenario under configs/, runs.csv of each sweep. The
// hashes were recorded per build type (the optimiser may order floating-point work differently)
// at the last commit before the restructure, tests/golden/output_hashes.txt. A change that alters
// outputs on purpose records them again and says why in its commit:
//
//   PERA_RECORD_OUTPUT_HASHES=1 build/tests/io_tests --gtest_filter='GoldenOutputs.*'
//
// The pera binary is run as a user runs it, pictures off (they are not hashed and take seconds).
// Left out: configs/studies/tune_*.yaml (a tune is 160 evaluations, minutes; tune_test covers it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "test_files.hpp"

namespace pera::tests {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = PERA_SOURCE_DIR;
const fs::path kHashes = kSource / "tests/golden/output_hashes.txt";

// FNV-1a, 64 bits: enough to tell two files apart (this is change detection, not security).
std::string fnv1a(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

bool is_sweep(const fs::path& config) {
  std::ifstream in(config);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("base:", 0) == 0) return true;
  }
  return false;
}

// The configs this test holds, relative to the source tree, sorted.
std::vector<std::string> committed_configs() {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(kSource / "configs")) {
    if (!e.is_regular_file() || e.path().extension() != ".yaml") continue;
    if (e.path().filename().string().rfind("tune_", 0) == 0) continue;
    out.push_back(fs::relative(e.path(), kSource).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

int run_pera(const std::string& arguments) {
  const std::string command = std::string(PERA_BINARY) + " " + arguments + " >/dev/null 2>&1";
  return std::system(command.c_str());
}

// file name -> hash, for one config's outputs.
std::map<std::string, std::string> output_hashes(const std::string& config) {
  const fs::path out = testing::scratch("golden_outputs", fs::path(config).stem().string());
  std::map<std::string, std::string> hashes;
  if (is_sweep(kSource / config)) {
    const int rc =
        run_pera("sweep " + (kSource / config).string() + " --out " + out.string() + " --quiet");
    EXPECT_EQ(rc, 0) << config;
    hashes["runs.csv"] = fnv1a(testing::slurp(out / "runs.csv"));
  } else {
    const int rc = run_pera("run " + (kSource / config).string() + " --out " + out.string() +
                            " --quiet --set output.snapshots=false --set output.figures=false"
                            " --set output.video=false");
    EXPECT_EQ(rc, 0) << config;
    hashes["trajectory.csv"] = fnv1a(testing::slurp(out / "trajectory.csv"));
    hashes["summary.yaml"] = fnv1a(testing::slurp(out / "summary.yaml"));
  }
  fs::remove_all(out);
  return hashes;
}

// build type -> config -> file -> hash
using Recorded = std::map<std::string, std::map<std::string, std::map<std::string, std::string>>>;

Recorded read_recorded() {
  Recorded r;
  std::ifstream in(kHashes);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string type, config, file, hash;
    fields >> type >> config >> file >> hash;
    r[type][config][file] = hash;
  }
  return r;
}

TEST(GoldenOutputs, EveryCommittedConfigGivesTheRecordedBytes) {
  const std::string type = PERA_BUILD_TYPE;
  const std::vector<std::string> configs = committed_configs();
  ASSERT_GE(configs.size(), 15u) << "configs/ not found from " << kSource;
  if (std::getenv("PERA_RECORD_OUTPUT_HASHES")) {
    Recorded all = read_recorded();
    all[type].clear();
    for (const std::string& c : configs) all[type][c] = output_hashes(c);
    std::ofstream out(kHashes);
    out << "# build type, config, output file, FNV-1a 64 of its bytes "
           "(tests/io/golden_outputs_test.cpp)\n";
    for (const auto& [t, by_config] : all) {
      for (const auto& [c, files] : by_config) {
        for (const auto& [f, h] : files) out << t << " " << c << " " << f << " " << h << "\n";
      }
    }
    GTEST_SKIP() << "recorded " << configs.size() << " configs for " << type << " in " << kHashes;
  }
  const Recorded recorded = read_recorded();
  const auto it = recorded.find(type);
  if (it == recorded.end()) {
    GTEST_SKIP() << "no hashes recorded for build type '" << type << "' in " << kHashes;
  }
  for (const std::string& c : configs) {
    const auto want = it->second.find(c);
    ASSERT_NE(want, it->second.end())
        << c << " has no recorded hashes: a new config records them (see the top of this file)";
    EXPECT_EQ(output_hashes(c), want->second) << c << ": its outputs changed";
  }
}

}  // namespace
}  // namespace pera::tests
