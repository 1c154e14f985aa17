// output.columns and output.format: a subset records exactly the chosen columns, in the full
// table's order, with the full run's values bit for bit (what is recorded changes nothing of the
// run); output.lyapunov: false is the same as leaving H_J out; bad values are one-line errors
// naming the key, and so are choices the pictures or the figures cannot draw from.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "pera/io/run_output.hpp"
#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_loader.hpp"

namespace pera::tests {
namespace {

const std::string kPaper = std::string(PERA_SOURCE_DIR) + "/configs/paper_simulation.yaml";

// A 1 s run without pictures, plus `more`.
std::vector<scenario::Override> short_run(std::vector<scenario::Override> more = {}) {
  std::vector<scenario::Override> o{{"duration=1"},
                                    {"metrics.settle_time=0.5"},
                                    {"output.snapshots=false"},
                                    {"output.figures=false"}};
  o.insert(o.end(), more.begin(), more.end());
  return o;
}

std::string load_error(const std::vector<scenario::Override>& overrides) {
  try {
    scenario::load_scenario(kPaper, overrides);
  } catch (const scenario::ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(OutputColumns, ASubsetRecordsExactlyTheChosenColumnsWithTheFullRunsValues) {
  const scenario::Scenario full_s = scenario::load_scenario(kPaper, short_run());
  EXPECT_EQ(full_s.output.columns, sim::ColumnGroups::all());
  // Written out of the table's order: the file keeps the table's.
  const scenario::Scenario part_s =
      scenario::load_scenario(kPaper, short_run({{"output.columns=[u, clamped, q]"}}));
  const sim::Result full = scenario::run_scenario(full_s), part = scenario::run_scenario(part_s);
  ASSERT_TRUE(full.status.completed && part.status.completed);
  const std::vector<std::string> want{"t_s",           "q1_rad",       "q2_rad", "q3_rad",
                                      "u1_Nm",         "u2_Nm",        "u3_Nm",  "clamped1_flag",
                                      "clamped2_flag", "clamped3_flag"};
  ASSERT_EQ(part.trajectory.columns(), want);
  ASSERT_EQ(part.trajectory.rows(), full.trajectory.rows());
  for (std::size_t c = 0; c < want.size(); ++c) {
    const std::size_t in_full = full.trajectory.column_index(want[c]);
    for (std::size_t r = 0; r < part.trajectory.rows(); ++r) {
      // Bit for bit: the recording is outside the loop's arithmetic.
      ASSERT_EQ(part.trajectory.at(r, c), full.trajectory.at(r, in_full))
          << want[c] << " row " << r;
    }
  }
  // Without H_J the Lyapunov function is not evaluated: the summary says so, as with
  // output.lyapunov: false, and is otherwise the same.
  EXPECT_FALSE(part_s.output.lyapunov);
  const scenario::Scenario off_s =
      scenario::load_scenario(kPaper, short_run({{"output.lyapunov=false"}}));
  EXPECT_EQ(off_s.output.columns, sim::ColumnGroups::all().without(sim::ColumnGroup::kHJ));
  const sim::Result off = scenario::run_scenario(off_s);
  EXPECT_EQ(io::format_summary_yaml(part_s, part), io::format_summary_yaml(off_s, off));
  EXPECT_EQ(off.trajectory.columns(),
            sim::trajectory_columns(3, sim::ColumnGroups::all().without(sim::ColumnGroup::kHJ)));
}

TEST(OutputColumns, EveryGroupAloneIsItsOwnColumns) {
  for (int g = 0; g < sim::kColumnGroupCount; ++g) {
    const std::string word(sim::kColumnGroupWords[static_cast<std::size_t>(g)]);
    const scenario::Scenario s =
        scenario::load_scenario(kPaper, short_run({{"output.columns=[" + word + "]"}}));
    const std::vector<std::string> cols = sim::trajectory_columns(3, s.output.columns);
    ASSERT_EQ(cols.size(), word == "H_J" ? 2u : 4u) << word;
    EXPECT_EQ(cols[0], "t_s");
    const std::string stem = word == "H_J" ? "H_J" : word + "1_";
    EXPECT_EQ(cols[1].rfind(stem, 0), 0u) << word << ": " << cols[1];
  }
}

TEST(OutputColumns, BadValuesAreOneLineErrorsNamingTheKey) {
  const std::string at = "--set output.columns=";
  EXPECT_EQ(load_error(short_run({{"output.columns=[q, speed]"}})),
            at + "[q, speed]: output.columns[1]: unknown value 'speed' (expected one of: q, "
                 "q_meas, q_d, e, q_dot, q_d_dot, u_cmd, u, x_c, clamped, H_J)");
  EXPECT_EQ(load_error(short_run({{"output.columns=[q, u, q]"}})),
            at + "[q, u, q]: output.columns[2]: 'q' is named twice (each at most once)");
  EXPECT_EQ(load_error(short_run({{"output.columns=[]"}})),
            at + "[]: output.columns: expected a list of at least one of q, q_meas, q_d, e, "
                 "q_dot, q_d_dot, u_cmd, u, x_c, clamped, H_J (each at most once), got an empty "
                 "list");
  EXPECT_EQ(load_error(short_run({{"output.format=parquet"}})),
            "--set output.format=parquet: output.format: unknown value 'parquet' (expected one "
            "of: csv, npy)");
  EXPECT_EQ(load_error(short_run({{"output.columns=[q, H_J]"}, {"output.lyapunov=false"}})),
            at + "[q, H_J]: output.columns: lists H_J, which output.lyapunov: false leaves out "
                 "(drop one of the two)");
  // The pictures draw q, q_d and e; the figures plot u too.
  EXPECT_EQ(load_error({{"duration=1"},
                        {"metrics.settle_time=0.5"},
                        {"output.columns=[q, u]"},
                        {"output.figures=false"}}),
            at + "[q, u]: output.columns: leaves out q_d, e, which the snapshots and the video "
                 "draw (keep q, q_d and e, or output.snapshots: false and output.video: false)");
  EXPECT_EQ(
      load_error({{"duration=1"}, {"metrics.settle_time=0.5"}, {"output.columns=[q, q_d, e]"}}),
      at + "[q, q_d, e]: output.columns: leaves out u, which the figures plot (keep q, "
           "q_d, e and u, or output.figures: false)");
  for (const auto& o : {std::vector<scenario::Override>{{"output.columns=[q, speed]"}},
                        {{"output.format=parquet"}}}) {
    EXPECT_EQ(load_error(short_run(o)).find('\n'), std::string::npos);
  }
  // What the pictures need is enough for them.
  EXPECT_EQ(
      load_error({{"duration=1"}, {"metrics.settle_time=0.5"}, {"output.columns=[q, q_d, e, u]"}}),
      "(no error)");
}

}  // namespace
}  // namespace pera::tests
