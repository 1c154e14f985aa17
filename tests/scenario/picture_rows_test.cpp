// The rows a run keeps for its snapshots: bounded for any duration, evenly spread, the first
// rows (the transient) and the rows the snapshots draw kept exactly.
#include "pera/scenario/picture_rows.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_loader.hpp"

namespace pera::tests {
namespace {

constexpr int kDof = 3;
const std::vector<std::string> kColumns = sim::trajectory_columns(kDof);

// A row of the run's columns at tick k of period h: every value a function of (k, column), so
// that a kept row can be checked against the row it came from.
std::vector<double> row_at(long k, double h) {
  std::vector<double> row(kColumns.size());
  row[0] = static_cast<double>(k) * h;
  for (std::size_t c = 1; c < row.size(); ++c) row[c] = std::sin(0.001 * k + c);
  return row;
}

// The kept row whose time is t must hold the values of the run's row at t.
void expect_row_is_the_runs(const sim::RecordedTable& kept, std::size_t r, double h) {
  const long k = std::lround(kept.at(r, 0) / h);
  const std::vector<double> original = row_at(k, h);
  for (std::size_t c = 1; c < kept.cols(); ++c) {
    const std::size_t source = static_cast<std::size_t>(
        std::find(kColumns.begin(), kColumns.end(), kept.columns()[c]) - kColumns.begin());
    ASSERT_EQ(kept.at(r, c), original[source]) << "row " << r << " column " << kept.columns()[c];
  }
}

// The last kept row at or before t (what the renderer draws a snapshot at t from).
double kept_time_at(const sim::RecordedTable& kept, double t) {
  double best = -1.0;
  for (std::size_t r = 0; r < kept.rows(); ++r) {
    if (kept.at(r, 0) <= t + 1e-9) best = kept.at(r, 0);
  }
  return best;
}

TEST(PictureRows, KeepsTheColumnsTheSnapshotsDraw) {
  scenario::PictureRows rows(kColumns, kDof, 0.005, {});
  EXPECT_EQ(rows.table().columns(),
            (std::vector<std::string>{"t_s", "q1_rad", "q2_rad", "q3_rad", "q_d1_rad", "q_d2_rad",
                                      "q_d3_rad", "e1_rad", "e2_rad", "e3_rad"}));
  EXPECT_THROW(scenario::PictureRows({"t_s", "q1_rad"}, 1, 0.005, {}), std::invalid_argument);
  EXPECT_THROW(scenario::PictureRows(kColumns, kDof, 0.0, {}), std::invalid_argument);
}

// A short run: a row every 5 ms of a 1 kHz recording, plus the rows of off-grid snapshot times
// and the last row.
TEST(PictureRows, ShortRunKeepsARowEverySpacing) {
  const double h = 1e-3;
  const long periods = 2000;  // 2 s
  scenario::PictureRows rows(kColumns, kDof, 0.005, {0.0123, 1.0, 2.0});
  for (long k = 0; k <= periods; ++k) rows.add_row(row_at(k, h).data(), kColumns.size());
  const sim::RecordedTable kept = rows.table();
  // 401 rows on the 5 ms grid (0 to 2 s) and the row at 12 ms for the snapshot at 12.3 ms.
  EXPECT_EQ(kept.rows(), 402u);
  EXPECT_DOUBLE_EQ(kept_time_at(kept, 0.0123), 0.012);
  EXPECT_DOUBLE_EQ(kept.at(kept.rows() - 1, 0), 2.0);
  for (std::size_t r = 0; r < kept.rows(); ++r) expect_row_is_the_runs(kept, r, h);
}

// 1000 s at 1 kHz (1e6 rows): thinned to the bound, still spread over the whole run, with the
// head, the snapshots' rows and the last row exact.
TEST(PictureRows, LongRunStaysWithinTheBound) {
  const double h = 1e-3;
  const long periods = 1'000'000;
  const std::vector<double> snapshots = {0.5, 333.3333, 999.9995, 1000.0};
  scenario::PictureRows rows(kColumns, kDof, 0.005, snapshots);
  for (long k = 0; k <= periods; ++k) rows.add_row(row_at(k, h).data(), kColumns.size());
  const sim::RecordedTable kept = rows.table();
  EXPECT_LE(kept.rows(), scenario::PictureRows::kMaxRows + scenario::PictureRows::kHeadRows +
                             snapshots.size() + 2);
  // More than half the bound: thinning halves the ordinary rows at most once past it.
  EXPECT_GT(kept.rows(), scenario::PictureRows::kMaxRows / 2);
  for (std::size_t r = 1; r < kept.rows(); ++r) ASSERT_LT(kept.at(r - 1, 0), kept.at(r, 0));
  // The head: the first kHeadRows rows on the 5 ms grid, untouched by thinning.
  for (std::size_t r = 0; r < scenario::PictureRows::kHeadRows; ++r) {
    ASSERT_NEAR(kept.at(r, 0), 0.005 * static_cast<double>(r), 1e-12) << r;
  }
  // Spread: no gap between kept rows longer than the final spacing plus a recorded tick. 2e5
  // candidates at 5 ms fill the bound once (at 675 s), so the spacing doubled once: 10 ms.
  for (std::size_t r = 1; r < kept.rows(); ++r) {
    ASSERT_LE(kept.at(r, 0) - kept.at(r - 1, 0), 0.010 + h + 1e-9) << "at " << kept.at(r, 0);
  }
  EXPECT_DOUBLE_EQ(kept_time_at(kept, 333.3333), 333.333);
  EXPECT_DOUBLE_EQ(kept_time_at(kept, 999.9995), 999.999);
  EXPECT_DOUBLE_EQ(kept.at(kept.rows() - 1, 0), 1000.0);
  for (std::size_t r = 0; r < kept.rows(); r += 97) expect_row_is_the_runs(kept, r, h);
}

// output.video: true pins the row of every frame (k / 30 s), so that the run's video poses the
// arm at the row `pera render --video` takes from the whole recording: the last one at or
// before the frame's time, floor(1000 k / 30) ms for 1 ms rows, which the 5 ms grid mostly
// misses (33 ms, 66 ms, ...).
TEST(PictureRows, AVideoPinsTheRowOfEveryFrame) {
  const scenario::Scenario s = scenario::parse_scenario(R"(
duration: 2.0
plant: {type: model, model: paper}
initial_state: {q: [0, 0, 0]}
trajectory: {type: circle, radius: 0.2, period: 10.0}
controller: {type: saturated, model: paper, alpha: [11, 1.7, 6], beta: [40, 30, 30],
             K_c: [1, 2, 0.1], R_c: [0.4, 0.11, 0.5]}
output: {video: true, snapshots: {final: true, times: [0.0123]}}
)",
                                                        "video.yaml");
  const std::vector<double> times = scenario::picture_times(s);
  // 61 frames (0 to 2 s at 30 fps) and the snapshot at 12.3 ms; the final one is at 2 s, a
  // frame's time too, and counted once.
  ASSERT_EQ(times.size(), 62u);
  EXPECT_TRUE(std::is_sorted(times.begin(), times.end()));
  const double h = 1e-3;
  scenario::PictureRows rows(kColumns, kDof, 0.005, times);
  for (long k = 0; k <= 2000; ++k) rows.add_row(row_at(k, h).data(), kColumns.size());
  const sim::RecordedTable kept = rows.table();
  for (int k = 0; k <= 60; ++k) {
    const double t = k / 30.0;
    EXPECT_DOUBLE_EQ(kept_time_at(kept, t), std::floor(1000.0 * k / 30.0 + 1e-9) * h)
        << "frame " << k;
  }
  for (std::size_t r = 0; r < kept.rows(); ++r) expect_row_is_the_runs(kept, r, h);
  scenario::Scenario without = s;
  without.output.video = false;
  EXPECT_EQ(scenario::picture_times(without).size(), 2u);
}

}  // namespace
}  // namespace pera::tests
