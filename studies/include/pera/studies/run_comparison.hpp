// Two run folders of one robot compared joint by joint (`pera compare`, docs/compare.md): the
// largest |q_A - q_B| per joint and when it happens, the first time it exceeds a tolerance, and
// the two summaries side by side. A run folder is read as pera wrote it (its manifest,
// summary.yaml, scenario.yaml, trajectory.csv, timing.yaml); nothing is simulated.
//
// What makes two runs comparable, each refused with a ComparisonError (bad input):
//   - the same number of joints (the q{i}_rad columns of trajectory.csv, which must be those of
//     the robot its scenario.yaml names);
//   - the same robot: the plant's, the arm that moves (a URDF plant: the URDF's <robot name>
//     and its moving joints' names in q order; the paper's model is the PERA, named as in
//     assets/pera/pera.urdf). Masses, inertias, limits, friction, sensors, the engine and the
//     controller may differ: those are what a comparison is for;
//   - the same tick grid: the same scenario duration and the recorded rows at the same times
//     (to a millionth of the row spacing). A run that stopped early (failed, interrupted) has
//     fewer rows: the two are compared over the rows both have.
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "pera/io/run_folder_reader.hpp"
#include "pera/sim/recorded_table.hpp"

namespace pera::studies {

/// The runs cannot be compared (a folder that is not a run folder, a file that is not pera's,
/// runs of different robots, joint counts or tick grids): one line, naming the folder or file.
class ComparisonError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One figure of a run's summary.yaml or timing.yaml: its key path, sections joined by '.'
/// ("torque.clamp_count"), and its value as YAML text ("[0, 0, 0]", "null", "completed").
using RunFigure = io::YamlFigure;

/// The robot a run moved: its name and its moving joints' names, in q order.
struct RobotIdentity {
  std::string name;
  std::vector<std::string> joints;
  /// "pera (shoulder_pitch, shoulder_yaw, elbow_pitch)"
  std::string text() const;
  bool operator==(const RobotIdentity& other) const = default;
};

/// One run folder as the comparison reads it.
struct ComparedRun {
  std::string dir;
  RobotIdentity robot;
  std::string status;     ///< summary.yaml's: completed, failed or interrupted
  std::string stop_note;  ///< a stopped run's failure or interruption and its time, else ""
  double duration = 0.0;  ///< the scenario's [s]
  std::vector<RunFigure> summary, timing;  ///< timing: empty when the folder has none
  sim::RecordedTable table;                ///< trajectory.csv
  std::size_t t_col = 0;
  std::vector<std::size_t> q_cols, e_cols;  ///< per joint: q{i}_rad, e{i}_rad

  int joints() const { return static_cast<int>(q_cols.size()); }
  std::size_t rows() const { return table.rows(); }
};

/// Reads `dir` (ComparisonError): a pera run folder (it has a manifest) with summary.yaml,
/// scenario.yaml (it must load: the robot and the duration come from it) and trajectory.csv
/// (its joints those of the scenario's robot); timing.yaml when it is there.
ComparedRun read_compared_run(const std::string& dir);

/// One joint's difference over the rows compared.
struct JointDifference {
  double max_abs_rad = 0.0;                ///< the largest |q_A - q_B|
  std::optional<double> max_at_s;          ///< when it first happens; none if it is 0 throughout
  std::optional<double> first_exceeded_s;  ///< the first row where it exceeds the tolerance
};

struct RunComparison {
  double tolerance_rad = 0.0;
  std::size_t rows_compared = 0;
  double from_s = 0.0, until_s = 0.0;  ///< the first and last compared rows' times
  std::vector<JointDifference> joints;
  /// Both runs have the same rows; false when one stopped before the other.
  bool same_length = true;
  /// Within the tolerance on every joint at every compared row, and neither run stopped
  /// before the other (a run that failed where the other completed is not the same result).
  bool agree() const;
};

/// Compares the runs, or throws ComparisonError when they cannot be (joint counts first, then
/// the robots, then the tick grids). `tolerance_rad` must be finite and >= 0.
RunComparison compare_runs(const ComparedRun& a, const ComparedRun& b, double tolerance_rad);

/// A figure of the two runs side by side: the text of A's and of B's ("null" where a run has
/// no such figure), in A's order, then the figures only B has.
struct FigurePair {
  std::string key;
  std::string a, b;
};
std::vector<FigurePair> side_by_side(const std::vector<RunFigure>& a,
                                     const std::vector<RunFigure>& b);

}  // namespace pera::studies
