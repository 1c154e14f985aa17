#pragma once

// A sweep's records: one small text file a run (records/run_NNNNNNN.txt), named after the run
// and stamped with the sweep's hash, so that a rerun resumes from them and a merge checks them.
// The sweep's own machinery (sweep.cpp, sweep_outputs.cpp) is their only user.

#include <atomic>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pera/io/study_folder.hpp"
#include "pera/studies/sweep.hpp"

namespace pera::studies::detail {

// The folder's marker: says it is a sweep folder and of which sweep (a hash of the sweep file),
// so that a rerun resumes only its own sweep and merge refuses shards of another.
inline const std::string kMarker = io::StudyFolder::marker_name("sweep");

// The sweep's identity, in the folder's marker and in every record: a hash of its file's bytes
// and of the base scenario as resolved (a base edited between two calls is another sweep: its
// records must not be mixed). The files the base names (URDFs) are not in it.
std::string sweep_hash(const SweepSpec& spec);

// A small file's text (a marker, a record), at most 1 MiB.
std::string read_small(const std::filesystem::path& p);

// run_NNNNNNN.txt, and back: the run a record's file name is for, or -1 for another name.
std::string record_name(long run);
long run_of_record_name(const std::string& name);

// A record: "run\t12", "sweep\t<the sweep's hash>", "status\tcompleted", then one
// "key\tvalue" line a metric. The run and the hash are checked on read: a record copied from
// another run's file or another sweep's folder is found, not taken for this run's.
std::string format_record(const SweepRecord& r, const std::string& hash);

struct ParsedRecord {
  SweepRecord record;
  std::string hash;
};

// The record a file's text holds, or nothing when it is not one of pera's records.
std::optional<ParsedRecord> parse_record(const std::string& text);

// The runs of this shard that have a record in `records_dir`, by the records' file names (one
// listing of the folder, not a stat a run: a sweep of 1e7 runs resumes at once). A record's
// content is checked when the outputs are made (collect_records). Polls `options.stop`: false
// if it came.
bool find_recorded(const std::filesystem::path& records_dir, const SweepSpec& spec,
                   const SweepOptions& options, std::vector<char>& recorded);

}  // namespace pera::studies::detail
