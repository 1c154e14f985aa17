#include "pera/studies/sweep.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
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
#include "pera/common/printable_text.hpp"
#include "pera/common/progress_bar.hpp"
#include "pera/io/run_figures.hpp"
#include "pera/io/run_output.hpp"
#include "pera/io/study_folder.hpp"
#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_loader.hpp"

namespace pera::studies {
namespace {

namespace fs = std::filesystem;

// The folder's marker: says it is a sweep folder and of which sweep (a hash of the sweep file),
// so that a rerun resumes only its own sweep and merge refuses shards of another.
const std::string kMarker = io::StudyFolder::marker_name("sweep");

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : s) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

// The sweep's identity, in the folder's marker and in every record: a hash of its file's bytes
// and of the base scenario as resolved (a base edited between two calls is another sweep: its
// records must not be mixed). The files the base names (URDFs) are not in it.
std::string sweep_hash(const SweepSpec& spec) {
  std::string identity = spec.text;
  identity += '\0';
  if (spec.base_setup) identity += spec.base_setup->scenario().resolved_yaml;
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a(identity)));
  return buf;
}

// The marker without its sweep_file line: the same sweep reached by another path (a copied
// folder, a symlinked checkout) is still this sweep.
std::string marker_identity(const std::string& marker) {
  return marker.substr(0, marker.find("sweep_file: "));
}

std::string marker_text(const SweepSpec& spec, long shard, long shards) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "sweep_hash: %s\nruns: %ld\nshard: %ld\nshards: %ld\n",
                sweep_hash(spec).c_str(), spec.runs(), shard, shards);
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

// The run a record's file name is for (run_NNNNNNN.txt), or -1 for another name.
long run_of_record_name(const std::string& name) {
  if (name.size() != 15 || name.rfind("run_", 0) != 0 || name.compare(11, 4, ".txt") != 0) {
    return -1;
  }
  long run = 0;
  for (std::size_t k = 4; k < 11; ++k) {
    if (name[k] < '0' || name[k] > '9') return -1;
    run = run * 10 + (name[k] - '0');
  }
  return run;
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

// A record: "run\t12", "sweep\t<the sweep's hash>", "status\tcompleted", then one
// "key\tvalue" line a metric. The run and the hash are checked on read: a record copied from
// another run's file or another sweep's folder is found, not taken for this run's.
std::string format_record(const SweepRecord& r, const std::string& hash) {
  std::string s =
      "run\t" + std::to_string(r.run) + "\nsweep\t" + hash + "\nstatus\t" + r.status + "\n";
  for (const auto& [k, v] : r.metrics) s += k + "\t" + v + "\n";
  return s;
}

struct ParsedRecord {
  SweepRecord record;
  std::string hash;
};

std::optional<ParsedRecord> parse_record(const std::string& text) {
  ParsedRecord p;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    const auto tab = line.find('\t');
    if (tab == std::string::npos) return std::nullopt;
    const std::string k = line.substr(0, tab), v = line.substr(tab + 1);
    if (n == 0) {
      long run = -1;
      const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), run);
      if (k != "run" || ec != std::errc() || end != v.data() + v.size() || run < 0) {
        return std::nullopt;
      }
      p.record.run = run;
    } else if (n == 1) {
      if (k != "sweep") return std::nullopt;
      p.hash = v;
    } else if (n == 2) {
      // The statuses a record is written with; anything else is not one of pera's records.
      if (k != "status" || (v != "completed" && v != "failed" && v != "invalid")) {
        return std::nullopt;
      }
      p.record.status = v;
    } else {
      p.record.metrics.emplace_back(k, v);
    }
    ++n;
  }
  if (n < 3) return std::nullopt;
  return p;
}

}  // namespace

io::StudyFolder claim_sweep_folder(const SweepSpec& spec, const std::string& dir, long shard,
                                   long shards) {
  const std::string want = marker_text(spec, shard, shards);
  try {
    io::StudyFolder folder = io::StudyFolder::claim(
        dir, "sweep", want,
        [&](const std::string& have) {
          if (marker_identity(have) == marker_identity(want)) return std::string();
          return "it holds another sweep, another version of its file or base, or another "
                 "shard of it (" +
                 io::StudyFolder::marker_name("sweep") + " differs)";
        },
        {"records", "plots"});
    folder.subfolder("records");
    return folder;
  } catch (const io::StudyFolderError& e) {
    throw SweepError(e.what());
  } catch (const common::OutputError& e) {
    throw SweepError(e.what());
  }
}

