#include "pera/app/trajectory_csv.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>
#include <vector>

namespace pera::app {

RecordedTable parse_trajectory_csv(const std::string& text, const std::string& source) {
  std::size_t pos = 0;
  std::size_t line_number = 0;
  auto next_line = [&](std::string_view& line) {
    if (pos >= text.size()) return false;
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    line = std::string_view(text).substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = end + 1;
    ++line_number;
    return true;
  };
  auto fail = [&](const std::string& what) -> std::runtime_error {
    return std::runtime_error(source + ":" + std::to_string(line_number) + ": " + what);
  };

  std::string_view line;
  if (!next_line(line) || line.empty()) throw fail("no header row");
  std::vector<std::string> columns;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    columns.emplace_back(
        line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (columns.back().empty()) throw fail("empty column name");
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  RecordedTable table(std::move(columns));
  const std::size_t cols = table.cols();
  table.reserve(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')));
  while (next_line(line)) {
    if (line.empty()) continue;
    double* row = table.append_row();
    const char* p = line.data();
    const char* const end = line.data() + line.size();
    for (std::size_t c = 0; c < cols; ++c) {
      const auto [ptr, ec] = std::from_chars(p, end, row[c]);
      if (ec != std::errc() || ptr == p) {
        throw fail("column " + std::to_string(c + 1) + " (" + table.columns()[c] +
                   ") is not a number");
      }
      p = ptr;
      if (c + 1 < cols) {
        if (p == end || *p != ',') {
          throw fail("expected " + std::to_string(cols) + " values, got " + std::to_string(c + 1));
        }
        ++p;
      }
    }
    if (p != end) throw fail("more than " + std::to_string(cols) + " values");
  }
  return table;
}

RecordedTable read_trajectory_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return parse_trajectory_csv(text.str(), path);
}

}  // namespace pera::app
