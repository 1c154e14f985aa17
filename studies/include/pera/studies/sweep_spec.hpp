// A sweep file (pera sweep SWEEP.yaml): a base scenario and the parameters to vary over it.
//
//   base: paper_simulation.yaml      # a scenario, relative to the sweep file
//   seed: 7                          # the random parameters' seed (default 1)
//   samples: 100                     # random draws per grid point (default 1)
//   parameters:
//     - key: controller.alpha        # any scenario key path, as for --set
//       values: [[11, 2, 6], [9, 2, 6]]      # a grid: several parameters make the product
//     - key: controller              # a whole section: compare controllers side by side
//       values: [{type: saturated, ...}, {type: unsaturated, ...}]
//     - key: controller.beta
//       log_uniform: [[100, 50, 60], [800, 200, 240]]   # per-entry bounds for a vector
//     - key: plant.sensors.noise_std
//       normal: [0, 1e-4]            # mean, standard deviation
//
// Runs: the grid's product times `samples`; run i is grid point i / samples, draw i % samples.
// Run i's random values come from (seed, i) alone (a SplitMix64 hash, Box-Muller for normal),
// so that a run's parameters do not depend on how the sweep is split or threaded.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "pera/scenario/setup.hpp"

namespace pera::studies {

struct SweepParameter {
  enum class Kind { kValues, kUniform, kLogUniform, kNormal };
  std::string key;  ///< the scenario key path
  Kind kind = Kind::kValues;
  std::vector<std::string> values;  ///< kValues: each value as YAML flow text
  /// Random kinds: lower/upper (uniform, log_uniform) or mean/sd (normal), one entry per vector
  /// component (a scalar parameter has one). `vector` says whether the value is a list.
  std::vector<double> a, b;
  bool vector = false;
};

struct SweepSpec {
  std::string source;  ///< the sweep file
  std::string base;    ///< the base scenario, resolved
  std::uint64_t seed = 1;
  long samples = 1;
  std::vector<SweepParameter> parameters;
  /// Bytes of the sweep file: a shard folder records them, so that shards of different sweeps
  /// are never merged.
  std::string text;
  /// The base scenario compiled once: each run compiles against it, sharing what its values do
  /// not change (the trajectory and its inverse kinematics, the certificate).
  std::shared_ptr<const scenario::Setup> base_setup;

  /// Number of runs: the grid's product times samples.
  long runs() const;
  /// The `--set` overrides of run i ("key=value", value as YAML flow text).
  std::vector<std::string> overrides(long i) const;
  /// The value of each parameter in run i, as text (what the overrides set).
  std::vector<std::string> values(long i) const;
};

/// A study stopped (by a signal: the stop flag) before it began its runs.
class StudyInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads and checks a sweep file; errors are ScenarioError (file:line:col, key path). Every
/// grid point (its values together, random parameters at the centre of their distributions) is
/// loaded against the base scenario as --set would; a random draw is checked when its run
/// starts (an invalid draw is an invalid run). `stop` set during the check: StudyInterrupted.
SweepSpec load_sweep(const std::string& path, const std::atomic<bool>* stop = nullptr);

/// The most runs a sweep may have (a sweep of 1e6 runs of the 30 s paper scenario takes hours).
inline constexpr double kMaxSweepRuns = 1e7;

}  // namespace pera::studies
