// Same scenario, same binary: the same bytes, whether runs go one after another or in parallel
// threads of one process (the runner has no global state).
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "pera/io/run_output.hpp"
#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_loader.hpp"

namespace pera::tests {
namespace {

struct Bytes {
  std::string csv, summary;
};

Bytes run_bytes(const scenario::Scenario& s) {
  const sim::Result r = scenario::run_scenario(s);
  return {io::format_trajectory_csv(r.trajectory), io::format_summary_yaml(s, r)};
}

std::vector<scenario::Scenario> scenarios() {
  const std::string dir = std::string(PERA_SOURCE_DIR) + "/configs/";
  // 10 s each keeps the test short; the swing-up, where any nondeterminism would show, is in it.
  return {scenario::load_scenario(dir + "paper_simulation.yaml",
                                  {{"duration=10"}, {"metrics.settle_time=5"}}),
          scenario::load_scenario(dir + "paper_prop1.yaml",
                                  {{"duration=10"}, {"metrics.settle_time=5"}})};
}

TEST(Determinism, TwoRunsGiveIdenticalBytes) {
  const scenario::Scenario s = scenarios()[0];
  const Bytes a = run_bytes(s), b = run_bytes(s);
  EXPECT_GT(a.csv.size(), 100000u);
  EXPECT_TRUE(a.csv == b.csv);
  EXPECT_TRUE(a.summary == b.summary);
}

TEST(Determinism, ParallelThreadsGiveTheSameBytesAsSequentialRuns) {
  const std::vector<scenario::Scenario> list = scenarios();
  std::vector<Bytes> sequential;
  for (const auto& s : list) sequential.push_back(run_bytes(s));
  // Two threads per scenario, all at once.
  std::vector<Bytes> parallel(2 * list.size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < parallel.size(); ++i) {
    threads.emplace_back([&, i] { parallel[i] = run_bytes(list[i % list.size()]); });
  }
  for (auto& t : threads) t.join();
  for (std::size_t i = 0; i < parallel.size(); ++i) {
    EXPECT_TRUE(parallel[i].csv == sequential[i % list.size()].csv) << "thread " << i;
    EXPECT_TRUE(parallel[i].summary == sequential[i % list.size()].summary) << "thread " << i;
  }
}

}  // namespace
}  // namespace pera::tests
