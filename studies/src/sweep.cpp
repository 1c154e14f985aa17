#include "pera/studies/sweep.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "pera/common/atomic_file.hpp"
#include "pera/common/bounded_file.hpp"
#include "pera/common/number_text.hpp"
#include "pera/common/progress_bar.hpp"
#include "pera/io/run_figures.hpp"
#include "pera/io/run_output.hpp"
#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_loader.hpp"

namespace pera::studies {
namespace {

namespace fs = std::filesystem;

// The folder's marker: says it is a sweep folder and of which sweep (a hash of the sweep file),
// so that a rerun resumes only its own sweep and merge refuses shards of another.
constexpr const char* kMarker = ".pera-sweep";

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : s) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

std::string marker_text(const SweepSpec& spec, long shard, long shards) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "sweep_hash: %016llx\nruns: %ld\nshard: %ld\nshards: %ld\n",
                static_cast<unsigned long long>(fnv1a(spec.text)), spec.runs(), shard, shards);
  return buf + ("sweep_file: " + fs::absolute(spec.source).lexically_normal().string() + "\n");
}

std::string read_small(const fs::path& p) {
  std::string text;
  common::read_bounded_file(p.string(), 1 << 20, text);
  return text;
}

std::string record_name(long run) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "run_%07ld.txt", run);
  return buf;
}

void flatten(const YAML::Node& node, const std::string& path,
             std::vector<std::pair<std::string, std::string>>& out) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      for (const auto& kv : node) {
        const std::string key = kv.first.Scalar();
        flatten(kv.second, path.empty() ? key : path + "." + key, out);
      }
      break;
    case YAML::NodeType::Sequence:
      for (std::size_t i = 0; i < node.size(); ++i) {
        flatten(node[i], path + "[" + std::to_string(i) + "]", out);
      }
      break;
    case YAML::NodeType::Scalar:
      out.emplace_back(path, node.Scalar());
      break;
    default:
      out.emplace_back(path, "");
  }
}

// A record: "run\t12", "status\tcompleted", then one "key\tvalue" line a metric.
std::string format_record(const SweepRecord& r) {
  std::string s = "run\t" + std::to_string(r.run) + "\nstatus\t" + r.status + "\n";
  for (const auto& [k, v] : r.metrics) s += k + "\t" + v + "\n";
  return s;
}

std::optional<SweepRecord> parse_record(const std::string& text) {
  SweepRecord r;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    const auto tab = line.find('\t');
    if (tab == std::string::npos) return std::nullopt;
    const std::string k = line.substr(0, tab), v = line.substr(tab + 1);
    if (n == 0) {
      if (k != "run") return std::nullopt;
      r.run = std::stol(v);
    } else if (n == 1) {
      if (k != "status") return std::nullopt;
      r.status = v;
    } else {
      r.metrics.emplace_back(k, v);
    }
    ++n;
  }
  if (n < 2) return std::nullopt;
  return r;
}

// Opens (creating) the folder for this sweep: new, empty, or already this sweep's.
void claim_folder(const SweepSpec& spec, const fs::path& dir, long shard, long shards) {
  std::error_code ec;
  fs::create_directories(dir / "records", ec);
  if (ec) throw SweepError(dir.string() + ": cannot create the folder: " + ec.message());
  const std::string want = marker_text(spec, shard, shards);
  if (fs::exists(dir / kMarker)) {
    const std::string have = read_small(dir / kMarker);
    if (have != want) {
      throw SweepError(dir.string() + ": holds another sweep or another shard of it (" +
                       (dir / kMarker).string() + " differs); use another --out");
    }
    return;
  }
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename() != "records") {
      throw SweepError(dir.string() + ": not empty and not a sweep folder (it holds " +
                       e.path().filename().string() + ")");
    }
  }
  common::write_file_atomically((dir / kMarker).string(), want);
}

// The worst run: a failed one (the first), else the largest max |error| after settle.
double headline(const SweepRecord& r) {
  if (r.status != "completed") return INFINITY;
  double worst = 0.0;
  bool any = false;
  for (const auto& [k, v] : r.metrics) {
    if (k.rfind("tracking_error.max_abs_after_settle_rad[", 0) == 0) {
      any = true;
      const double x = std::strtod(v.c_str(), nullptr);
      worst = std::isnan(x) ? INFINITY : std::max(worst, x);
    }
  }
  return any ? worst : INFINITY;
}

