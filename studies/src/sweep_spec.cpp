#include "pera/studies/sweep_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>

#include "pera/common/number_text.hpp"
#include "pera/scenario/scenario_loader.hpp"
#include "pera/scenario/yaml_location.hpp"
#include "study_file.hpp"

namespace pera::studies {
namespace {

[[noreturn]] void fail(const std::string& source, const YAML::Node& node, const std::string& key,
                       const std::string& message) {
  scenario::fail_at_node(source, node, key, message);
}

// YAML flow text of a node, as --set reads it back: [1, 2], {type: saturated, alpha: [1, 2]}.
std::string flow_text(const YAML::Node& node) {
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << node;
  return out.c_str();
}

double number(const std::string& source, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) fail(source, node, key, "expected a number");
  double x = 0.0;
  const std::string& s = node.Scalar();
  const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(x)) {
    fail(source, node, key, "expected a finite number, got '" + s.substr(0, 64) + "'");
  }
  return x;
}

// [lo, hi] (scalar parameter) or [[lo...], [hi...]] (a vector, entry by entry).
void read_pair(const std::string& source, const YAML::Node& node, const std::string& key,
               SweepParameter& p) {
  if (!node.IsSequence() || node.size() != 2) {
    fail(source, node, key, "expected two entries ([low, high] or [mean, sd])");
  }
  p.vector = node[0].IsSequence();
  if (p.vector) {
    if (!node[1].IsSequence() || node[0].size() != node[1].size() || node[0].size() == 0) {
      fail(source, node, key, "expected two lists of the same length");
    }
    for (std::size_t i = 0; i < node[0].size(); ++i) {
      p.a.push_back(number(source, node[0][i], key));
      p.b.push_back(number(source, node[1][i], key));
    }
  } else {
    p.a.push_back(number(source, node[0], key));
    p.b.push_back(number(source, node[1], key));
  }
  for (std::size_t i = 0; i < p.a.size(); ++i) {
    const bool ok = p.kind == SweepParameter::Kind::kNormal
                        ? p.b[i] >= 0.0
                        : (p.kind == SweepParameter::Kind::kLogUniform ? p.a[i] > 0.0 : true) &&
                              p.a[i] <= p.b[i];
    if (!ok) {
      fail(source, node, key,
           p.kind == SweepParameter::Kind::kNormal
               ? "the standard deviation must not be negative"
               : (p.kind == SweepParameter::Kind::kLogUniform ? "needs 0 < low <= high"
                                                              : "needs low <= high"));
    }
  }
}

// SplitMix64 (Steele, Lea, Flood 2014): a fixed, portable mix, so that draws are the same on
// every machine and standard library.
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A uniform draw in (0, 1) that depends on (seed, run, stream) only.
double uniform01(std::uint64_t seed, long run, std::uint64_t stream) {
  const std::uint64_t h =
      splitmix64(splitmix64(splitmix64(seed) ^ static_cast<std::uint64_t>(run)) ^ stream);
  return (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53;
}

}  // namespace

long SweepSpec::runs() const {
  long n = samples;
  for (const SweepParameter& p : parameters) {
    if (p.kind == SweepParameter::Kind::kValues) n *= static_cast<long>(p.values.size());
  }
  return n;
}

std::vector<std::string> SweepSpec::values(long i) const {
  std::vector<std::string> out;
  long grid = i / samples;
  // The grid index in mixed radix, the last grid parameter fastest (as nested loops read).
  std::vector<long> digit(parameters.size(), 0);
  for (std::size_t k = parameters.size(); k-- > 0;) {
    const SweepParameter& p = parameters[k];
    if (p.kind != SweepParameter::Kind::kValues) continue;
    const auto n = static_cast<long>(p.values.size());
    digit[k] = grid % n;
    grid /= n;
  }
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    const SweepParameter& p = parameters[k];
    if (p.kind == SweepParameter::Kind::kValues) {
      out.push_back(p.values[static_cast<std::size_t>(digit[k])]);
      continue;
    }
    std::string drawn = p.vector ? "[" : "";
    for (std::size_t e = 0; e < p.a.size(); ++e) {
      // One stream per (parameter, entry, draw): entries and parameters are independent.
      const std::uint64_t stream = (static_cast<std::uint64_t>(k) << 32) | (e << 1);
      const double u = uniform01(seed, i, stream);
      double x = 0.0;
      switch (p.kind) {
        case SweepParameter::Kind::kUniform:
          x = p.a[e] + (p.b[e] - p.a[e]) * u;
          break;
        case SweepParameter::Kind::kLogUniform:
          x = std::exp(std::log(p.a[e]) + (std::log(p.b[e]) - std::log(p.a[e])) * u);
          break;
        case SweepParameter::Kind::kNormal: {
          // Box-Muller with a second independent draw.
          const double u2 = uniform01(seed, i, stream | 1);
          x = p.a[e] + p.b[e] * std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * M_PI * u2);
          break;
        }
        case SweepParameter::Kind::kValues:
          break;
      }
      drawn += (e ? ", " : "") + common::format_number(x);
    }
    out.push_back(drawn + (p.vector ? "]" : ""));
  }
  return out;
}

