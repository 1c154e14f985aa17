#include "pera/scenario/picture_rows.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "pera/scenario/frame_sequence.hpp"
#include "pera/scenario/snapshot_requests.hpp"
#include "pera/scenario/video_request.hpp"

namespace pera::scenario {

PictureRows::PictureRows(const std::vector<std::string>& columns, int dof, double spacing,
                         std::vector<double> snapshot_times)
    : spacing_(spacing), times_(std::move(snapshot_times)) {
  if (!(spacing > 0.0)) throw std::invalid_argument("PictureRows: spacing must be positive");
  names_.push_back("t_s");
  for (const char* stem : {"q", "q_d", "e"}) {
    for (int i = 1; i <= dof; ++i) names_.push_back(stem + std::to_string(i) + "_rad");
  }
  for (const std::string& name : names_) {
    const auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end()) throw std::invalid_argument("PictureRows: no column " + name);
    source_.push_back(static_cast<std::size_t>(it - columns.begin()));
  }
  std::sort(times_.begin(), times_.end());
  previous_.resize(names_.size());
}

double PictureRows::max_values(int dof, std::size_t snapshot_times) {
  return static_cast<double>(kMaxRows + kHeadRows + snapshot_times + 2) * (1.0 + 3.0 * dof);
}

void PictureRows::keep(const double* picked, bool pinned) {
  values_.insert(values_.end(), picked, picked + names_.size());
  pinned_.push_back(pinned);
  if (!pinned) ++ordinary_;
  last_kept_t_ = picked[0];
  if (ordinary_ >= kMaxRows) thin();
}

// Drops every other ordinary row (the pinned ones stay) and doubles the spacing.
void PictureRows::thin() {
  const std::size_t cols = names_.size();
  std::size_t out = 0, seen = 0;
  std::vector<bool> pinned;
  for (std::size_t r = 0; r < pinned_.size(); ++r) {
    const bool keep_row = pinned_[r] || (seen++ % 2 == 0);
    if (!keep_row) continue;
    std::copy_n(values_.begin() + static_cast<std::ptrdiff_t>(r * cols), cols,
                values_.begin() + static_cast<std::ptrdiff_t>(out * cols));
    pinned.push_back(pinned_[r]);
    ++out;
  }
  values_.resize(out * cols);
  pinned_ = std::move(pinned);
  ordinary_ = static_cast<std::size_t>(std::count(pinned_.begin(), pinned_.end(), false));
  spacing_ *= 2.0;
  // The next row is spaced from the last one kept now (the last one seen may have been dropped).
  if (out > 0) last_kept_t_ = values_[(out - 1) * cols];
}

bool PictureRows::add_row(const double* row, std::size_t cols) {
  std::vector<double>& picked = scratch_;
  picked.resize(names_.size());
  for (std::size_t c = 0; c < names_.size(); ++c) {
    picked[c] = source_[c] < cols ? row[source_[c]] : 0.0;
  }
  const double t = picked[0];
  // The row a snapshot at time T draws is the last one at or before T (with the renderer's
  // slack for rounding): once a row is past T, the previous one is that row.
  bool passed = false;
  while (next_time_ < times_.size() &&
         t > times_[next_time_] + 1e-9 * std::max(1.0, std::abs(times_[next_time_]))) {
    passed = true;
    ++next_time_;
  }
  if (passed && any_ && !previous_kept_) keep(previous_.data(), true);
  const bool kept = !any_ || t >= last_kept_t_ + spacing_ * (1.0 - 1e-9);
  if (kept) keep(picked.data(), pinned_.size() < kHeadRows);
  previous_.swap(picked);
  previous_kept_ = kept;
  any_ = true;
  return true;
}

sim::RecordedTable PictureRows::table() const {
  sim::RecordedTable t(names_);
  const std::size_t cols = names_.size();
  const std::size_t rows = pinned_.size() + (any_ && !previous_kept_ ? 1 : 0);
  t.reserve(rows);
  for (std::size_t r = 0; r < pinned_.size(); ++r) {
    std::copy_n(values_.begin() + static_cast<std::ptrdiff_t>(r * cols), cols, t.append_row());
  }
  // The last row seen: the run's end, which the final snapshot draws.
  if (any_ && !previous_kept_) std::copy_n(previous_.begin(), cols, t.append_row());
  return t;
}

std::vector<double> snapshot_times(const Scenario& scenario) {
  std::vector<double> times;
  for (const auto& r : snapshot_requests(scenario.output.snapshots, scenario.duration)) {
    times.push_back(r.time);
  }
  // One time for all the views drawn at it.
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

std::vector<double> picture_times(const Scenario& scenario) {
  std::vector<double> times = snapshot_times(scenario);
  if (scenario.output.video) {
    // The frames render_video draws for a run from 0 to its duration: k / fps (the loader
    // bounds their number).
    const double fps = kDefaultVideoFps;
    const auto frames = static_cast<long>(frame_count(0.0, scenario.duration, fps));
    for (long k = 0; k < frames; ++k) times.push_back(static_cast<double>(k) / fps);
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

double picture_rows_at_most(const Scenario& s) {
  const double pins = static_cast<double>(picture_times(s).size()) + 2.0;
  // Rows are kept at least kPictureRowSpacing apart (and never more often than recorded).
  const double recorded =
      std::floor(std::round(s.duration / s.control_period) / s.output.decimation) + 1.0;
  const double spaced = std::floor(s.duration / kPictureRowSpacing) + 1.0;
  const double cap = static_cast<double>(PictureRows::kMaxRows + PictureRows::kHeadRows);
  return std::min(recorded, std::min(spaced, cap) + pins);
}

}  // namespace pera::scenario
