#include "pera/io/run_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include "pera/common/real_folder.hpp"

namespace pera::io {

namespace fs = std::filesystem;
using common::is_directory_no_follow;
using common::is_regular_no_follow;

namespace {

std::string errno_text(int err) { return std::strerror(err); }

void sync_directory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // the renames are done; durability of the folder entry is best effort
  ::fsync(fd);
  ::close(fd);
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// True if the folder holds anything but pera's lock file and manifest (and, with
// `temporaries_too`, pera's temporary files: those of another run claiming the folder at this
// moment). The manifest counts as pera's here because another run may rename it into place
// between the caller's check for it and this scan (seen once in six concurrent rounds under
// the sanitizers: the fresh manifest refused its own folder).
bool has_foreign_entries(const fs::path& dir, bool temporaries_too) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name == kLockFile || name == kManifestFile) continue;
    if (temporaries_too && name.rfind(".pera-tmp.", 0) == 0) continue;
    return true;
  }
  return false;
}

// The subfolders pera writes into a run folder: each must be a real folder when present (a
// symlink there would put a run's pictures outside its folder). Checked when the folder is
// opened, before the run or the rendering (common/real_folder.hpp makes them when written).
void refuse_linked_subfolders(const fs::path& dir) {
  const std::string name = common::first_unreal_subfolder(dir, {"snapshots", "frames", "figures"});
  if (!name.empty()) {
    throw RunFolderError((dir / name).string() +
                         " is a symlink or not a folder: pera writes only into real folders "
                         "inside the run folder (remove it)");
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------

std::string format_manifest(const std::vector<std::string>& files) {
  std::string s =
      "# pera run folder: pera wrote the files below and replaces them as a whole on the next "
      "run\n";
  s += "format: " + std::to_string(kManifestFormat) + "\n";
  s += "files:\n";
  for (const std::string& f : files) s += "  - " + f + "\n";
  return s;
}

std::vector<std::string> parse_manifest(const std::string& text, const std::string& source) {
  std::vector<std::string> files;
  std::istringstream in(text);
  std::string line;
  bool format_seen = false;
  int n = 0;
  auto fail = [&](const std::string& what) {
    return RunFolderError(source + ":" + std::to_string(n) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#' || line == "files:") continue;
    if (line.rfind("format: ", 0) == 0) {
      if (line != "format: " + std::to_string(kManifestFormat)) {
        throw fail("manifest format '" + line.substr(8) + "' is not one this pera reads (" +
                   std::to_string(kManifestFormat) + ")");
      }
      format_seen = true;
      continue;
    }
    if (line.rfind("  - ", 0) != 0) throw fail("not a manifest line: '" + line + "'");
    const std::string name = line.substr(4);
    const fs::path p(name);
    bool inside = !name.empty() && p.is_relative() && name.back() != '/' &&
                  name.find("//") == std::string::npos;
    for (const auto& part : p) {
      if (part.empty() || part == ".." || part == ".") inside = false;
    }
    if (!inside) throw fail("'" + name + "' is not a path inside the run folder");
    files.push_back(name);
  }
  if (!format_seen) throw RunFolderError(source + ": not a pera manifest (no format line)");
  return files;
}

// ---------------------------------------------------------------------------------------------

RunFolder::RunFolder(RunFolder&& o) noexcept : dir_(std::move(o.dir_)), lock_fd_(o.lock_fd_) {
  o.lock_fd_ = -1;
}

RunFolder& RunFolder::operator=(RunFolder&& o) noexcept {
  if (this != &o) {
    unlock();
    dir_ = std::move(o.dir_);
    lock_fd_ = o.lock_fd_;
    o.lock_fd_ = -1;
  }
  return *this;
}

RunFolder::~RunFolder() { unlock(); }

RunFolder RunFolder::open_for_run(const std::string& dir) {
  if (dir.empty()) throw RunFolderError("the run folder path is empty");
  const fs::path d(dir);
  std::error_code ec;
  const bool existed = fs::exists(d, ec);
  if (!existed) {
    fs::create_directories(d, ec);
    if (ec) throw RunFolderError("cannot create the run folder " + dir + ": " + ec.message());
  }
  if (!fs::is_directory(d, ec)) throw RunFolderError(dir + " is not a folder");
  const fs::path manifest = d / kManifestFile;
  auto refuse = [&] {
    return RunFolderError(dir + " is not empty and is not a pera run folder (it has no " +
                          kManifestFile +
                          "); pera writes only into folders it made: choose another --out or "
                          "output.dir (a folder of a pera older than run manifests: delete it)");
  };
  // Before writing anything (not even the lock file): a user's folder is left as it is. Another
  // run may be claiming the folder now (its temporary manifest is there): the check under the
  // lock decides.
  if (!is_regular_no_follow(manifest) && has_foreign_entries(d, true)) throw refuse();
  if (::access(d.c_str(), W_OK | X_OK) != 0) {
    throw RunFolderError("the run folder " + dir + " is not writable: " + errno_text(errno));
  }
  RunFolder folder(d);
  try {
    folder.lock();
    if (!is_regular_no_follow(manifest)) {
      // Under the lock no claim is under way: anything here but the lock file is not pera's.
      if (has_foreign_entries(d, false)) throw refuse();
      common::write_file_atomically(manifest.string(), format_manifest({}));
      sync_directory(d);
    } else {
      folder.listed_files();  // a malformed manifest is an error now, not after the run
      refuse_linked_subfolders(d);
    }
  } catch (const common::OutputError& e) {
    folder.unlock();
    if (!existed) fs::remove_all(d, ec);
    throw RunFolderError(std::string("the run folder cannot be used: ") + e.what());
  }
  folder.unlock();
  return folder;
}

RunFolder RunFolder::open_existing(const std::string& dir) {
  if (dir.empty()) throw RunFolderError("the run folder path is empty");
  const fs::path d(dir);
  if (!is_regular_no_follow(d / kManifestFile)) {
    throw RunFolderError(dir + " is not a pera run folder (it has no " + kManifestFile + ")");
  }
  RunFolder folder(d);
  folder.listed_files();
  refuse_linked_subfolders(d);
  return folder;
}

void RunFolder::lock() {
  if (lock_fd_ >= 0) return;
  const fs::path p = dir_ / kLockFile;
  const int fd = ::open(p.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd < 0) throw common::OutputError("cannot open " + p.string() + ": " + errno_text(errno));
  while (::flock(fd, LOCK_EX) != 0) {
    if (errno != EINTR) {
      const int err = errno;
      ::close(fd);
      throw common::OutputError("cannot lock " + p.string() + ": " + errno_text(err));
    }
  }
  lock_fd_ = fd;
}

void RunFolder::unlock() noexcept {
  if (lock_fd_ < 0) return;
  ::flock(lock_fd_, LOCK_UN);
  ::close(lock_fd_);
  lock_fd_ = -1;
}

std::vector<std::string> RunFolder::listed_files() const {
  const fs::path p = dir_ / kManifestFile;
  if (!is_regular_no_follow(p)) return {};
  return parse_manifest(read_text(p), p.string());
}

void RunFolder::commit_manifest(const std::vector<std::string>& files,
                                const std::function<bool(const std::string&)>& replaced) {
  if (lock_fd_ < 0) throw common::OutputError("commit_manifest without the folder's lock");
  std::vector<std::string> previous;
  try {
    previous = listed_files();
  } catch (const RunFolderError& e) {
    throw common::OutputError(e.what());
  }
  const std::set<std::string> now(files.begin(), files.end());
  std::vector<std::string> listed = files;
  std::set<fs::path> emptied;
  for (const std::string& f : previous) {
    if (now.count(f)) continue;
    if (!replaced(f)) {
      listed.push_back(f);
      continue;
    }
    // Only inside real folders of the run folder: a symlinked subfolder is not followed.
    const fs::path p = dir_ / f;
    bool real_parents = true;
    for (fs::path q = fs::path(f).parent_path(); !q.empty(); q = q.parent_path()) {
      if (!is_directory_no_follow(dir_ / q)) real_parents = false;
    }
    if (real_parents && ::unlink(p.c_str()) == 0 && fs::path(f).has_parent_path()) {
      emptied.insert(p.parent_path());
    }
  }
  for (const fs::path& d : emptied) ::rmdir(d.c_str());  // fails, harmlessly, if not empty
  std::sort(listed.begin(), listed.end());
  listed.erase(std::unique(listed.begin(), listed.end()), listed.end());
  common::write_file_atomically((dir_ / kManifestFile).string(), format_manifest(listed));
  sync_directory(dir_);
}

}  // namespace pera::io