namespace {

// A completed run's max |error| after settle over the joints (a non-finite one as infinity: it
// is worse than any number); infinity for a run that did not complete.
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

// The sweep's pass bound: the base scenario's metrics.error_threshold (0.05 rad by default).
double threshold_of(const SweepSpec& spec) {
  return spec.base_setup ? spec.base_setup->scenario().error_threshold : kSweepErrorBound;
}

bool passed(const SweepRecord& r, double threshold) {
  if (!(headline(r) < threshold)) return false;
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

// The worst run is the worst completed one (the largest headline; the first of equals): a failed
// run has no error to compare, and is reported as the first failed run instead. -1 if no run
// completed.
long worst_completed(const std::vector<SweepRecord>& records) {
  long worst = -1;
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (records[i].status != "completed") continue;
    if (worst < 0 || headline(records[i]) > headline(records[static_cast<std::size_t>(worst)])) {
      worst = static_cast<long>(i);
    }
  }
  return worst;
}

// The index of the first record with this status, -1 if none.
long first_with_status(const std::vector<SweepRecord>& records, const std::string& status) {
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (records[i].status == status) return static_cast<long>(i);
  }
  return -1;
}

std::string metric_of(const SweepRecord& r, const std::string& key) {
  for (const auto& [k, v] : r.metrics) {
    if (k == key) return v;
  }
  return "";
}

void emit_parameters(YAML::Emitter& out, const SweepSpec& spec, long run) {
  out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
  const std::vector<std::string> values = spec.values(run);
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    out << YAML::Key << spec.parameters[k].key << YAML::Value << YAML::Load(values[k]);
  }
  out << YAML::EndMap;
}

// summary.yaml's entry for the first failed or invalid run: its index, why, its parameters.
void emit_first(YAML::Emitter& out, const SweepSpec& spec, const std::vector<SweepRecord>& records,
                const std::string& status, const std::string& key) {
  const long i = first_with_status(records, status);
  if (i < 0) return;
  const SweepRecord& r = records[static_cast<std::size_t>(i)];
  out << YAML::Key << key << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "run" << YAML::Value << r.run;
  out << YAML::Key << "failure" << YAML::Value << metric_of(r, "failure");
  emit_parameters(out, spec, r.run);
  out << YAML::EndMap;
}

