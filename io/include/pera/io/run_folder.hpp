// A run folder belongs to pera: its manifest (.pera-run) lists every file pera wrote there, so
// that a later run can replace a previous one as a whole (no stale frames or snapshots survive)
// and a folder pera did not make is never written into. Files are written under unique
// temporary names, created exclusively (a planted symlink is never followed), synced and
// renamed; the commit of a run's files happens under an flock on .pera-run.lock, so two runs
// into one folder leave one run's set, not a mix.
#pragma once

#include <filesystem>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>
#include "pera/common/atomic_file.hpp"

namespace pera::io {

/// The folder cannot be used (not ours, not creatable, not writable): found before simulating.
class RunFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr const char* kManifestFile = ".pera-run";
inline constexpr const char* kLockFile = ".pera-run.lock";
inline constexpr int kManifestFormat = 1;

class RunFolder {
 public:
  /// The folder a run writes: created if missing; an empty folder is claimed (an empty manifest
  /// written); a non-empty folder must hold a pera manifest. Throws RunFolderError.
  static RunFolder open_for_run(const std::string& dir);
  /// A folder a run wrote (pera render): it must hold a manifest. Throws RunFolderError.
  static RunFolder open_existing(const std::string& dir);

  RunFolder(RunFolder&& other) noexcept;
  RunFolder& operator=(RunFolder&& other) noexcept;
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;
  ~RunFolder();

  const std::filesystem::path& path() const { return dir_; }

  /// Blocks until this process holds the folder's lock (flock on .pera-run.lock). Throws
  /// OutputError.
  void lock();
  void unlock() noexcept;

  /// The files the manifest lists now (relative paths). Throws RunFolderError.
  std::vector<std::string> listed_files() const;

  /// Under the lock: the manifest becomes `files` plus the listed files that `replaced` says
  /// no; listed files that `replaced` says yes to and that are not in `files` are removed
  /// (then their folder, if that leaves it empty). The manifest is written last. Throws
  /// OutputError.
  void commit_manifest(const std::vector<std::string>& files,
                       const std::function<bool(const std::string&)>& replaced);

 private:
  explicit RunFolder(std::filesystem::path dir) : dir_(std::move(dir)) {}
  std::filesystem::path dir_;
  int lock_fd_ = -1;
};

/// The manifest's text for these files (relative paths, in this order).
std::string format_manifest(const std::vector<std::string>& files);
/// Parses a manifest; throws RunFolderError for a malformed one or a path that leaves the
/// folder (absolute, `..`, empty components).
std::vector<std::string> parse_manifest(const std::string& text, const std::string& source);

}  // namespace pera::io
