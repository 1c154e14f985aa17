#include "sweep_records.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <sstream>

#include "pera/common/atomic_file.hpp"
#include "pera/common/bounded_file.hpp"
#include "pera/common/printable_text.hpp"

namespace pera::studies {
namespace detail {

namespace fs = std::filesystem;

namespace {

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : s) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

}  // namespace

std::string sweep_hash(const SweepSpec& spec) {
  std::string identity = spec.text;
  identity += '\0';
  if (spec.base_setup) identity += spec.base_setup->scenario().resolved_yaml;
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a(identity)));
  return buf;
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

std::string format_record(const SweepRecord& r, const std::string& hash) {
  std::string s =
      "run\t" + std::to_string(r.run) + "\nsweep\t" + hash + "\nstatus\t" + r.status + "\n";
  for (const auto& [k, v] : r.metrics) s += k + "\t" + v + "\n";
  return s;
}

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

}  // namespace detail

using namespace detail;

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

}  // namespace pera::studies