// A scenario that reruns run `run` (worst.yaml, failed.yaml) into dir/name; a stale one from an
// earlier sweep into the folder is removed when there is no such run.
void write_rerun_file(const SweepSpec& spec, long run, const fs::path& dir, const std::string& name,
                      const std::string& what) {
  const fs::path path = dir / (name + ".yaml");
  if (run < 0) {
    std::error_code ec;
    fs::remove(path, ec);
    return;
  }
  std::vector<scenario::Override> set;
  for (const std::string& o : spec.overrides(run)) set.push_back({o});
  common::write_file_atomically(
      path.string(),
      standalone_scenario(spec.base, set, spec.base_setup->scenario().name + "_sweep_" + name,
                          what + " of the sweep " + spec.source + " (run " + std::to_string(run) +
                              "): pera run " + name + ".yaml"));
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
  } catch (const scenario::ScenarioError& e) {
    // The values do not make a valid scenario (a random draw outside a key's range, a grid point
    // whose keys contradict each other): not a run that failed, a run that could not start.
    r.status = "invalid";
    r.metrics = {{"failure", e.what()}};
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

io::StudyFolder merge_records(const SweepSpec& spec, const std::vector<std::string>& shard_dirs,
                              const std::string& out_dir) {
  // The shards first: a bad shard refuses the merge before its folder is made or touched.
  const std::vector<SweepRecord> records = collect_records(spec, shard_dirs);
  io::StudyFolder out = claim_sweep_folder(spec, out_dir, 0, 1);
  const fs::path records_dir = out.subfolder("records");
  const std::string hash = sweep_hash(spec);
  for (const SweepRecord& r : records) {
    common::write_file_atomically((records_dir / record_name(r.run)).string(),
                                  format_record(r, hash));
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> flatten_summary(const std::string& yaml) {
  std::vector<std::pair<std::string, std::string>> all, out;
  flatten(YAML::Load(yaml), "", all);
  for (auto& kv : all) {
    if (kv.first != "scenario" && kv.first != "status") out.push_back(std::move(kv));
  }
  return out;
}

namespace {

// The runs of this shard that have a record in `records_dir`, by the records' file names (one
// listing of the folder, not a stat a run: a sweep of 1e7 runs resumes at once). A record's
// content is checked when the outputs are made (collect_records). Polls `stop`: false if it
// came.
bool find_recorded(const fs::path& records_dir, const SweepSpec& spec, const SweepOptions& options,
                   std::vector<char>& recorded) {
  recorded.assign(static_cast<std::size_t>(spec.runs()), 0);
  std::error_code ec;
  long seen = 0;
  for (fs::directory_iterator it(records_dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (++seen % 4096 == 0 && options.stop && options.stop->load()) return false;
    const long run = run_of_record_name(it->path().filename().string());
    if (run >= 0 && run < spec.runs() && run % options.shards == options.shard) {
      recorded[static_cast<std::size_t>(run)] = 1;
    }
  }
  if (ec) throw common::OutputError("cannot list " + records_dir.string() + ": " + ec.message());
  return true;
}

}  // namespace

SweepProgress run_sweep(const SweepSpec& spec, const io::StudyFolder& folder,
                        const SweepOptions& options) {
  const fs::path records_dir = folder.subfolder("records");
  SweepProgress progress;
  std::vector<char> recorded;
  if (!find_recorded(records_dir, spec, options, recorded)) {
    progress.interrupted = true;
    return progress;
  }
  std::vector<long> todo;
  for (long i = options.shard; i < spec.runs(); i += options.shards) {
    if (recorded[static_cast<std::size_t>(i)]) {
      ++progress.resumed;
    } else {
      todo.push_back(i);
    }
  }
  recorded = {};
  progress.done = progress.resumed;
  const long share = progress.resumed + static_cast<long>(todo.size());
  const int threads = std::max(
      1, std::min(options.threads > 0 ? options.threads
                                      : static_cast<int>(std::thread::hardware_concurrency()),
                  static_cast<int>(std::max<std::size_t>(1, todo.size()))));
  const std::string hash = sweep_hash(spec);
  std::atomic<std::size_t> next{0};
  std::atomic<long> done{progress.done};
  std::atomic<bool> write_failed{false};
  std::mutex io;
  std::string error;
  common::ProgressBar bar("sweep", "runs", share, progress.resumed, options.quiet);
  auto worker = [&] {
    for (;;) {
      if ((options.stop && options.stop->load()) || write_failed.load()) return;
      const std::size_t k = next.fetch_add(1);
      if (k >= todo.size()) return;
      const SweepRecord r = run_one(spec, todo[k], options.stop);
      if (r.status == "interrupted") return;
      try {
        common::write_file_atomically((records_dir / record_name(r.run)).string(),
                                      format_record(r, hash));
      } catch (const std::exception& e) {
        // A full disk or a folder gone: no run after this one could be kept either.
        write_failed = true;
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
  if (!error.empty()) {
    throw common::OutputError(
        "a run's record could not be written (the runs recorded before it "
        "are kept: rerun to resume): " +
        error);
  }
  progress.done = done.load();
  progress.interrupted = progress.done < share;
  return progress;
}

SweepProgress run_sweep(const SweepSpec& spec, const std::string& dir,
                        const SweepOptions& options) {
  const io::StudyFolder folder = claim_sweep_folder(spec, dir, options.shard, options.shards);
  return run_sweep(spec, folder, options);
}

std::vector<SweepRecord> collect_records(const SweepSpec& spec,
                                         const std::vector<std::string>& dirs) {
  std::vector<std::optional<SweepRecord>> by_run(static_cast<std::size_t>(spec.runs()));
  const std::string hash = sweep_hash(spec);
  const std::string hash_line = "sweep_hash: " + hash + "\n";
  std::vector<std::pair<std::string, std::string>> bad;  // record file, what is wrong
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
      const long named = run_of_record_name(name);
      if (named < 0) continue;
      const std::optional<ParsedRecord> p = parse_record(read_small(e.path()));
      std::string why;
      if (!p || named >= spec.runs()) {
        why =
            "not a record of this sweep (damaged, or from a pera older than records with the "
            "sweep's hash)";
      } else if (p->hash != hash) {
        why = "a record of another sweep (its sweep hash " + common::printable(p->hash) +
              " is not " + hash + ")";
      } else if (p->record.run != named) {
        why = "holds run " + std::to_string(p->record.run) + "'s record, not run " +
              std::to_string(named) + "'s";
      }
      if (!why.empty()) {
        bad.emplace_back(e.path().string(), why);
        continue;
      }
      auto& slot = by_run[static_cast<std::size_t>(named)];
      if (slot && format_record(*slot, hash) != format_record(p->record, hash)) {
        throw SweepError("run " + std::to_string(named) + " has two different records (" + d + ")");
      }
      slot = p->record;
    }
  }
  // Every bad record at once, each way out the same: a rerun runs every run whose record is
  // missing, so deleting the bad ones always gets the sweep going again.
  if (!bad.empty()) {
    std::sort(bad.begin(), bad.end());
    if (bad.size() == 1) {
      throw SweepError(bad[0].first + ": " + bad[0].second +
                       ": delete it and rerun the sweep to run that run again");
    }
    throw SweepError(std::to_string(bad.size()) + " record files are bad (the first, " +
                     bad[0].first + ": " + bad[0].second +
                     "): delete them and rerun the sweep to run those runs again");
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
  long completed = 0, failed = 0, passed_count = 0;
  for (const SweepRecord& r : records) {
    completed += r.status == "completed";
    failed += r.status == "failed";
    passed_count += passed(r, threshold_of(spec));
  }
  const std::string bound = common::format_number(threshold_of(spec));
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "runs" << YAML::Value << static_cast<long>(records.size());
  out << YAML::Key << "completed" << YAML::Value << completed;
  out << YAML::Key << "failed" << YAML::Value << failed;
  out << YAML::Key << "invalid" << YAML::Value
      << static_cast<long>(records.size()) - completed - failed;
  out << YAML::Key << "passed" << YAML::Value << passed_count;
  out << YAML::Key << "pass_rule" << YAML::Value
      << "completed, max |error| after settle below " + bound +
             " rad on every joint, no clamped tick";
  out << YAML::Key << "error_threshold_rad" << YAML::Value << bound;
  out << YAML::Key << "worst" << YAML::Value;
  if (const long w = worst_completed(records); w >= 0) {
    const SweepRecord& worst = records[static_cast<std::size_t>(w)];
    out << YAML::BeginMap;
    out << YAML::Key << "run" << YAML::Value << worst.run;
    const double h = headline(worst);
    out << YAML::Key << "max_abs_error_after_settle_rad" << YAML::Value;
    if (std::isfinite(h)) {
      out << common::format_number(h);
    } else {
      out << YAML::Null;
    }
    emit_parameters(out, spec, worst.run);
    out << YAML::EndMap;
  } else {
    out << YAML::Null;  // no run completed: nothing to compare
  }
  emit_first(out, spec, records, "failed", "first_failed");
  emit_first(out, spec, records, "invalid", "first_invalid");
  out << YAML::EndMap;
  return "# pera sweep summary: the runs' metrics are in runs.csv; worst.yaml reruns the worst "
         "completed run, failed.yaml the first failed one.\n" +
         std::string(out.c_str()) + "\n";
}

std::vector<std::string> write_sweep_outputs(const SweepSpec& spec,
                                             const std::vector<SweepRecord>& records,
                                             const std::string& dir_text) {
  const fs::path dir(dir_text);
  const std::string shown = common::without_control_characters(dir_text);  // as printed
  common::write_file_atomically((dir / "runs.csv").string(), format_runs_csv(spec, records));
  common::write_file_atomically((dir / "summary.yaml").string(),
                                format_sweep_summary(spec, records));
  // worst.yaml and failed.yaml: the base scenario with that run's values, its URDFs and a csv
  // trajectory's file as absolute paths so that it runs from wherever the folder is. An invalid
  // run gets none: its values make no scenario (summary.yaml says why).
  const long worst = worst_completed(records);
  const long failed = first_with_status(records, "failed");
  const long invalid = first_with_status(records, "invalid");
  write_rerun_file(spec, worst, dir, "worst", "The worst completed run");
  write_rerun_file(spec, failed, dir, "failed", "The first failed run");
  long passed_count = 0, failed_count = 0, invalid_count = 0;
  for (const SweepRecord& r : records) {
    passed_count += passed(r, threshold_of(spec));
    failed_count += r.status == "failed";
    invalid_count += r.status == "invalid";
  }
  std::string line = std::to_string(records.size()) + " runs, " + std::to_string(passed_count) +
                     " passed (below " + common::format_number(threshold_of(spec)) +
                     " rad after settle, no clamping); ";
  line += worst >= 0 ? "worst: run " + std::to_string(worst) + " (" + shown + "/worst.yaml)"
                     : std::string("no run completed");
  std::vector<std::string> lines{line};
  if (failed >= 0) {
    lines.push_back(std::to_string(failed_count) + " failed; the first, run " +
                    std::to_string(failed) + ", reruns with " + shown + "/failed.yaml");
  }
  if (invalid >= 0) {
    lines.push_back(std::to_string(invalid_count) + " invalid (values that make no scenario); " +
                    "the first, run " + std::to_string(invalid) + ": " +
                    common::without_control_characters(
                        metric_of(records[static_cast<std::size_t>(invalid)], "failure")));
  }
  const io::FiguresOutcome plots = io::make_sweep_plots(dir_text);
  lines.push_back(common::without_control_characters(plots.message));
  return lines;
}

}  // namespace pera::studies
