// The rows a run keeps for its snapshots, in bounded memory for any duration. The snapshots draw
// the arm at given times and trace the end-effector's paths through the whole run, so they need
// the columns t_s, q{i}, q_d{i} and e{i} of rows spread over the run, not every row: the
// renderer draws its traces through one row every few milliseconds
// (render::PictureStyle::trace_step_s, kTraceStep) anyway. PictureRows keeps a row every `spacing`
// seconds; when it holds kMaxRows of them it drops every other one and doubles the spacing, so a
// run of any length keeps at most kMaxRows rows plus the pinned ones, which are never dropped: the
// first kHeadRows (the transient), the last, and for each snapshot time (and video frame) the row
// the renderer picks for it (the last one at or before that time).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "pera/scenario/picture_settings.hpp"
#include "pera/scenario/scenario.hpp"
#include "pera/sim/recorded_table.hpp"
#include "pera/sim/row_sink.hpp"

namespace pera::scenario {

class PictureRows final : public sim::RowSink {
 public:
  /// 2^17 rows: at the traces' 5 ms, 655 s of a run before the first thinning; a 3000 s run
  /// keeps a row every 23-46 ms, which still puts points in every dash of the desired path
  /// (0.15 s long) and hundreds on each circle of the paper's 10 s period (at 2^15 rows, a row
  /// every 0.1-0.2 s, the dashes vanished). Memory: at most 131072 rows of 1 + 3 n values
  /// (10 MB for 3 joints, 23 MB for 7) and what the renderer derives from them.
  static constexpr std::size_t kMaxRows = std::size_t{1} << 17;
  /// The first rows kept are never thinned: 2^12 rows are the first 20 s at 5 ms, where a run's
  /// transient (an approach, a start off the trajectory) draws its fast curves; thinned to a
  /// long run's spacing they became straight chords.
  static constexpr std::size_t kHeadRows = std::size_t{1} << 12;

  /// columns: the run's trajectory columns; dof: its joints; spacing: the least time between
  /// kept rows [s] (> 0); snapshot_times: the times the snapshots are drawn at [s].
  PictureRows(const std::vector<std::string>& columns, int dof, double spacing,
              std::vector<double> snapshot_times);

  bool add_row(const double* row, std::size_t cols) override;
  /// The kept rows, in time order, with the columns t_s, q{i}_rad, q_d{i}_rad, e{i}_rad.
  sim::RecordedTable table() const;
  /// Rows kept so far (pinned ones included).
  std::size_t rows() const { return pinned_.size(); }
  /// The largest number of values a run can keep: (kMaxRows + kHeadRows + pins) rows of
  /// 1 + 3 dof values.
  static double max_values(int dof, std::size_t snapshot_times);

 private:
  void keep(const double* picked, bool pinned);
  void thin();

  std::vector<std::string> names_;   ///< the kept columns
  std::vector<std::size_t> source_;  ///< their indices in the run's row
  double spacing_;
  std::vector<double> times_;  ///< snapshot times, sorted; next_time_ the first not yet passed
  std::size_t next_time_ = 0;
  std::vector<double> values_;  ///< kept rows, flat
  std::vector<bool> pinned_;    ///< per kept row
  std::size_t ordinary_ = 0;    ///< kept rows that are not pinned
  double last_kept_t_ = 0.0;
  std::vector<double> previous_;  ///< the last row seen (picked columns)
  std::vector<double> scratch_;   ///< the row being added (reused: no allocation a row)
  bool previous_kept_ = true;
  bool any_ = false;
};

/// The least time between the rows a run keeps for its snapshots: the spacing of the points the
/// renderer traces the paths through.
inline constexpr double kPictureRowSpacing = kTraceStep;

/// The times the scenario's snapshots are drawn at, for a run that completes.
std::vector<double> snapshot_times(const Scenario& scenario);

/// The times every picture of the scenario is drawn at: the snapshots' and, with output.video,
/// each frame's (k / fps), sorted, once each. The rows for these are pinned, so that the run's
/// pictures pose the arm at the row they would take from the whole trajectory.csv.
std::vector<double> picture_times(const Scenario& scenario);

/// The most rows a run of `scenario` keeps for its snapshots.
double picture_rows_at_most(const Scenario& scenario);

}  // namespace pera::scenario
