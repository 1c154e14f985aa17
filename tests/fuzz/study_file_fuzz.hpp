// What the two study-file fuzz targets share (sweep_file_fuzz.cpp, tune_file_fuzz.cpp;
// docs/fuzzing.md): a private scratch folder, made once, that holds the fuzzed study file next
// to a fixed base scenario it can name; and the way a finding is reported.
//
// The readers take a path, not text (they open the study file, then the base scenario it names
// relative to itself), so the input is written to a file; the folder is this process's own
// (mkdtemp), so that two fuzzers, or a fuzzer and the tests, never share it.
//
// The base is tests/sweeps/short_paper.yaml cut to 0.2 s (200 ticks), on the paper's model (a
// paper model names no URDF: the loader refuses plant.urdf there). A value that switches a model
// to `urdf` finds the PERA's by the default path, assets/pera/pera.urdf next to the scenario: the
// scratch folder links assets to the source tree's. Short, because every grid value,
// bound and variation is compiled against it (a Setup each): the cost of one input is the count
// of the values it names times one compile of a 200-tick paper scenario.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <yaml-cpp/yaml.h>

#include "pera/scenario/scenario_loader.hpp"

namespace pera::fuzz {

// Messages: the longest a reader writes is a value's (cut to 64 characters) with the loader's
// message for it (itself bounded, docs/fuzzing.md) after the scratch path: far below this. A
// reader that echoes a whole input (up to -max_len, 2 kB) is a finding, as it is for the loader.
constexpr std::size_t kMaxStudyMessage = 2048;

inline std::string base_scenario_text() {
  return "name: fuzz_base\n"
         "duration: 0.2\n"
         "control_period: 1.0e-3\n"
         "plant: {type: model, model: paper}\n"
         "initial_state: {q: [0.0, 0.0, 0.0]}\n"
         "trajectory: {type: circle, radius: 0.2, period: 10.0}\n"
         "controller:\n"
         "  type: saturated\n"
         "  model: paper\n"
         "  alpha: [11.0, 1.7, 6.0]\n"
         "  beta: [40.0, 30.0, 30.0]\n"
         "  K_c: [1.0, 2.0, 0.1]\n"
         "  R_c: [0.4, 0.11, 0.5]\n"
         "metrics: {settle_time: 0.1}\n"
         "output: {snapshots: false, figures: false}\n"
         // A Cartesian path (a tune variation can bring one, with the URDF models it needs) costs
         // about 1.4 ms a sample here (measured: 100 samples 0.29 s, 960 samples 1.5 s, the
         // process's start included): 200 samples (0.5 s of path) keep a compile near 0.3 s.
         "budget: {max_path_samples: 200}\n";
}

/// The input's YAML, a null node when it is not YAML: the targets count the compiles an input
/// asks for with it before the reader runs.
inline YAML::Node parsed(const std::uint8_t* data, std::size_t size) {
  try {
    return YAML::Load(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const YAML::Exception&) {
    return YAML::Node();
  }
}

/// The scratch folder: base.yaml (the base above), pera_csv.csv (configs/examples', so that a
/// `csv` trajectory a value brings can be read), assets (a link to the source tree's, so that
/// the default URDF path assets/pera/pera.urdf resolves next to the base) and, per input, the
/// study file `study_name`.
class Scratch {
 public:
  explicit Scratch(const char* target, const char* study_name) {
    std::string pattern = (std::filesystem::temp_directory_path() / target).string() + ".XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) {
      std::perror("mkdtemp");
      std::abort();
    }
    dir_ = pattern;
    study_ = dir_ + "/" + study_name;
    std::ofstream(dir_ + "/base.yaml") << base_scenario_text();
    std::filesystem::copy_file(PERA_SOURCE_DIR "/configs/examples/pera_csv.csv",
                               dir_ + "/pera_csv.csv");
    std::filesystem::create_directory_symlink(PERA_SOURCE_DIR "/assets", dir_ + "/assets");
  }
  // libFuzzer ends a run with exit() (-max_total_time, -runs): the folder goes with it. A crash
  // leaves it, with the input that made it (libFuzzer keeps a copy too).
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

  /// The input as the study file (rewritten whole), its path returned.
  const std::string& write(const std::uint8_t* data, std::size_t size) const {
    std::ofstream out(study_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out) {
      std::perror(study_.c_str());
      std::abort();
    }
    return study_;
  }

 private:
  std::string dir_, study_;
};

/// Prints what was found (bytes other than printable ASCII and newlines as \xNN) and ends the
/// process: libFuzzer reports the signal and saves the input.
[[noreturn]] inline void finding(const char* target, const char* what, const std::string& detail) {
  std::string shown;
  for (const char c : detail) {
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && c != '\n') || u >= 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      shown += buf;
    } else {
      shown += c;
    }
  }
  std::fprintf(stderr, "%s: %s\n%s\n", target, what, shown.c_str());
  std::abort();
}

/// With PERA_FUZZ_SHOW set, what the reader said about the input (running saved inputs again,
/// to see which path they take): "accepted" or its error.
inline void show(const char* target, const std::string& outcome) {
  if (std::getenv("PERA_FUZZ_SHOW") != nullptr) {
    std::fprintf(stderr, "%s: %s\n", target, outcome.c_str());
  }
}

/// A reader's error: not empty, bounded. Control characters are not checked here: pera prints
/// every error through print_error, which escapes them (cli/), and a study file's names may be
/// UTF-8.
inline void check_message(const char* target, const scenario::ScenarioError& e) {
  const std::string message = e.what();
  show(target, message);
  if (message.empty() || message.size() > kMaxStudyMessage) {
    finding(target, "an error message is empty or longer than 2048 characters",
            message.substr(0, 2 * kMaxStudyMessage));
  }
}

}  // namespace pera::fuzz
