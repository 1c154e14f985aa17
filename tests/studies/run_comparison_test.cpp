// The comparison of two runs as a library (pera/studies/run_comparison.hpp), on tables made
// here: the figures it gives against what the tables were made with, the grids it accepts
// (another control period on the same recorded times) and refuses, and the side-by-side pairs.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "pera/studies/run_comparison.hpp"

namespace pera::tests {
namespace {

using studies::compare_runs;
using studies::ComparedRun;
using studies::ComparisonError;

// A run of `joints` joints with `rows` rows at t = k * step, q_j(t) = q(j, t).
template <class Q>
ComparedRun run(int joints, std::size_t rows, double step, Q q, std::string status = "completed") {
  ComparedRun r;
  r.dir = "run";
  r.status = std::move(status);
  r.duration = static_cast<double>(rows - 1) * step;
  r.robot.name = "arm";
  std::vector<std::string> columns{"t_s"};
  for (int j = 1; j <= joints; ++j) {
    // Built with += : GCC 12 warns falsely (-Wrestrict) on "literal" + std::string chains.
    const std::string i = std::to_string(j);
    std::string name = "j", qn = "q", en = "e";
    r.robot.joints.push_back(name += i);
    columns.push_back((qn += i) += "_rad");
    columns.push_back((en += i) += "_rad");
  }
  r.table = sim::RecordedTable(columns);
  for (std::size_t k = 0; k < rows; ++k) {
    double* row = r.table.append_row();
    row[0] = static_cast<double>(k) * step;
    for (int j = 0; j < joints; ++j) {
      row[1 + 2 * j] = q(j, row[0]);
      row[2 + 2 * j] = 0.0;
    }
  }
  for (int j = 0; j < joints; ++j) {
    r.q_cols.push_back(static_cast<std::size_t>(1 + 2 * j));
    r.e_cols.push_back(static_cast<std::size_t>(2 + 2 * j));
  }
  return r;
}

double base(int j, double t) { return std::sin(t + j); }

std::string refusal(const ComparedRun& a, const ComparedRun& b) {
  try {
    compare_runs(a, b, 1e-9);
  } catch (const ComparisonError& e) {
    return e.what();
  }
  return "";
}

TEST(RunComparison, ASineOffsetIsFoundWithItsTimes) {
  // B's joint 2 is A's plus 1e-4 sin(pi t / 2) on 0..2 s: largest 1e-4 at t = 1 s, above
  // 1e-6 from the first t where 1e-4 sin(pi t / 2) > 1e-6, t > 2 asin(0.01) / pi = 6.37e-3 s,
  // so the row at 7 ms.
  const ComparedRun a = run(3, 2001, 1e-3, base);
  const ComparedRun b = run(3, 2001, 1e-3, [](int j, double t) {
    return base(j, t) + (j == 1 ? 1e-4 * std::sin(M_PI * t / 2.0) : 0.0);
  });
  const studies::RunComparison c = compare_runs(a, b, 1e-6);
  ASSERT_EQ(c.joints.size(), 3u);
  EXPECT_EQ(c.joints[0].max_abs_rad, 0.0);
  EXPECT_FALSE(c.joints[0].max_at_s.has_value());
  EXPECT_FALSE(c.joints[0].first_exceeded_s.has_value());
  // |q + d - q| is d to within an ulp of q (|q| <= 1: 2.2e-16) and sin's own rounding.
  EXPECT_NEAR(c.joints[1].max_abs_rad, 1e-4, 1e-15);
  EXPECT_NEAR(*c.joints[1].max_at_s, 1.0, 1.5e-3);  // within a row of the peak (flat there)
  EXPECT_DOUBLE_EQ(*c.joints[1].first_exceeded_s, 0.007);
  EXPECT_EQ(c.rows_compared, 2001u);
  EXPECT_FALSE(c.agree());
  EXPECT_TRUE(compare_runs(a, b, 2e-4).agree());
}

TEST(RunComparison, AnotherControlPeriodOnTheSameRecordedTimesIsOneGrid) {
  // 1 ms rows as k * 1e-3 against 10 k * 1e-4 (0.1 ms ticks, decimation 10): the times differ
  // by rounding only, so the runs are compared.
  const ComparedRun a = run(2, 1001, 1e-3, base);
  ComparedRun b = run(2, 1001, 1e-3, base);
  for (std::size_t k = 0; k < b.rows(); ++k) {
    const_cast<double*>(b.table.row(k))[0] = static_cast<double>(10 * k) * 1e-4;
  }
  EXPECT_TRUE(compare_runs(a, b, 0.0).agree());
}

TEST(RunComparison, RunsThatCannotBeComparedAreNamed) {
  const ComparedRun a = run(3, 101, 1e-3, base);
  EXPECT_NE(refusal(a, run(2, 101, 1e-3, base)).find("different joint counts"), std::string::npos);
  ComparedRun other = run(3, 101, 1e-3, base);
  other.robot.joints[2] = "wrist";
  EXPECT_NE(refusal(a, other).find("different robots: A (run) is arm (j1, j2, j3), B (run) is "
                                   "arm (j1, j2, wrist)"),
            std::string::npos);
  EXPECT_NE(refusal(a, run(3, 51, 2e-3, base)).find("line 3 is at t = 0.001 s in A, 0.002 s in B"),
            std::string::npos);
  ComparedRun cut = run(3, 51, 1e-3, base);
  cut.duration = a.duration;  // the same scenario, fewer rows, yet completed: not its grid
  EXPECT_NE(refusal(a, cut).find("different tick grids: A has 101 rows"), std::string::npos);
  EXPECT_THROW(compare_runs(a, a, -1.0), ComparisonError);
  EXPECT_THROW(compare_runs(a, a, NAN), ComparisonError);
}

TEST(RunComparison, AStoppedRunIsComparedOverTheRowsItHas) {
  const ComparedRun a = run(3, 101, 1e-3, base);
  ComparedRun b = run(3, 41, 1e-3, base, "failed");
  b.duration = a.duration;
  const studies::RunComparison c = compare_runs(a, b, 1e-9);
  EXPECT_EQ(c.rows_compared, 41u);
  EXPECT_DOUBLE_EQ(c.until_s, 0.04);
  EXPECT_FALSE(c.same_length);
  EXPECT_EQ(c.joints[2].max_abs_rad, 0.0);
  EXPECT_FALSE(c.agree());  // it stopped where A went on
}

TEST(RunComparison, SummariesSideBySideKeepAsOrderThenBsOwn) {
  const std::vector<studies::FigurePair> p = studies::side_by_side(
      {{"status", "completed"}, {"ticks", "2001"}, {"certificate.note", "\"off\""}},
      {{"status", "failed"}, {"failure", "\"diverged\""}, {"ticks", "2001"}});
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0].key, "status");
  EXPECT_EQ(p[0].b, "failed");
  EXPECT_EQ(p[1].key, "ticks");
  EXPECT_EQ(p[2].key, "certificate.note");
  EXPECT_EQ(p[2].b, "null");
  EXPECT_EQ(p[3].key, "failure");
  EXPECT_EQ(p[3].a, "null");
}

}  // namespace
}  // namespace pera::tests
