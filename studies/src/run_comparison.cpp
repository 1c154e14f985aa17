#include "pera/studies/run_comparison.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>

#include "pera/common/number_text.hpp"
#include "pera/io/run_folder.hpp"
#include "pera/io/run_folder_reader.hpp"
#include "pera/io/run_summary.hpp"
#include "pera/io/trajectory_csv.hpp"
#include "pera/io/trajectory_fit.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/scenario/scenario_setup.hpp"

namespace pera::studies {

namespace fs = std::filesystem;

namespace {

// The figures of a pera YAML file (summary.yaml, timing.yaml), in the file's order.
std::vector<RunFigure> read_figures(const fs::path& file) {
  try {
    return io::read_yaml_figures(file.string());
  } catch (const std::runtime_error& e) {
    throw ComparisonError(e.what());
  }
}

const RunFigure* find(const std::vector<RunFigure>& figures, const std::string& key) {
  return io::find_figure(figures, key);
}

// A figure's YAML text as the text it stands for ("\"diverged\"" -> diverged).
std::string plain(const std::string& yaml) {
  try {
    const YAML::Node node = YAML::Load(yaml);
    if (node.IsScalar()) return node.Scalar();
  } catch (const YAML::Exception&) {
  }
  return yaml;
}

// A stopped run's reason and time, from its summary ("failed at t = 1.2 s: ...").
std::string stop_note(const std::vector<RunFigure>& summary, const std::string& status) {
  const bool failed = status == "failed";
  const RunFigure* why = find(summary, failed ? "failure" : "interruption");
  const RunFigure* when = find(summary, failed ? "failure_time_s" : "interrupted_at_s");
  std::string note = status;
  if (when) note += " at t = " + when->text + " s";
  if (why) note += ": " + plain(why->text);
  return note;
}

RobotIdentity robot_of(const scenario::Scenario& s) {
  const scenario::ModelSpec& m = s.plant.model;
  if (m.kind == scenario::ModelKind::kUrdf && m.description) {
    return {m.description->name(), scenario::joint_names(s)};
  }
  return {"pera", {scenario::kPeraJointNames.begin(), scenario::kPeraJointNames.end()}};
}

void read_trajectory(ComparedRun& run, const fs::path& dir) {
  const std::string csv = (dir / "trajectory.csv").string();
  try {
    run.table = io::read_trajectory_csv(csv);
    io::check_trajectory_fits(
        run.table, csv, {static_cast<int>(run.robot.joints.size()), run.robot.name, run.duration});
  } catch (const std::runtime_error& e) {
    throw ComparisonError(e.what());
  }
  run.t_col = run.table.column_index("t_s");
  for (std::size_t i = 1; i <= run.robot.joints.size(); ++i) {
    // Built with += : GCC 12 warns falsely (-Wrestrict) on "literal" + std::string chains.
    std::string q = "q", e = "e";
    q += std::to_string(i);
    e += std::to_string(i);
    run.q_cols.push_back(run.table.column_index(q += "_rad"));
    run.e_cols.push_back(run.table.column_index(e += "_rad"));
  }
}

}  // namespace

std::string RobotIdentity::text() const {
  std::string s = name + " (";
  for (std::size_t i = 0; i < joints.size(); ++i) s += (i ? ", " : "") + joints[i];
  return s + ")";
}

ComparedRun read_compared_run(const std::string& dir) {
  ComparedRun run;
  run.dir = dir;
  try {
    (void)io::RunFolder::open_existing(dir);  // reads the manifest; writes nothing
  } catch (const std::exception& e) {
    throw ComparisonError(e.what());
  }
  const fs::path d(dir);
  run.summary = read_figures(d / "summary.yaml");
  const RunFigure* status = find(run.summary, "status");
  if (!status) throw ComparisonError((d / "summary.yaml").string() + ": no status");
  run.status = status->text;
  if (run.status != "completed") run.stop_note = stop_note(run.summary, run.status);
  std::error_code ec;
  if (fs::exists(d / "timing.yaml", ec)) run.timing = read_figures(d / "timing.yaml");
  try {
    // The spec only: nothing is built (the robot's name and joints, the duration).
    const scenario::Scenario s = scenario::load_spec((d / "scenario.yaml").string());
    run.robot = robot_of(s);
    run.duration = s.duration;
  } catch (const scenario::ScenarioError& e) {
    throw ComparisonError(e.what());
  }
  read_trajectory(run, d);
  return run;
}

namespace {

std::string row_spacing_text(const ComparedRun& r) {
  if (r.rows() < 2) return "one row";
  return "a row every " + common::format_readable(r.table.at(1, r.t_col) - r.table.at(0, r.t_col)) +
         " s";
}

std::string grid_text(const ComparedRun& r) {
  return std::to_string(r.rows()) +
         " rows to t = " + common::format_number(r.table.at(r.rows() - 1, r.t_col)) + " s (" +
         row_spacing_text(r) + ", " + r.status + ")";
}

// The two runs' tick grids, held to each other over the rows both have (ComparisonError).
void check_tick_grids(const ComparedRun& a, const ComparedRun& b) {
  const std::string runs = " (A " + a.dir + ", B " + b.dir + ")";
  if (std::abs(a.duration - b.duration) > 1e-9 * std::max(1.0, std::abs(a.duration))) {
    throw ComparisonError("different tick grids: A's scenario lasts " +
                          common::format_number(a.duration) + " s, B's " +
                          common::format_number(b.duration) + " s" + runs);
  }
  const std::size_t n = std::min(a.rows(), b.rows());
  // Times are k h: equal grids give equal doubles, and a grid of another period that falls on
  // the same times (1 ms against 0.1 ms with output.decimation 10) differs by rounding only.
  const double spacing = a.rows() > 1 ? a.table.at(1, a.t_col) - a.table.at(0, a.t_col) : 1.0;
  for (std::size_t r = 0; r < n; ++r) {
    const double ta = a.table.at(r, a.t_col), tb = b.table.at(r, b.t_col);
    if (std::abs(ta - tb) > 1e-6 * spacing) {
      throw ComparisonError("different tick grids: trajectory.csv line " + std::to_string(r + 2) +
                            " is at t = " + common::format_number(ta) + " s in A, " +
                            common::format_number(tb) + " s in B (A " + row_spacing_text(a) +
                            ", B " + row_spacing_text(b) + ")" + runs);
    }
  }
  // Fewer rows are a run that stopped early; a completed run's rows are all of its grid.
  const ComparedRun* shorter = a.rows() < b.rows() ? &a : b.rows() < a.rows() ? &b : nullptr;
  if (shorter && shorter->status == "completed") {
    throw ComparisonError("different tick grids: A has " + grid_text(a) + ", B " + grid_text(b) +
                          runs);
  }
}

}  // namespace

bool RunComparison::agree() const {
  if (!same_length) return false;
  for (const JointDifference& j : joints) {
    if (j.first_exceeded_s) return false;
  }
  return true;
}

RunComparison compare_runs(const ComparedRun& a, const ComparedRun& b, double tolerance_rad) {
  if (!std::isfinite(tolerance_rad) || tolerance_rad < 0.0) {
    throw ComparisonError("the tolerance must be a finite number >= 0 rad (not " +
                          common::format_number(tolerance_rad) + ")");
  }
  if (a.joints() != b.joints()) {
    throw ComparisonError("different joint counts: A (" + a.dir + ") is " + a.robot.text() + ", " +
                          std::to_string(a.joints()) + " joints; B (" + b.dir + ") is " +
                          b.robot.text() + ", " + std::to_string(b.joints()) + " joints");
  }
  if (!(a.robot == b.robot)) {
    throw ComparisonError("different robots: A (" + a.dir + ") is " + a.robot.text() + ", B (" +
                          b.dir + ") is " + b.robot.text());
  }
  check_tick_grids(a, b);
  RunComparison c;
  c.tolerance_rad = tolerance_rad;
  c.rows_compared = std::min(a.rows(), b.rows());
  c.same_length = a.rows() == b.rows();
  c.from_s = a.table.at(0, a.t_col);
  c.until_s = a.table.at(c.rows_compared - 1, a.t_col);
  const std::size_t n = a.q_cols.size();
  c.joints.assign(n, {});
  for (std::size_t r = 0; r < c.rows_compared; ++r) {
    const double* ra = a.table.row(r);
    const double* rb = b.table.row(r);
    for (std::size_t j = 0; j < n; ++j) {
      const double d = std::abs(ra[a.q_cols[j]] - rb[b.q_cols[j]]);
      JointDifference& jd = c.joints[j];
      if (d > jd.max_abs_rad) {
        jd.max_abs_rad = d;
        jd.max_at_s = ra[a.t_col];
      }
      if (d > tolerance_rad && !jd.first_exceeded_s) jd.first_exceeded_s = ra[a.t_col];
    }
  }
  return c;
}

std::vector<FigurePair> side_by_side(const std::vector<RunFigure>& a,
                                     const std::vector<RunFigure>& b) {
  std::vector<FigurePair> out;
  for (const RunFigure& f : a) {
    const RunFigure* other = find(b, f.key);
    out.push_back({f.key, f.text, other ? other->text : "null"});
  }
  for (const RunFigure& f : b) {
    if (!find(a, f.key)) out.push_back({f.key, "null", f.text});
  }
  return out;
}

}  // namespace pera::studies
