// A study folder (a sweep's or a tune's) belongs to one study at a time, and only to studies:
//
//   - a marker file, .pera-<kind> ("sweep", "tune"), says whose folder it is; its text is the
//     study's identity (a sweep: the hash of its file and its shard, so that a rerun resumes only
//     its own runs);
//   - a folder that is neither missing, empty nor marked for this kind of study is refused and
//     left untouched: not even the lock file is made in it;
//   - the folder's lock (an flock on .pera-study.lock) is held for the whole study: a second
//     sweep or tune into a folder another one holds is refused at once (sweeps resume and tunes
//     replace their outputs, so two of them interleaved would mix two studies);
//   - what the study writes into its subfolders goes through subfolder(): real folders, never a
//     symlink (common/real_folder.hpp).
//
// Everything that can refuse the folder happens in claim(), before the study's first run.
#pragma once

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace pera::io {

/// The folder cannot be used for this study (not a study folder, another study's, held by a
/// running study, not creatable): found before any work.
class StudyFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr const char* kStudyLockFile = ".pera-study.lock";

class StudyFolder {
 public:
  /// What a study folder's existing marker means for this claim: "" to take the folder, else
  /// why it is refused (e.g. "it holds another sweep").
  using MarkerCheck = std::function<std::string(const std::string& existing_marker)>;

  /// Claims `dir` (created if missing) for a study of `kind`, whose marker text is `marker`:
  /// an empty folder gets the marker; a folder with a marker of this kind is taken when `check`
  /// accepts it (the marker is then rewritten to `marker`). Each of `real_subfolders` that is
  /// there must be a real folder (not a symlink): the study writes into them. Every check comes
  /// before anything is written; a refused folder is left as it was (folders this call made
  /// are removed). Throws StudyFolderError.
  static StudyFolder claim(const std::string& dir, const std::string& kind,
                           const std::string& marker, const MarkerCheck& check,
                           const std::vector<std::string>& real_subfolders = {});

  /// The marker's file name for a kind of study (.pera-sweep, .pera-tune).
  static std::string marker_name(const std::string& kind) { return ".pera-" + kind; }

  StudyFolder(StudyFolder&& other) noexcept;
  StudyFolder& operator=(StudyFolder&& other) noexcept;
  StudyFolder(const StudyFolder&) = delete;
  StudyFolder& operator=(const StudyFolder&) = delete;
  /// Releases the lock.
  ~StudyFolder();

  const std::filesystem::path& path() const { return dir_; }

  /// path()/name as a real folder (made if missing; a symlink or a file there is refused).
  /// Throws common::OutputError.
  std::filesystem::path subfolder(const std::string& name) const;

 private:
  StudyFolder(std::filesystem::path dir, int lock_fd) : dir_(std::move(dir)), lock_fd_(lock_fd) {}
  void release() noexcept;
  std::filesystem::path dir_;
  int lock_fd_ = -1;
};

}  // namespace pera::io
