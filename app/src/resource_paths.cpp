#include "pera/app/resource_paths.hpp"

#include <filesystem>
#include <system_error>

namespace pera::app {

namespace {

namespace fs = std::filesystem;

// The install rules put the data here, relative to the installed binary.
constexpr const char* kInstalledDataDir = "../share/pera";

}  // namespace

std::string executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

std::string data_dir() {
  // Looked up on every call: a few system calls, and callers ask once per run.
  if (const std::string exe_dir = executable_dir(); !exe_dir.empty()) {
    std::error_code ec;
    const fs::path installed = fs::path(exe_dir) / kInstalledDataDir;
    if (fs::is_directory(installed / "assets", ec)) return installed.lexically_normal().string();
  }
  // Not installed: a binary of the build tree reads the source tree it was configured from.
  return PERA_SOURCE_TREE_FALLBACK;
}

std::string assets_dir() { return (fs::path(data_dir()) / "assets").string(); }

std::string tools_dir() { return (fs::path(data_dir()) / "tools").string(); }

}  // namespace pera::app
