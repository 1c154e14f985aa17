// The README's scenario key table against the schema (scenario_schema.hpp, whose defaults come
// from the spec's initialisers): a key added to the schema and not documented, a documented key
// the schema does not know, a default that drifted or help that differs fails here. The README
// row is the schema's words, exactly: the schema is where a key's help is written.
#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "pera/scenario/scenario_schema.hpp"

namespace pera::tests {
namespace {

struct ReadmeRow {
  std::string meaning, default_cell;
};

// Rows "| `key` | meaning | default |" of the README's "Scenario files" section.
std::map<std::string, ReadmeRow> readme_key_rows() {
  std::ifstream in(std::string(PERA_SOURCE_DIR) + "/README.md");
  std::map<std::string, ReadmeRow> rows;
  bool in_section = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) in_section = line == "## Scenario files";
    if (!in_section || line.rfind("| `", 0) != 0) continue;
    // Cells are separated by " | " (a '|' inside a cell's text is not between spaces).
    std::vector<std::string> cells;
    const std::string inner = line.substr(1, line.size() - 2) + " ";
    for (std::size_t a = 0;;) {
      const std::size_t b = inner.find(" | ", a);
      std::string cell = inner.substr(a, b == std::string::npos ? std::string::npos : b - a);
      cell.erase(0, cell.find_first_not_of(' '));
      cell.erase(cell.find_last_not_of(' ') + 1);
      cells.push_back(cell);
      if (b == std::string::npos) break;
      a = b + 3;
    }
    if (cells.size() != 3) {
      ADD_FAILURE() << "README.md: a key row without 3 cells: " << line;
      continue;
    }
    const std::string& key_cell = cells[0];
    const auto a = key_cell.find('`'), b = key_cell.find('`', a + 1);
    rows[key_cell.substr(a + 1, b - a - 1)] = {cells[1], cells[2]};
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

TEST(ReadmeKeys, EverySchemaKeyIsDocumentedWithItsDefaultAndHelp) {
  const auto rows = readme_key_rows();
  ASSERT_GT(rows.size(), 20u) << "the README's key table was not found";
  for (const scenario::ScenarioKey& k : scenario::scenario_keys()) {
    const auto it = rows.find(k.path);
    if (it == rows.end()) {
      ADD_FAILURE() << "README.md has no row for the key " << k.path;
      continue;
    }
    const ReadmeRow& row = it->second;
    EXPECT_EQ(row.meaning, k.help) << k.path << ": the README's meaning is not the schema's help";
    if (!k.unit.empty()) {
      EXPECT_NE(k.help.find("[" + k.unit + "]"), std::string::npos)
          << k.path << ": the help does not give the unit [" << k.unit << "]";
    }
    if (!k.default_note.empty() || k.default_value.empty()) {  // words, or nothing to say
      EXPECT_EQ(row.default_cell, k.default_note) << k.path;
      continue;
    }
    // The default itself: the cell is `value`, numerically equal where it is a number ("1e-3"
    // for the schema's "0.001").
    const std::vector<std::string> tokens = code_tokens(row.default_cell);
    EXPECT_TRUE(tokens.size() == 1 && same_value(tokens[0], k.default_value) &&
                row.default_cell == "`" + tokens[0] + "`")
        << k.path << ": the schema's default is " << k.default_value << ", the README says '"
        << row.default_cell << "'";
  }
}

// The schema's own consistency: parents before children, each path once, a word key (or a list
// of words) with its words, a range only on numbers.
TEST(ScenarioSchema, IsATreeWithWordsAndRangesWhereTheyBelong) {
  std::vector<std::string> seen;
  for (const scenario::ScenarioKey& k : scenario::scenario_keys()) {
    EXPECT_EQ(std::count(seen.begin(), seen.end(), k.path), 0) << k.path << " twice";
    const auto dot = k.path.rfind('.');
    if (dot != std::string::npos) {
      const std::string parent = k.path.substr(0, dot);
      EXPECT_EQ(std::count(seen.begin(), seen.end(), parent), 1)
          << k.path << " comes before its section " << parent;
      EXPECT_EQ(scenario::find_scenario_key(parent)->type, scenario::ValueType::kSection) << parent;
    }
    seen.push_back(k.path);
    EXPECT_EQ(k.type == scenario::ValueType::kWord || k.type == scenario::ValueType::kWords,
              !k.choices.empty())
        << k.path;
    const bool numeric = k.type == scenario::ValueType::kNumber ||
                         k.type == scenario::ValueType::kWholeNumber ||
                         k.type == scenario::ValueType::kJointVector;
    if (!numeric) {
      EXPECT_EQ(k.range.kind, scenario::ValueRange::Kind::kAny) << k.path;
    }
    EXPECT_EQ(scenario::find_scenario_key(k.path + "[3]"), &k) << "indices are not ignored";
  }
  EXPECT_EQ(scenario::find_scenario_key("controller.nonsense"), nullptr);
  EXPECT_EQ(scenario::range_text(*scenario::find_scenario_key("output.decimation")), "1..1000000");
  EXPECT_EQ(scenario::range_text(*scenario::find_scenario_key("controller.alpha")), "> 0");
}

TEST(ReadmeKeys, EveryDocumentedKeyIsTheLoaders) {
  for (const auto& [key, row] : readme_key_rows()) {
    bool known = false;
    for (const scenario::ScenarioKey& k : scenario::scenario_keys()) known |= k.path == key;
    EXPECT_TRUE(known) << "README.md documents '" << key << "', which the loader does not read";
  }
}

}  // namespace
}  // namespace pera::tests
