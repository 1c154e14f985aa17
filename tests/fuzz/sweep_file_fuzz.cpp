// libFuzzer target: the sweep file reader (load_sweep, studies/src/sweep_spec.cpp and
// study_file.cpp) on arbitrary text as the sweep file (docs/fuzzing.md).
//
// The input is written as sweep.yaml into the target's scratch folder, beside base.yaml, a fixed
// 0.2 s paper scenario (study_file_fuzz.hpp), so that `base: base.yaml` resolves; then read.
// The reader's contract, checked here; anything else is a finding (libFuzzer saves the input):
//   - it returns a SweepSpec or throws ScenarioError (the header's only error type): any other
//     exception escapes this function and ends the process;
//   - an error message is not empty and bounded (study_file_fuzz.hpp);
//   - a sweep it accepts is consistent: a compiled base, 1..1e7 runs, each grid parameter with
//     values, each random one with one (low, high) pair per entry, and the first and the last
//     run's overrides one per parameter, the same when asked twice (a run's values depend on
//     (seed, run) alone: sweep_spec.hpp).
//
// The files the input can name are opened for real (the reader has no hook like the loader's
// UrdfReader): the base scenario, and through a value the URDF and a trajectory's CSV file. Each
// is a bounded read of a regular file only (a FIFO or /dev/zero is refused at once), which is
// part of what is fuzzed; nothing is written but the scratch folder's study file.
//
// What an input costs: load_sweep compiles the base and then one Setup per grid value (and per
// random parameter's first draw): the count of values times one compile, which is what the
// reader is documented to do, linear in the file (a value is at least two bytes, or an alias of
// four) and small beside the runs that follow it (one compile each). A compile of the base with
// one key changed is about 2.6 ms here (a run of 1000 values of `duration`: 2.6 s); no single key
// path reaches a Cartesian path (it needs a URDF model for the controller and the trajectory, two
// keys), and a long duration is refused by the budget's cost check before any work. So that a
// timeout (-timeout=10, tools/fuzz_loader.sh) means unbounded work and not a long grid, an input
// that asks for more than kMaxCompiles compiles is skipped (64: 0.2 s of numbers, about 2 s if
// every value switches a model to the URDF's, under 30 ms a compile here).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "pera/scenario/scenario_loader.hpp"
#include "pera/studies/sweep_spec.hpp"
#include "study_file_fuzz.hpp"

namespace {

using pera::studies::SweepParameter;
using pera::studies::SweepSpec;

constexpr const char* kTarget = "sweep_file_fuzz";
constexpr std::size_t kMaxCompiles = 64;

// The compiles load_sweep would do for the input: the base, one a grid value, one a random
// parameter (the base alone when the input is not a sweep's YAML: the reader refuses it).
std::size_t compiles(const YAML::Node& root) {
  if (!root.IsMap() || !root["parameters"] || !root["parameters"].IsSequence()) return 1;
  std::size_t n = 1;
  for (const YAML::Node& p : root["parameters"]) {
    n += p.IsMap() && p["values"] && p["values"].IsSequence() ? p["values"].size() : 1;
  }
  return n;
}

std::unique_ptr<const pera::fuzz::Scratch> scratch;

void check_accepted(const SweepSpec& spec) {
  if (!spec.base_setup) pera::fuzz::finding(kTarget, "an accepted sweep has no base", spec.text);
  if (spec.parameters.empty()) {
    pera::fuzz::finding(kTarget, "an accepted sweep has no parameters", spec.text);
  }
  const long runs = spec.runs();
  if (!(runs >= 1 && static_cast<double>(runs) <= pera::studies::kMaxSweepRuns)) {
    pera::fuzz::finding(kTarget, "an accepted sweep has a run count out of 1..1e7", spec.text);
  }
  for (const SweepParameter& p : spec.parameters) {
    const bool consistent =
        p.kind == SweepParameter::Kind::kValues
            ? !p.values.empty()
            : !p.a.empty() && p.a.size() == p.b.size() && (p.vector || p.a.size() == 1);
    if (!consistent) {
      pera::fuzz::finding(kTarget, "an accepted sweep has an inconsistent parameter", spec.text);
    }
  }
  for (const long i : {0L, runs - 1}) {
    const std::vector<std::string> overrides = spec.overrides(i);
    if (overrides.size() != spec.parameters.size() || spec.overrides(i) != overrides) {
      pera::fuzz::finding(kTarget, "a run's overrides are not one per parameter, or vary",
                          spec.text);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  scratch = std::make_unique<const pera::fuzz::Scratch>(kTarget, "sweep.yaml");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (compiles(pera::fuzz::parsed(data, size)) > kMaxCompiles) return 0;
  const std::string& path = scratch->write(data, size);
  try {
    check_accepted(pera::studies::load_sweep(path));
    pera::fuzz::show(kTarget, "accepted");
  } catch (const pera::scenario::ScenarioError& e) {
    pera::fuzz::check_message(kTarget, e);
  }
  return 0;
}
