// The loop allocates nothing a row when its rows are streamed, as `pera run` streams them:
// through the writer thread to trajectory.csv (or .npy). This file replaces the global operator
// new/delete with counting ones, so it is an executable of its own (loop_allocation_tests): the
// counter sees every allocation of the process, the writer thread's included. A run of 3 s
// (3001 rows) must make exactly as many as a run of 1 s (1001 rows): one allocation a row or a
// tick would be 2000 more.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <string>

#include "pera/io/trajectory_stream.hpp"
#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/sim/runner.hpp"
#include "test_files.hpp"

namespace {
std::atomic<long> g_allocations{0};

// Out of line: inlined into a caller that also inlined operator new, free() would trip GCC's
// -Wmismatched-new-delete (a false positive for a replaced operator new that calls malloc).
[[gnu::noinline]] void* counted_malloc(std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
[[gnu::noinline]] void release(void* p) noexcept { std::free(p); }
}  // namespace

void* operator new(std::size_t size) {
  if (void* p = counted_malloc(size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return counted_malloc(size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return counted_malloc(size);
}
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }

namespace pera::tests {
namespace {

namespace fs = std::filesystem;

// The allocations of one run of `seconds` of the paper simulation, from the loop's first tick
// to the file finished, its rows streamed in `format` (the parts, the folder and the writer
// thread made before counting, as `pera run` makes them before its loop).
long run_allocations(double seconds, const std::string& format) {
  const std::string s = std::to_string(seconds);
  const auto setup = scenario::load_setup(
      std::string(PERA_SOURCE_DIR) + "/configs/paper_simulation.yaml",
      {{"duration=" + s}, {"metrics.settle_time=0.5"}, {"output.format=" + format}});
  const scenario::Scenario& sc = setup->scenario();
  scenario::RunParts parts = setup->make_parts();
  const fs::path dir = testing::scratch("loop_allocation", format + s);
  fs::create_directories(dir);
  io::TrajectoryStream stream(dir, sc, sim::trajectory_columns(sc.dof(), sc.output.columns));
  sim::RunSettings settings = scenario::run_settings(sc);
  settings.keep_rows = false;
  settings.rows = &stream.sink();
  const long before = g_allocations.load();
  const sim::Result r = sim::simulate(*parts.plant, *parts.controller, *setup->trajectory(), sc.q0,
                                      sc.q_dot0, settings);
  stream.finish();
  const long made = g_allocations.load() - before;
  std::printf("%s %g s: %ld allocations\n", format.c_str(), seconds, made);
  EXPECT_TRUE(r.status.completed) << r.status.message;
  EXPECT_EQ(stream.timing().rows, r.metrics.ticks);
  return made;
}

TEST(LoopAllocations, DoNotGrowWithTheRowsStreamed) {
  for (const char* format : {"csv", "npy"}) {
    // Both runs have the same Welch segment for the error's spectrum (256 ticks: 601 and 1001
    // ticks after the 0.5 s settle time, sim/error_spectrum.hpp), whose one-time set-up (its
    // FFT plan) depends on the segment's length; the longer run has 400 more rows and three
    // more segments, each of which would show here if it allocated.
    const long short_run = run_allocations(1.1, format);
    const long long_run = run_allocations(1.5, format);
    EXPECT_EQ(long_run, short_run)
        << format << ": " << short_run << " allocations for 1101 rows, " << long_run << " for 1501";
  }
}

}  // namespace
}  // namespace pera::tests
