// Files for the app tests: a fresh scratch folder below the build tree, and a file's bytes.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace pera::tests::testing {

/// PERA_TEST_OUTPUT_DIR/<suite>/<name>, removed if it exists (its parent created): each test
/// starts from nothing.
inline std::filesystem::path scratch(const std::string& suite, const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(PERA_TEST_OUTPUT_DIR) / suite / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p.parent_path());
  return p;
}

/// The whole file, or "" if it cannot be read.
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace pera::tests::testing
