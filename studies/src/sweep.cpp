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
#include "sweep_records.hpp"

namespace pera::studies {

using namespace detail;

namespace {

namespace fs = std::filesystem;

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

}  // namespace pera::studies
