// The README's scenario key tables against the loader's key table (scenario_keys(), whose
// defaults come from the spec's initialisers): a key added to the loader and not documented, a
// documented key the loader does not know, or a default that drifted, fails here.
#include <gtest/gtest.h>

#include <charconv>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "pera/scenario/scenario_loader.hpp"

namespace pera::app {
namespace {

// Rows "| `key` | meaning | default |" of the README's "Scenario files" section.
std::map<std::string, std::string> readme_key_rows() {
  std::ifstream in(std::string(PERA_SOURCE_DIR) + "/README.md");
  std::map<std::string, std::string> rows;
  bool in_section = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) in_section = line == "## Scenario files";
    if (!in_section || line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(1));
    for (std::string cell; std::getline(ss, cell, '|');) cells.push_back(cell);
    if (cells.size() < 3) continue;
    const std::string& key_cell = cells[0];
    const auto a = key_cell.find('`'), b = key_cell.find('`', a + 1);
    rows[key_cell.substr(a + 1, b - a - 1)] = cells[2];
  }
  return rows;
}

// The `...` tokens of a table cell.
std::vector<std::string> code_tokens(const std::string& cell) {
  std::vector<std::string> out;
  for (std::size_t a = cell.find('`'); a != std::string::npos; a = cell.find('`', a + 1)) {
    const std::size_t b = cell.find('`', a + 1);
    if (b == std::string::npos) break;
    out.push_back(cell.substr(a + 1, b - a - 1));
    a = b;
  }
  return out;
}

bool same_value(const std::string& documented, const std::string& actual) {
  if (documented == actual) return true;
  double x = 0.0, y = 0.0;
  const auto rx = std::from_chars(documented.data(), documented.data() + documented.size(), x);
  const auto ry = std::from_chars(actual.data(), actual.data() + actual.size(), y);
  return rx.ec == std::errc() && ry.ec == std::errc() &&
         rx.ptr == documented.data() + documented.size() && x == y;
}

TEST(ReadmeKeys, EveryLoaderKeyIsDocumentedWithItsDefault) {
  const auto rows = readme_key_rows();
  ASSERT_GT(rows.size(), 20u) << "the README's key table was not found";
  for (const scenario::ScenarioKey& k : scenario::scenario_keys()) {
    const auto it = rows.find(k.path);
    if (it == rows.end()) {
      ADD_FAILURE() << "README.md has no row for the key " << k.path;
      continue;
    }
    if (k.default_value.empty()) continue;
    bool found = false;
    for (const std::string& token : code_tokens(it->second))
      found |= same_value(token, k.default_value);
    EXPECT_TRUE(found) << k.path << ": the loader's default is " << k.default_value
                       << ", the README says '" << it->second << "'";
  }
}

TEST(ReadmeKeys, EveryDocumentedKeyIsTheLoaders) {
  for (const auto& [key, default_cell] : readme_key_rows()) {
    bool known = false;
    for (const scenario::ScenarioKey& k : scenario::scenario_keys()) known |= k.path == key;
    EXPECT_TRUE(known) << "README.md documents '" << key << "', which the loader does not read";
  }
}

}  // namespace
}  // namespace pera::app