bool passed(const SweepRecord& r) {
  if (!(headline(r) < kSweepErrorBound)) return false;
  for (const auto& [k, v] : r.metrics) {
    if (k.rfind("torque.clamp_count[", 0) == 0 && v != "0") return false;
  }
  return true;
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

long worst_index(const std::vector<SweepRecord>& records) {
  long worst = 0;
  for (std::size_t i = 1; i < records.size(); ++i) {
    if (headline(records[i]) > headline(records[static_cast<std::size_t>(worst)])) {
      worst = static_cast<long>(i);
    }
  }
  return worst;
}

SweepRecord run_one(const SweepSpec& spec, long i, const std::atomic<bool>* stop) {
  std::vector<scenario::Override> set;
  for (const std::string& o : spec.overrides(i)) set.push_back({o});
  SweepRecord r = run_in_memory(spec.base, set, stop, spec.base_setup.get());
  r.run = i;
  return r;
}

}  // namespace

SweepRecord run_in_memory(const std::string& base, const std::vector<scenario::Override>& set,
                          const std::atomic<bool>* stop, const scenario::Setup* previous) {
  SweepRecord r;
  try {
    const std::shared_ptr<const scenario::Setup> setup = scenario::load_setup(base, set, previous);
    const scenario::Scenario& s = setup->scenario();
    scenario::RunParts parts = setup->make_parts();
    sim::RunSettings settings = scenario::run_settings(s);
    settings.keep_rows = false;
    settings.stop = stop;
    const sim::Result result = scenario::run_scenario(*setup, parts, settings);
    if (result.status.interrupted) {
      r.status = "interrupted";
      return r;
    }
    r.status = result.status.completed ? "completed" : "failed";
    r.values = io::flatten(io::run_summary(s, result));
    for (const auto& [key, value] : r.values) r.metrics.emplace_back(key, value.cell());
  } catch (const std::exception& e) {
    r.status = "failed";
    r.metrics = {{"failure", e.what()}};
  }
  return r;
}

std::string standalone_scenario(const std::string& base, std::vector<scenario::Override> set,
                                const std::string& name, const std::string& comment) {
  const scenario::Scenario first = scenario::load_spec(base, set);
  if (first.plant.model.kind == scenario::ModelKind::kUrdf) {
    set.push_back({"plant.urdf=" + fs::absolute(first.plant.model.urdf).string()});
  }
  if (first.controller.model.kind == scenario::ModelKind::kUrdf) {
    set.push_back({"controller.urdf=" + fs::absolute(first.controller.model.urdf).string()});
  }
  if (first.trajectory.kind == scenario::TrajectoryKind::kCsv) {
    set.push_back({"trajectory.file=" + fs::absolute(first.trajectory.file).string()});
  }
  set.push_back({"name=" + name});
  return "# " + comment + "\n" + scenario::load_spec(base, set).resolved_yaml;
}

std::string sweep_file_of(const std::string& dir) {
  const fs::path marker = fs::path(dir) / kMarker;
  if (!fs::exists(marker)) throw SweepError(dir + ": not a sweep folder (no " + kMarker + ")");
  std::istringstream in(read_small(marker));
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("sweep_file: ", 0) == 0) return line.substr(12);
  }
  throw SweepError(marker.string() + ": names no sweep file");
}

void merge_records(const SweepSpec& spec, const std::vector<std::string>& shard_dirs,
                   const std::string& out) {
  const std::vector<SweepRecord> records = collect_records(spec, shard_dirs);
  claim_folder(spec, out, 0, 1);
  for (const SweepRecord& r : records) {
    common::write_file_atomically((fs::path(out) / "records" / record_name(r.run)).string(),
                                  format_record(r));
  }
}

std::vector<std::pair<std::string, std::string>> flatten_summary(const std::string& yaml) {
  std::vector<std::pair<std::string, std::string>> all, out;
  flatten(YAML::Load(yaml), "", all);
  for (auto& kv : all) {
    if (kv.first != "scenario" && kv.first != "status") out.push_back(std::move(kv));
  }
  return out;
}

