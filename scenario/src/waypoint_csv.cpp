#include "waypoint_csv.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "pera/common/bounded_file.hpp"
#include "pera/common/number_text.hpp"

namespace pera::scenario {

namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const auto comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string::npos ? comma : comma - start)));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

// A field as a message shows it: printable ASCII, at most 32 characters.
std::string shown(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (out.size() >= 32) return out + "...";
    const auto u = static_cast<unsigned char>(c);
    out += (u >= 0x20 && u < 0x7f) ? c : '?';
  }
  return out;
}

}  // namespace

WaypointTable read_waypoint_csv(const std::string& path, const std::string& file,
                                const std::vector<std::string>& names) {
  std::string text;
  const common::BoundedRead read = common::read_bounded_file(path, kMaxWaypointCsvBytes, text);
  if (read == common::BoundedRead::kCannotOpen)
    throw WaypointCsvError(file, "cannot open the file");
  if (read == common::BoundedRead::kNotRegular) {
    throw WaypointCsvError(file, "is not a regular file");
  }
  if (read == common::BoundedRead::kTooLarge) {
    throw WaypointCsvError(file, "larger than " + std::to_string(kMaxWaypointCsvBytes >> 20) +
                                     " MB: not a waypoint file");
  }
  const std::size_t n = names.size();
  std::string expected = "t (or t_s)";
  for (const auto& name : names) expected += ", " + name;
  WaypointTable table;
  int time_column = -1;
  std::vector<int> joint_of;  // per column: the joint index, -1 for the time
  bool header = false;
  int line_number = 0;
  for (std::size_t pos = 0; pos < text.size();) {
    const auto end = text.find('\n', pos);
    std::string line = text.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    pos = end == std::string::npos ? text.size() : end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = file + ":" + std::to_string(line_number);
    if (trim(line).empty() || trim(line)[0] == '#') continue;  // blank lines and comments
    const std::vector<std::string> fields = split(line);
    if (!header) {
      header = true;
      joint_of.assign(fields.size(), -2);
      std::vector<bool> seen(n, false);
      for (std::size_t c = 0; c < fields.size(); ++c) {
        const std::string& f = fields[c];
        if (f == "t" || f == "t_s") {
          if (time_column >= 0) throw WaypointCsvError(where, "two time columns");
          time_column = static_cast<int>(c);
          joint_of[c] = -1;
          continue;
        }
        for (std::size_t j = 0; j < n; ++j) {
          if (names[j] != f) continue;
          if (seen[j]) throw WaypointCsvError(where, "column '" + shown(f) + "' given twice");
          seen[j] = true;
          joint_of[c] = static_cast<int>(j);
        }
        if (joint_of[c] == -2) {
          throw WaypointCsvError(
              where, "unknown column '" + shown(f) + "' (expected the columns " + expected + ")");
        }
      }
      if (time_column < 0) throw WaypointCsvError(where, "no time column (t or t_s)");
      for (std::size_t j = 0; j < n; ++j) {
        if (!seen[j]) {
          throw WaypointCsvError(where, "no column for joint '" + names[j] +
                                            "' (expected the columns " + expected + ")");
        }
      }
      continue;
    }
    if (fields.size() != joint_of.size()) {
      throw WaypointCsvError(where, std::to_string(fields.size()) + " fields, the header has " +
                                        std::to_string(joint_of.size()));
    }
    if (table.times.size() >= kMaxWaypointRows) {
      throw WaypointCsvError(where, "more than " + std::to_string(kMaxWaypointRows) +
                                        " waypoint rows (thin the table out)");
    }
    Vector q(static_cast<Eigen::Index>(n));
    double t = 0.0;
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const std::string& f = fields[c];
      double x = 0.0;
      const char* first = f.data();
      const char* last = f.data() + f.size();
      if (first != last && *first == '+') ++first;
      const auto [ptr, ec] = std::from_chars(first, last, x);
      if (ec != std::errc() || ptr != last || first == last) {
        throw WaypointCsvError(where, "column " + std::to_string(c + 1) +
                                          ": expected a number, got '" + shown(f) + "'");
      }
      if (!std::isfinite(x)) {
        throw WaypointCsvError(where, "column " + std::to_string(c + 1) +
                                          ": expected a finite number, got '" + shown(f) + "'");
      }
      if (joint_of[c] < 0) {
        t = x;
      } else {
        q(joint_of[c]) = x;
      }
    }
    if (table.times.empty() && t != 0.0) {
      throw WaypointCsvError(where,
                             "the first time must be 0 (not " + common::format_number(t) + " s)");
    }
    if (!table.times.empty() && !(t > table.times.back())) {
      throw WaypointCsvError(where, "time " + common::format_number(t) +
                                        " s is not after the previous row's (" +
                                        common::format_number(table.times.back()) + " s)");
    }
    table.times.push_back(t);
    table.q.push_back(q);
    table.lines.push_back(line_number);
  }
  if (!header) throw WaypointCsvError(file, "empty (expected a header: " + expected + ")");
  if (table.times.size() < 2) {
    throw WaypointCsvError(
        file, "has " + std::to_string(table.times.size()) + " waypoint row(s), needs at least 2");
  }
  return table;
}

}  // namespace pera::scenario
