#include "pera/common/resource_paths.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <system_error>

namespace pera::common {

namespace {

namespace fs = std::filesystem;

// The install rules put the data here, relative to the installed binary.
constexpr const char* kInstalledDataDir = "../share/pera";

// The file this code was loaded from: the executable, or the shared object that links it (the
// Python module, <prefix>/lib/python3/dist-packages/pera.*.so, whose process is python3).
fs::path loaded_object() {
  static const char anchor = 0;
  Dl_info info{};
  if (dladdr(&anchor, &info) == 0 || info.dli_fname == nullptr) return {};
  std::error_code ec;
  const fs::path p = fs::canonical(info.dli_fname, ec);
  return ec ? fs::path() : p;
}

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
  // A module: <prefix>/share/pera is a few levels above it (the package pera in
  // lib/python3/dist-packages/: its folder is level 0, the prefix level 4); a package that pip
  // installed carries its data inside it (pera/share/pera, level 0; setup.py).
  if (const fs::path object = loaded_object(); !object.empty()) {
    std::error_code ec;
    fs::path dir = object.parent_path();
    for (int level = 0; level < 5 && !dir.empty(); ++level, dir = dir.parent_path()) {
      const fs::path installed = dir / "share" / "pera";
      if (fs::is_directory(installed / "assets", ec)) return installed.string();
      if (dir == dir.root_path()) break;
    }
  }
  // Not installed: a binary of the build tree reads the source tree it was configured from.
  return PERA_SOURCE_TREE_FALLBACK;
}

std::string assets_dir() { return (fs::path(data_dir()) / "assets").string(); }

std::string tools_dir() { return (fs::path(data_dir()) / "tools").string(); }

}  // namespace pera::common