std::vector<std::string> SweepSpec::overrides(long i) const {
  const std::vector<std::string> v = values(i);
  std::vector<std::string> out;
  for (std::size_t k = 0; k < parameters.size(); ++k) out.push_back(parameters[k].key + "=" + v[k]);
  return out;
}

namespace {

// The sweep file's text into text and its YAML, a mapping of the known keys.
YAML::Node read_root(const std::string& path, std::string& text) {
  return read_study_file(path, "sweep", "base, parameters",
                         {"base", "seed", "samples", "parameters"}, text);
}

// base (its path made relative to the sweep file's folder), seed and samples.
void read_base_seed_samples(const std::string& path, const YAML::Node& root, SweepSpec& spec) {
  if (!root["base"] || !root["base"].IsScalar()) {
    fail(path, root, "base", "missing: the base scenario's path (relative to the sweep file)");
  }
  const std::filesystem::path base(root["base"].Scalar());
  spec.base = (base.is_absolute() ? base : std::filesystem::path(path).parent_path() / base)
                  .lexically_normal()
                  .string();
  if (root["seed"]) {
    const double s = number(path, root["seed"], "seed");
    if (!(s >= 0.0 && s <= 9e15 && s == std::floor(s))) {
      fail(path, root["seed"], "seed", "must be a whole number in [0, 9e15]");
    }
    spec.seed = static_cast<std::uint64_t>(s);
  }
  if (root["samples"]) {
    const double n = number(path, root["samples"], "samples");
    if (!(n >= 1.0 && n <= kMaxSweepRuns && n == std::floor(n))) {
      fail(path, root["samples"], "samples", "must be a whole number in [1, 1e7]");
    }
    spec.samples = static_cast<long>(n);
  }
}

// One entry of parameters (at: its key path in messages): its key and exactly one of values,
// uniform, log_uniform, normal. runs is multiplied by a grid's size; random is set by a draw.
SweepParameter read_parameter(const std::string& path, const YAML::Node& p, const std::string& at,
                              double& runs, bool& random) {
  if (!p.IsMap() || !p["key"] || !p["key"].IsScalar()) {
    fail(path, p, at, "expected a mapping with a key (a scenario key path) and its values");
  }
  SweepParameter param;
  param.key = p["key"].Scalar();
  int kinds = 0, keys = 0;
  for (const auto& kv : p) {
    const std::string k = kv.first.Scalar();
    // yaml-cpp keeps a repeated key and p["key"] finds the first: the second would be ignored.
    if (k == "key" && ++keys > 1) fail(path, kv.first, at + ".key", "duplicate key");
    if (k == "key") continue;
    ++kinds;
    if (k == "values") {
      param.kind = SweepParameter::Kind::kValues;
      if (!kv.second.IsSequence() || kv.second.size() == 0) {
        fail(path, kv.second, at + ".values", "expected a non-empty list of values");
      }
      for (const auto& v : kv.second) param.values.push_back(flow_text(v));
      runs *= static_cast<double>(param.values.size());
    } else if (k == "uniform" || k == "log_uniform" || k == "normal") {
      param.kind = k == "uniform"       ? SweepParameter::Kind::kUniform
                   : k == "log_uniform" ? SweepParameter::Kind::kLogUniform
                                        : SweepParameter::Kind::kNormal;
      read_pair(path, kv.second, at + "." + k, param);
      random = true;
    } else {
      fail(path, kv.first, at + "." + k,
           "unknown key (expected key and one of: values, uniform, log_uniform, normal)");
    }
  }
  if (kinds != 1) {
    fail(path, p, at, "needs exactly one of: values, uniform, log_uniform, normal");
  }
  return param;
}

// The parameters, each key once, and the sweep's size: samples > 1 needs a draw to vary, and
// the runs (the grid's product times samples) stay within kMaxSweepRuns.
void read_parameters(const std::string& path, const YAML::Node& root, SweepSpec& spec) {
  const YAML::Node params = root["parameters"];
  if (!params || !params.IsSequence() || params.size() == 0) {
    fail(path, params ? params : root, "parameters", "expected a list of parameters");
  }
  double runs = static_cast<double>(spec.samples);
  bool random = false;
  for (std::size_t i = 0; i < params.size(); ++i) {
    const YAML::Node p = params[i];
    const std::string at = "parameters[" + std::to_string(i) + "]";
    SweepParameter param = read_parameter(path, p, at, runs, random);
    for (const SweepParameter& other : spec.parameters) {
      if (other.key == param.key) fail(path, p["key"], at + ".key", "'" + param.key + "' twice");
    }
    spec.parameters.push_back(std::move(param));
  }
  if (spec.samples > 1 && !random) {
    fail(path, root["samples"], "samples", "more than 1 needs a random parameter");
  }
  if (!(runs <= kMaxSweepRuns)) {
    fail(path, params, "parameters",
         "the sweep would have " + common::format_number(runs) + " runs, more than 1e7");
  }
}

// A random parameter's value at the centre of its distribution (the mean of a normal, the
// middle of a uniform range, the geometric middle of a log-uniform one), as flow text: what the
// check before the first run puts in for it (a draw's own validity is checked when it runs).
std::string centre_text(const SweepParameter& p) {
  std::string text = p.vector ? "[" : "";
  for (std::size_t e = 0; e < p.a.size(); ++e) {
    const double x = p.kind == SweepParameter::Kind::kNormal       ? p.a[e]
                     : p.kind == SweepParameter::Kind::kLogUniform ? std::sqrt(p.a[e] * p.b[e])
                                                                   : 0.5 * (p.a[e] + p.b[e]);
    if (e > 0) text += ", ";
    text += common::format_number(x);
  }
  return text + (p.vector ? "]" : "");
}

// Every grid point validated as it will run, all its keys together (a grid over duration with
// metrics.settle_time beside it is checked point by point, never a value against the base
// alone), random parameters at their centre: a typo in a key or a value is found now, not after
// hours of runs. The error names the parameter's value when the point has one parameter, else
// the point and its values.
void check_against_base(const std::string& path, const YAML::Node& root, SweepSpec& spec,
                        const std::atomic<bool>* stop) {
  try {
    spec.base_setup = scenario::load_setup(spec.base);
  } catch (const scenario::ScenarioError& e) {
    fail(path, root["base"], "base", std::string("the base scenario: ") + e.what());
  }
  const YAML::Node params = root["parameters"];
  const long points = spec.runs() / spec.samples;
  for (long g = 0; g < points; ++g) {
    if (stop && stop->load()) throw StudyInterrupted("stopped while the grid points were checked");
    const std::vector<std::string> values = spec.values(g * spec.samples);
    std::vector<scenario::Override> set;
    std::string listed;
    for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
      const SweepParameter& p = spec.parameters[k];
      const std::string text = p.kind == SweepParameter::Kind::kValues ? values[k] : centre_text(p);
      set.push_back({p.key + "=" + text});
      if (k > 0) listed += ", ";
      listed += p.key;
      listed += '=';
      listed += text.substr(0, 64);
    }
    try {
      (void)scenario::load_setup(spec.base, set, spec.base_setup.get());
    } catch (const scenario::ScenarioError& e) {
      if (spec.parameters.size() == 1) {
        const bool grid = spec.parameters[0].kind == SweepParameter::Kind::kValues;
        fail(path, params[0], "parameters[0]",
             (grid ? "value " + std::to_string(g) : std::string("the centre value")) + " (" +
                 set[0].text.substr(spec.parameters[0].key.size() + 1, 64) + "): " + e.what());
      }
      fail(path, params, "parameters",
           "grid point " + std::to_string(g) + " (" + listed + "): " + e.what());
    }
  }
}

}  // namespace

SweepSpec load_sweep(const std::string& path, const std::atomic<bool>* stop) {
  SweepSpec spec;
  spec.source = path;
  const YAML::Node root = read_root(path, spec.text);
  read_base_seed_samples(path, root, spec);
  read_parameters(path, root, spec);
  check_against_base(path, root, spec, stop);
  return spec;
}

}  // namespace pera::studies
