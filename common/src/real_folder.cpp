#include "pera/common/real_folder.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "pera/common/atomic_file.hpp"

namespace pera::common {

namespace fs = std::filesystem;

bool is_regular_no_follow(const fs::path& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

bool is_directory_no_follow(const fs::path& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

std::string first_unreal_subfolder(const fs::path& dir, const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    const fs::path p = dir / name;
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 && errno == ENOENT) continue;
    if (!is_directory_no_follow(p)) return name;
  }
  return "";
}

fs::path real_subfolder(const fs::path& dir, const fs::path& relative) {
  if (relative.empty() || relative.is_absolute()) {
    throw OutputError("'" + relative.string() + "' is not a subfolder name");
  }
  fs::path at = dir;
  for (const fs::path& part : relative) {
    if (part.empty() || part == "." || part == "..") {
      throw OutputError("'" + relative.string() + "' leaves " + dir.string());
    }
    at /= part;
    struct stat st {};
    if (::lstat(at.c_str(), &st) != 0) {
      if (errno != ENOENT) {
        throw OutputError("cannot use " + at.string() + ": " + std::strerror(errno));
      }
      // EEXIST: another process made it between the lstat and here; the lstat below decides.
      if (::mkdir(at.c_str(), 0777) != 0 && errno != EEXIST) {
        throw OutputError("cannot create " + at.string() + ": " + std::strerror(errno));
      }
      if (::lstat(at.c_str(), &st) != 0) {
        throw OutputError("cannot use " + at.string() + ": " + std::strerror(errno));
      }
    }
    if (S_ISLNK(st.st_mode)) {
      throw OutputError(at.string() +
                        " is a symlink: pera writes only into real folders inside its output "
                        "folder (remove the link)");
    }
    if (!S_ISDIR(st.st_mode)) {
      throw OutputError(at.string() + " is not a folder (pera writes its files there)");
    }
  }
  return at;
}

}  // namespace pera::common