SweepProgress run_sweep(const SweepSpec& spec, const std::string& dir_text,
                        const SweepOptions& options) {
  const fs::path dir(dir_text);
  claim_folder(spec, dir, options.shard, options.shards);
  std::vector<long> todo;
  SweepProgress progress;
  for (long i = options.shard; i < spec.runs(); i += options.shards) {
    if (fs::exists(dir / "records" / record_name(i))) {
      ++progress.resumed;
    } else {
      todo.push_back(i);
    }
  }
  progress.done = progress.resumed;
  const long share = progress.resumed + static_cast<long>(todo.size());
  const int threads = std::max(
      1, std::min(options.threads > 0 ? options.threads
                                      : static_cast<int>(std::thread::hardware_concurrency()),
                  static_cast<int>(std::max<std::size_t>(1, todo.size()))));
  std::atomic<std::size_t> next{0};
  std::atomic<long> done{progress.done};
  std::mutex io;
  std::string error;
  common::ProgressBar bar("sweep", "runs", share, progress.resumed, options.quiet);
  auto worker = [&] {
    for (;;) {
      if (options.stop && options.stop->load()) return;
      const std::size_t k = next.fetch_add(1);
      if (k >= todo.size()) return;
      const SweepRecord r = run_one(spec, todo[k], options.stop);
      if (r.status == "interrupted") return;
      try {
        common::write_file_atomically((dir / "records" / record_name(r.run)).string(),
                                      format_record(r));
      } catch (const std::exception& e) {
        const std::lock_guard lock(io);
        if (error.empty()) error = e.what();
        return;
      }
      const long d = ++done;
      const std::lock_guard lock(io);
      bar.update(d);
    }
  };
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  progress.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.threads = threads;
  if (!error.empty()) throw SweepError("a run's record could not be written: " + error);
  progress.done = done.load();
  progress.interrupted = progress.done < share;
  return progress;
}

std::vector<SweepRecord> collect_records(const SweepSpec& spec,
                                         const std::vector<std::string>& dirs) {
  std::vector<std::optional<SweepRecord>> by_run(static_cast<std::size_t>(spec.runs()));
  const std::string hash_line = marker_text(spec, 0, 1).substr(0, 29);  // "sweep_hash: ..."
  for (const std::string& d : dirs) {
    const fs::path dir(d);
    if (!fs::exists(dir / kMarker))
      throw SweepError(d + ": not a sweep folder (no " + kMarker + ")");
    if (read_small(dir / kMarker).rfind(hash_line, 0) != 0) {
      throw SweepError(d + ": a folder of another sweep (or of another version of its file)");
    }
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir / "records", ec)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("run_", 0) != 0 || e.path().extension() != ".txt") continue;
      const std::optional<SweepRecord> r = parse_record(read_small(e.path()));
      if (!r || r->run < 0 || r->run >= spec.runs()) {
        throw SweepError(e.path().string() + ": not a record of this sweep");
      }
      auto& slot = by_run[static_cast<std::size_t>(r->run)];
      if (slot && format_record(*slot) != format_record(*r)) {
        throw SweepError("run " + std::to_string(r->run) + " has two different records (" + d +
                         ")");
      }
      slot = *r;
    }
  }
  std::vector<SweepRecord> out;
  long missing = 0, first_missing = -1;
  for (std::size_t i = 0; i < by_run.size(); ++i) {
    if (by_run[i]) {
      out.push_back(*by_run[i]);
    } else if (missing++ == 0) {
      first_missing = static_cast<long>(i);
    }
  }
  if (missing > 0) {
    throw SweepError(std::to_string(missing) + " of " + std::to_string(spec.runs()) +
                     " runs have no record (the first: run " + std::to_string(first_missing) +
                     "): run the missing shards, or rerun the sweep to resume it");
  }
  return out;
}

