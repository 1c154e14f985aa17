#include "pera/io/trajectory_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <unordered_map>
#include <vector>

namespace pera::io {

namespace {

// The one column that may hold NaN: the runner writes NaN there when the controller has no
// Lyapunov function (app/src/runner.cpp).
constexpr const char* kMayBeNan = "H_J";

std::string number_text(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

}  // namespace

sim::RecordedTable parse_trajectory_csv(const std::string& text, const std::string& source,
                                        const TrajectoryCsvLimits& limits) {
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
  std::unordered_map<std::string_view, std::size_t> first_of;  // views into `text`
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    const std::string_view name =
        line.substr(start, comma == std::string_view::npos ? comma : comma - start);
    if (name.empty()) throw fail("column " + std::to_string(columns.size() + 1) + " has no name");
    const auto [it, added] = first_of.emplace(name, columns.size());
    if (!added) {
      throw fail("column " + std::to_string(columns.size() + 1) + " (" + std::string(name) +
                 ") repeats column " + std::to_string(it->second + 1));
    }
    columns.emplace_back(name);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  const auto time = first_of.find("t_s");
  if (time == first_of.end()) throw fail("no t_s column (the time of each row)");
  const std::size_t time_col = time->second;
  const auto nan_ok = first_of.find(kMayBeNan);
  const std::size_t nan_col = nan_ok == first_of.end() ? columns.size() : nan_ok->second;
  if (columns.size() > limits.max_values) {
    throw fail(std::to_string(columns.size()) + " columns, more than the " +
               std::to_string(limits.max_values) + " numbers a trajectory may hold");
  }
  sim::RecordedTable table(std::move(columns));
  const std::size_t cols = table.cols();
  const std::size_t max_rows = limits.max_values / cols;
  const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  table.reserve(std::min(lines, max_rows));
  double previous_time = 0.0;
  std::size_t previous_line = 0;
  while (next_line(line)) {
    if (line.empty()) throw fail("empty line (a trajectory has a row on every line)");
    if (table.rows() == max_rows) {
      throw fail("more than " + std::to_string(max_rows) + " rows of " + std::to_string(cols) +
                 " columns, the limit of " + std::to_string(limits.max_values) +
                 " numbers a trajectory may hold");
    }
    double* row = table.append_row();
    const char* p = line.data();
    const char* const end = line.data() + line.size();
    for (std::size_t c = 0; c < cols; ++c) {
      const auto [ptr, ec] = std::from_chars(p, end, row[c]);
      const auto column = [&] {
        return "column " + std::to_string(c + 1) + " (" + table.columns()[c] + ") is ";
      };
      if (ec == std::errc::result_out_of_range)
        throw fail(column() + "out of the range of a double");
      if (ec != std::errc() || ptr == p) throw fail(column() + "not a number");
      if (!std::isfinite(row[c]) && !(c == nan_col && std::isnan(row[c]))) {
        // The text as written, at most 32 characters ("nan(...)" may be longer).
        throw fail(column() + std::string(p, std::min(ptr, p + 32)) + ", not a finite number");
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
    const double t = row[time_col];
    if (previous_line != 0 && !(t > previous_time)) {
      throw fail("t_s = " + number_text(t) + " s does not come after " +
                 number_text(previous_time) + " s of line " + std::to_string(previous_line) +
                 " (rows are in strictly increasing time)");
    }
    previous_time = t;
    previous_line = line_number;
  }
  return table;
}

sim::RecordedTable read_trajectory_csv(const std::string& path, const TrajectoryCsvLimits& limits) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw std::runtime_error("cannot open " + path);
  if (!fs::is_regular_file(status)) throw std::runtime_error(path + ": is not a regular file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw std::runtime_error("cannot read " + path + ": " + ec.message());
  if (size > limits.max_bytes) {
    throw std::runtime_error(path + ": " + std::to_string(size) + " bytes, more than the " +
                             std::to_string(limits.max_bytes) +
                             " a trajectory may have to be read back (record fewer rows: "
                             "output.decimation)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  text.resize(static_cast<std::size_t>(in.gcount()));
  // A file that grew after its size was taken is not read past it: a partial last row would be
  // an error of its own, the growth is the real one.
  if (in && in.peek() != std::char_traits<char>::eof()) {
    throw std::runtime_error(path + ": changed while it was read");
  }
  return parse_trajectory_csv(text, path, limits);
}

}  // namespace pera::io
