#include "pera/sim/trajectory_columns.hpp"

namespace pera::sim {

namespace {

struct GroupName {
  const char* stem;
  const char* unit;
};

// The column names' stems and units, in the table's order (kColumnGroupWords'); H_J has none.
constexpr std::array<GroupName, kColumnGroupCount - 1> kJointGroups = {{{"q", "rad"},
                                                                        {"q_meas", "rad"},
                                                                        {"q_d", "rad"},
                                                                        {"e", "rad"},
                                                                        {"q_dot", "rad_s"},
                                                                        {"q_d_dot", "rad_s"},
                                                                        {"u_cmd", "Nm"},
                                                                        {"u", "Nm"},
                                                                        {"x_c", "rad"},
                                                                        {"clamped", "flag"}}};

}  // namespace

std::optional<ColumnGroup> column_group(std::string_view word) {
  for (int g = 0; g < kColumnGroupCount; ++g) {
    if (kColumnGroupWords[static_cast<std::size_t>(g)] == word) return static_cast<ColumnGroup>(g);
  }
  return std::nullopt;
}

std::string column_group_words(ColumnGroups groups) {
  std::string out;
  for (int g = 0; g < kColumnGroupCount; ++g) {
    if (!groups.has(static_cast<ColumnGroup>(g))) continue;
    if (!out.empty()) out += ", ";
    out += kColumnGroupWords[static_cast<std::size_t>(g)];
  }
  return out;
}

std::vector<std::string> trajectory_columns(int n, ColumnGroups groups) {
  std::vector<std::string> c{"t_s"};
  for (std::size_t g = 0; g < kJointGroups.size(); ++g) {
    if (!groups.has(static_cast<ColumnGroup>(g))) continue;
    for (int i = 1; i <= n; ++i) {
      // Appended piecewise: GCC 12's -Wrestrict misfires on "literal" + std::string chains.
      std::string name = kJointGroups[g].stem;
      name += std::to_string(i);
      name += '_';
      name += kJointGroups[g].unit;
      c.push_back(std::move(name));
    }
  }
  if (groups.has(ColumnGroup::kHJ)) c.push_back("H_J");
  return c;
}

}  // namespace pera::sim