std::string format_runs_csv(const SweepSpec& spec, const std::vector<SweepRecord>& records) {
  // The metric columns: every key any run has, in the order they first appear (runs in order).
  std::vector<std::string> keys;
  std::map<std::string, std::size_t> index;
  for (const SweepRecord& r : records) {
    for (const auto& kv : r.metrics) {
      if (index.emplace(kv.first, keys.size()).second) keys.push_back(kv.first);
    }
  }
  std::string out = "run";
  // Cells appended in place ("," then the cell): a temporary "," + cell trips a false
  // -Wrestrict in GCC 12's std::string.
  auto cell = [&out](const std::string& text) {
    out += ',';
    out += csv_cell(text);
  };
  for (const SweepParameter& p : spec.parameters) cell(p.key);
  cell("status");
  for (const std::string& k : keys) cell(k);
  out += '\n';
  for (const SweepRecord& r : records) {
    out += std::to_string(r.run);
    for (const std::string& v : spec.values(r.run)) cell(v);
    cell(r.status);
    std::vector<const std::string*> row(keys.size(), nullptr);
    for (const auto& kv : r.metrics) row[index[kv.first]] = &kv.second;
    for (const std::string* v : row) cell(v ? *v : std::string());
    out += '\n';
  }
  return out;
}

std::string format_sweep_summary(const SweepSpec& spec, const std::vector<SweepRecord>& records) {
  long completed = 0, passed_count = 0;
  for (const SweepRecord& r : records) {
    completed += r.status == "completed";
    passed_count += passed(r);
  }
  const long w = worst_index(records);
  const SweepRecord& worst = records[static_cast<std::size_t>(w)];
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "runs" << YAML::Value << static_cast<long>(records.size());
  out << YAML::Key << "completed" << YAML::Value << completed;
  out << YAML::Key << "failed" << YAML::Value << static_cast<long>(records.size()) - completed;
  out << YAML::Key << "passed" << YAML::Value << passed_count;
  out << YAML::Key << "pass_rule" << YAML::Value
      << "completed, max |error| after settle below 0.05 rad on every joint, no clamped tick";
  out << YAML::Key << "worst" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "run" << YAML::Value << worst.run;
  out << YAML::Key << "status" << YAML::Value << worst.status;
  const double h = headline(worst);
  out << YAML::Key << "max_abs_error_after_settle_rad" << YAML::Value;
  if (std::isfinite(h)) {
    out << common::format_number(h);
  } else {
    out << YAML::Null;
  }
  out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
  const std::vector<std::string> values = spec.values(worst.run);
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    out << YAML::Key << spec.parameters[k].key << YAML::Value << YAML::Load(values[k]);
  }
  out << YAML::EndMap << YAML::EndMap << YAML::EndMap;
  return "# pera sweep summary: the runs' metrics are in runs.csv; worst.yaml reruns the worst.\n" +
         std::string(out.c_str()) + "\n";
}

std::vector<std::string> write_sweep_outputs(const SweepSpec& spec,
                                             const std::vector<SweepRecord>& records,
                                             const std::string& dir_text) {
  const fs::path dir(dir_text);
  std::vector<std::string> lines;
  common::write_file_atomically((dir / "runs.csv").string(), format_runs_csv(spec, records));
  common::write_file_atomically((dir / "summary.yaml").string(),
                                format_sweep_summary(spec, records));
  // worst.yaml: the base scenario with the worst run's values, its URDFs and a csv trajectory's
  // file as absolute paths so that it runs from wherever the folder is.
  const long w = worst_index(records);
  std::vector<scenario::Override> set;
  for (const std::string& o : spec.overrides(w)) set.push_back({o});
  common::write_file_atomically(
      (dir / "worst.yaml").string(),
      standalone_scenario(spec.base, set, spec.base_setup->scenario().name + "_sweep_worst",
                          "The worst run of the sweep " + spec.source + " (run " +
                              std::to_string(w) + "): pera run worst.yaml"));
  long passed_count = 0;
  for (const SweepRecord& r : records) passed_count += passed(r);
  lines.push_back(std::to_string(records.size()) + " runs, " + std::to_string(passed_count) +
                  " passed (below 0.05 rad after settle, no clamping); worst: run " +
                  std::to_string(w) + " (" + dir_text + "/worst.yaml)");
  const io::FiguresOutcome plots = io::make_sweep_plots(dir_text);
  lines.push_back(plots.message);
  return lines;
}

}  // namespace pera::studies
