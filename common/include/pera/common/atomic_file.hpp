// Writing a file so that a reader never sees half of it, and so that no other writer or planted
// file can interfere: the run folder's files and the renderer's PNGs all go through here.
// A file is written under a unique temporary name next to its target, created exclusively
// (O_CREAT|O_EXCL|O_NOFOLLOW: a symlink planted at that name is never followed), synced and
// renamed onto the target (rename replaces a symlink at the target itself, never what it points
// to).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace pera::common {

/// A file could not be written, synced or renamed.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file written under a unique temporary name next to its target
/// (.pera-tmp.<name>.<random>, opened O_CREAT|O_EXCL|O_NOFOLLOW) and renamed onto the target
/// by commit(). Removed if never committed.
class TempFile {
 public:
  /// Throws OutputError.
  explicit TempFile(std::filesystem::path target);
  ~TempFile();
  TempFile(TempFile&& other) noexcept;
  TempFile& operator=(TempFile&& other) noexcept;
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  /// Writes all of it (retrying short writes). Throws OutputError.
  void write(const char* data, std::size_t size);
  /// Moves the write position (lseek: SEEK_SET, SEEK_CUR or SEEK_END) and returns it; for
  /// writers that go back to fill in a size, as the MP4 muxer does. Throws OutputError.
  std::int64_t seek(std::int64_t offset, int whence);
  /// fsync, close and rename onto the target. Throws OutputError (the temporary is removed).
  void commit();
  /// Removes the temporary file now.
  void discard() noexcept;

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& temp_path() const { return temp_; }

 private:
  int fd_ = -1;
  std::filesystem::path target_, temp_;
};

/// Writes `content` to `path` through a TempFile. Throws OutputError.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace pera::common
