// libFuzzer target: the tune file reader (load_tune, studies/src/tune_spec.cpp and
// study_file.cpp) on arbitrary text as the tune file (docs/fuzzing.md).
//
// The input is written as tune.yaml into the target's scratch folder, beside base.yaml, a fixed
// 0.2 s paper scenario with the saturated law (study_file_fuzz.hpp), so that `base: base.yaml`
// resolves and its gains can be freed; then read. The reader's contract, checked here; anything
// else is a finding (libFuzzer saves the input):
//   - it returns a TuneSpec or throws ScenarioError (the header's only error type): any other
//     exception escapes this function and ends the process;
//   - an error message is not empty and bounded (study_file_fuzz.hpp);
//   - a tune it accepts is consistent: a compiled base, at least one free gain, each once, with one
//     (min, max) pair per entry, positive, finite and min <= max (the search is in their log),
//     a known objective, a budget in 1..1e5, each variation at least one override.
//
// As for sweep_file_fuzz.cpp, the files the input names are opened for real (bounded reads of
// regular files only). What an input costs: the base compiled once, then two compiles per free
// gain (at its bounds) and one per variation, what the reader is documented to do and less than
// one evaluation of the tune (which runs every variation). A variation sets several keys at once,
// so one can ask for a Cartesian path (URDF models and a Cartesian trajectory); the loader's
// budget.max_path_samples bounds that compile, as it bounds `pera run`'s, at up to 4e5 samples,
// about 1.4 ms each here. So that a timeout (-timeout=10, tools/fuzz_loader.sh) means unbounded
// work, not a long list of costly but bounded compiles:
//   - the base's budget is 200 samples (study_file_fuzz.hpp), and an input that names
//     max_path_samples (a variation raising it) is skipped: a compile stays near 0.3 s;
//   - an input that asks for more than kMaxCompiles compiles is skipped (about 5 s at most).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "pera/scenario/scenario_loader.hpp"
#include "pera/studies/tune.hpp"
#include "study_file_fuzz.hpp"

namespace {

using pera::studies::TuneFree;
using pera::studies::TuneSpec;

constexpr const char* kTarget = "tune_file_fuzz";
constexpr std::size_t kMaxCompiles = 16;

// The compiles load_tune would do for the input: the base, two a free gain, one a variation.
std::size_t compiles(const YAML::Node& root) {
  if (!root.IsMap()) return 1;
  std::size_t n = 1;
  if (root["free"] && root["free"].IsMap()) n += 2 * root["free"].size();
  if (root["variations"] && root["variations"].IsSequence()) n += root["variations"].size();
  return n;
}

std::unique_ptr<const pera::fuzz::Scratch> scratch;

// `text`: the input, printed with a finding.
void check_accepted(const TuneSpec& spec, const std::string& text) {
  const auto fail = [&](const char* what) { pera::fuzz::finding(kTarget, what, text); };
  if (!spec.base_setup) fail("an accepted tune has no base");
  if (spec.free.empty()) fail("an accepted tune has no free gain");
  for (std::size_t k = 0; k < spec.free.size(); ++k) {
    const TuneFree& f = spec.free[k];
    // Each gain once: a second entry would be a search dimension the first's override undoes.
    for (std::size_t j = 0; j < k; ++j) {
      if (spec.free[j].key == f.key) fail("an accepted tune frees one gain twice");
    }
    if (f.min.empty() || f.min.size() != f.max.size()) {
      fail("an accepted tune has a free gain without one min and max per entry");
    }
    for (std::size_t i = 0; i < f.min.size(); ++i) {
      if (!(f.min[i] > 0.0 && f.min[i] <= f.max[i] && std::isfinite(f.max[i]))) {
        fail("an accepted tune has bounds whose log is not a finite interval");
      }
    }
  }
  if (spec.objective != "max_abs_error_after_settle" &&
      spec.objective != "rms_error_after_settle") {
    fail("an accepted tune has an unknown objective");
  }
  if (!(spec.budget >= 1 && spec.budget <= 100000)) {
    fail("an accepted tune's budget is out of range");
  }
  for (const auto& variation : spec.variations) {
    if (variation.empty()) fail("an accepted tune has an empty variation");
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  scratch = std::make_unique<const pera::fuzz::Scratch>(kTarget, "tune.yaml");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (text.find("max_path_samples") != std::string::npos) return 0;
  if (compiles(pera::fuzz::parsed(data, size)) > kMaxCompiles) return 0;
  const std::string& path = scratch->write(data, size);
  try {
    check_accepted(pera::studies::load_tune(path), text);
    pera::fuzz::show(kTarget, "accepted");
  } catch (const pera::scenario::ScenarioError& e) {
    pera::fuzz::check_message(kTarget, e);
  }
  return 0;
}
