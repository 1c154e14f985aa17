#include "pera/io/study_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "pera/common/atomic_file.hpp"
#include "pera/common/bounded_file.hpp"
#include "pera/common/real_folder.hpp"

namespace pera::io {

namespace fs = std::filesystem;

namespace {

// A marker is a few lines; a bigger file of that name is not one.
constexpr std::size_t kMaxMarkerBytes = 1 << 16;

// Why `dir` cannot be claimed for `kind` as it is now ("" if it can): its marker as `check`
// judges it, else it must hold nothing but the lock file and temporary files (a killed pera's
// leftovers, or another claim under way: the check under the lock decides).
std::string refusal(const fs::path& dir, const std::string& kind,
                    const StudyFolder::MarkerCheck& check) {
  const fs::path mark = dir / StudyFolder::marker_name(kind);
  if (common::is_regular_no_follow(mark)) {
    std::string text;
    if (common::read_bounded_file(mark.string(), kMaxMarkerBytes, text) !=
        common::BoundedRead::kOk) {
      return mark.filename().string() + " cannot be read as a marker";
    }
    return check(text);
  }
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name == kStudyLockFile || name.rfind(".pera-tmp.", 0) == 0) continue;
    return "not empty and not a " + kind + " folder (it holds " + name + ")";
  }
  if (ec) return "cannot list it: " + ec.message();
  return "";
}

// The lock file opened and locked without waiting; -1 and `why` if another holds it.
int try_lock(const fs::path& dir, const std::string& kind, std::string& why) {
  const fs::path p = dir / kStudyLockFile;
  const int fd = ::open(p.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd < 0) {
    why = errno == ELOOP ? p.string() + " is a symlink (remove it)"
                         : "cannot open " + p.string() + ": " + std::strerror(errno);
    return -1;
  }
  while (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EINTR) continue;
    why = errno == EWOULDBLOCK
              ? "another pera " + kind + " is using it now (it holds " + kStudyLockFile +
                    "); wait for that one to end, or use another --out"
              : "cannot lock " + p.string() + ": " + std::strerror(errno);
    ::close(fd);
    return -1;
  }
  return fd;
}

}  // namespace

namespace {

// Makes `dir` and any missing parent, returning the folders this call made (outermost first):
// mkdir is atomic, so a folder another process made at the same moment is never counted as
// ours (and never removed by us).
std::vector<fs::path> make_folders(const fs::path& dir, std::error_code& ec) {
  std::vector<fs::path> missing;
  for (fs::path p = dir; !p.empty() && !fs::exists(fs::symlink_status(p, ec));
       p = p.parent_path()) {
    missing.push_back(p);
    if (p == p.parent_path()) break;
  }
  std::vector<fs::path> made;
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (::mkdir(it->c_str(), 0777) == 0) {
      made.push_back(*it);
    } else if (errno != EEXIST) {
      ec = std::error_code(errno, std::generic_category());
      return made;
    }
  }
  ec.clear();
  return made;
}

}  // namespace

StudyFolder StudyFolder::claim(const std::string& dir, const std::string& kind,
                               const std::string& marker, const MarkerCheck& check,
                               const std::vector<std::string>& real_subfolders) {
  if (dir.empty()) throw StudyFolderError("the " + kind + " folder path is empty");
  const fs::path d(dir);
  std::error_code ec;
  const std::vector<fs::path> made = make_folders(d, ec);
  // A refusal removes the folders this call made, innermost first, and nothing else: a folder
  // that was there, or that another process made, is left as it was.
  auto refuse = [&](const std::string& why, int fd = -1) {
    if (fd >= 0) ::close(fd);
    for (auto it = made.rbegin(); it != made.rend(); ++it) fs::remove_all(*it, ec);
    return StudyFolderError(dir + ": " + why);
  };
  if (ec) throw refuse("cannot create the folder: " + ec.message());
  if (!fs::is_directory(d, ec)) throw refuse("not a folder");
  auto judge = [&]() -> std::string {
    std::string why = refusal(d, kind, check);
    if (why.empty()) {
      if (const std::string name = common::first_unreal_subfolder(d, real_subfolders);
          !name.empty()) {
        why = name +
              " is a symlink or not a folder: pera writes only into real folders inside "
              "the study folder (remove it)";
      }
    }
    return why.empty() ? why : why + "; use another --out";
  };
  if (std::string why = judge(); !why.empty()) throw refuse(why);
  if (::access(d.c_str(), W_OK | X_OK) != 0) {
    throw refuse(std::string("not writable: ") + std::strerror(errno));
  }
  std::string why;
  const int fd = try_lock(d, kind, why);
  if (fd < 0) {
    // Another study holds the folder (it may even be one that made it at the same moment as
    // this call): it is theirs now, so nothing of it is removed.
    throw StudyFolderError(dir + ": " + why);
  }
  // Under the lock: another study may have claimed the folder since the first look.
  if (std::string again = judge(); !again.empty()) throw refuse(again, fd);
  const fs::path mark = d / marker_name(kind);
  std::string have;
  if (!common::is_regular_no_follow(mark) ||
      common::read_bounded_file(mark.string(), kMaxMarkerBytes, have) != common::BoundedRead::kOk ||
      have != marker) {
    try {
      common::write_file_atomically(mark.string(), marker);
    } catch (const common::OutputError& e) {
      throw refuse(std::string("cannot write its marker: ") + e.what(), fd);
    }
  }
  return StudyFolder(d, fd);
}

StudyFolder::StudyFolder(StudyFolder&& o) noexcept : dir_(std::move(o.dir_)), lock_fd_(o.lock_fd_) {
  o.lock_fd_ = -1;
}

StudyFolder& StudyFolder::operator=(StudyFolder&& o) noexcept {
  if (this != &o) {
    release();
    dir_ = std::move(o.dir_);
    lock_fd_ = o.lock_fd_;
    o.lock_fd_ = -1;
  }
  return *this;
}

StudyFolder::~StudyFolder() { release(); }

void StudyFolder::release() noexcept {
  if (lock_fd_ < 0) return;
  ::flock(lock_fd_, LOCK_UN);
  ::close(lock_fd_);
  lock_fd_ = -1;
}

fs::path StudyFolder::subfolder(const std::string& name) const {
  return common::real_subfolder(dir_, name);
}

}  // namespace pera::io
