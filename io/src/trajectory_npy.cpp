#include "pera/io/trajectory_npy.hpp"

#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "pera/common/bounded_file.hpp"
#include "pera/common/number_text.hpp"

namespace pera::io {

namespace {

// What the header says: the fields (all float64) in order, their byte order, the record count.
struct NpyLayout {
  std::vector<std::string> columns;
  bool swapped = false;  // the file's byte order is not the machine's
  std::uint64_t rows = 0;
  std::size_t data_at = 0;
};

// A cursor over the header dict, which is a Python literal; pera's readers take the subset
// numpy writes for a structured array: quoted names, a list of 2-tuples, False, (N,).
class DictText {
 public:
  DictText(std::string_view text, const std::string& source) : s_(text), source_(source) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(source_ + ": npy header: " + what);
  }
  void spaces() {
    while (at_ < s_.size() && (s_[at_] == ' ' || s_[at_] == '\n')) ++at_;
  }
  bool take(char c) {
    spaces();
    if (at_ < s_.size() && s_[at_] == c) {
      ++at_;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!take(c)) fail(std::string("expected '") + c + "' at byte " + std::to_string(at_));
  }
  std::string quoted() {
    spaces();
    if (at_ >= s_.size() || (s_[at_] != '\'' && s_[at_] != '"')) fail("expected a quoted name");
    const char q = s_[at_++];
    const std::size_t end = s_.find(q, at_);
    if (end == std::string_view::npos) fail("a name without its closing quote");
    std::string out(s_.substr(at_, end - at_));
    at_ = end + 1;
    return out;
  }
  std::string_view word() {
    spaces();
    const std::size_t start = at_;
    while (at_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[at_])) != 0)) ++at_;
    return s_.substr(start, at_ - start);
  }

 private:
  std::string_view s_;
  const std::string& source_;
  std::size_t at_ = 0;
};

void read_descr(DictText& d, NpyLayout& layout) {
  if (!d.take('[')) d.fail("descr is not a list of fields (pera writes a structured array)");
  bool first_type = true;
  while (!d.take(']')) {
    if (!layout.columns.empty()) d.expect(',');
    if (d.take(']')) break;  // a trailing comma
    d.expect('(');
    layout.columns.push_back(d.quoted());
    d.expect(',');
    const std::string type = d.quoted();
    if (type != "<f8" && type != ">f8") {
      d.fail("field '" + layout.columns.back() + "' is '" + type + "', not float64 ('<f8')");
    }
    const bool swapped = (type == "<f8") != (std::endian::native == std::endian::little);
    if (!first_type && swapped != layout.swapped) d.fail("fields of both byte orders");
    layout.swapped = swapped;
    first_type = false;
    d.expect(')');
  }
  if (layout.columns.empty()) d.fail("no fields");
}

NpyLayout read_layout(const std::string& bytes, const std::string& source) {
  auto fail = [&](const std::string& what) -> std::runtime_error {
    return std::runtime_error(source + ": " + what);
  };
  if (bytes.size() < 10 || bytes.compare(0, 6, "\x93NUMPY") != 0) {
    throw fail("not a .npy file (no \\x93NUMPY magic)");
  }
  const int major = static_cast<unsigned char>(bytes[6]);
  if (major < 1 || major > 3) throw fail("npy format " + std::to_string(major) + ", not 1 to 3");
  const std::size_t width = major == 1 ? 2 : 4;
  if (bytes.size() < 8 + width) throw fail("cut short in its header");
  std::size_t length = 0;
  for (std::size_t b = 0; b < width; ++b) {
    length |= static_cast<std::size_t>(static_cast<unsigned char>(bytes[8 + b])) << (8 * b);
  }
  NpyLayout layout;
  layout.data_at = 8 + width + length;
  if (layout.data_at > bytes.size()) throw fail("cut short in its header");
  DictText d(std::string_view(bytes).substr(8 + width, length), source);
  d.expect('{');
  bool descr = false, order = false, shape = false;
  while (!d.take('}')) {
    if (descr || order || shape) {
      d.expect(',');
      if (d.take('}')) break;
    }
    const std::string key = d.quoted();
    d.expect(':');
    if (key == "descr" && !descr) {
      read_descr(d, layout);
      descr = true;
    } else if (key == "fortran_order" && !order) {
      if (d.word() != "False") d.fail("fortran_order is not False");
      order = true;
    } else if (key == "shape" && !shape) {
      d.expect('(');
      const std::string_view n = d.word();
      if (n.empty() || n.size() > 19) d.fail("shape is not (rows,)");
      layout.rows = std::stoull(std::string(n));
      d.expect(',');
      d.expect(')');
      shape = true;
    } else {
      d.fail("unexpected key '" + key + "'");
    }
  }
  if (!descr || !order || !shape) d.fail("needs descr, fortran_order and shape");
  return layout;
}

}  // namespace

sim::RecordedTable parse_trajectory_npy(const std::string& bytes, const std::string& source,
                                        const TrajectoryCsvLimits& limits) {
  NpyLayout layout = read_layout(bytes, source);
  auto fail = [&](const std::string& what) -> std::runtime_error {
    return std::runtime_error(source + ": " + what);
  };
  std::unordered_set<std::string> seen;
  std::size_t time_col = layout.columns.size(), nan_col = layout.columns.size();
  for (std::size_t c = 0; c < layout.columns.size(); ++c) {
    const std::string& name = layout.columns[c];
    if (name.empty()) throw fail("field " + std::to_string(c + 1) + " has no name");
    if (!seen.insert(name).second) throw fail("field " + name + " is named twice");
    if (name == "t_s") time_col = c;
    if (name == "H_J") nan_col = c;
  }
  if (time_col == layout.columns.size()) throw fail("no t_s field (the time of each row)");
  const std::size_t cols = layout.columns.size();
  if (layout.rows > limits.max_values / cols) {
    throw fail(std::to_string(layout.rows) + " rows of " + std::to_string(cols) +
               " fields, more than the " + std::to_string(limits.max_values) +
               " numbers a trajectory may hold");
  }
  const std::size_t values = static_cast<std::size_t>(layout.rows) * cols;
  if (bytes.size() - layout.data_at != values * sizeof(double)) {
    throw fail("holds " + std::to_string(bytes.size() - layout.data_at) + " bytes of data, its " +
               "header says " + std::to_string(values * sizeof(double)) + " (" +
               std::to_string(layout.rows) + " rows of " + std::to_string(cols) + " float64)");
  }
  sim::RecordedTable table(std::move(layout.columns));
  table.reserve(static_cast<std::size_t>(layout.rows));
  const char* p = bytes.data() + layout.data_at;
  double previous_time = 0.0;
  for (std::size_t r = 0; r < layout.rows; ++r) {
    double* row = table.append_row();
    std::memcpy(row, p + r * cols * sizeof(double), cols * sizeof(double));
    for (std::size_t c = 0; c < cols; ++c) {
      if (layout.swapped) {
        std::uint64_t u = 0;
        std::memcpy(&u, &row[c], sizeof u);
        u = __builtin_bswap64(u);
        std::memcpy(&row[c], &u, sizeof u);
      }
      if (!std::isfinite(row[c]) && !(c == nan_col && std::isnan(row[c]))) {
        throw fail("row " + std::to_string(r + 1) + ": " + table.columns()[c] + " is " +
                   common::format_number(row[c]) + ", not a finite number");
      }
    }
    const double t = row[time_col];
    if (r > 0 && !(t > previous_time)) {
      throw fail("row " + std::to_string(r + 1) + ": t_s = " + common::format_number(t) +
                 " s does not come after " + common::format_number(previous_time) +
                 " s (rows are in strictly increasing time)");
    }
    previous_time = t;
  }
  return table;
}

sim::RecordedTable read_trajectory_npy(const std::string& path, const TrajectoryCsvLimits& limits) {
  std::string bytes;
  switch (common::read_bounded_file(path, static_cast<std::size_t>(limits.max_bytes), bytes)) {
    case common::BoundedRead::kOk:
      break;
    case common::BoundedRead::kCannotOpen:
      throw std::runtime_error("cannot open " + path);
    case common::BoundedRead::kNotRegular:
      throw std::runtime_error(path + ": is not a regular file");
    case common::BoundedRead::kTooLarge:
      throw std::runtime_error(path + ": more than the " + std::to_string(limits.max_bytes) +
                               " bytes a trajectory may have to be read back (record fewer "
                               "rows: output.decimation)");
  }
  return parse_trajectory_npy(bytes, path, limits);
}

sim::RecordedTable read_trajectory_file(const std::string& path,
                                        const TrajectoryCsvLimits& limits) {
  const bool npy = path.size() >= 4 && path.compare(path.size() - 4, 4, ".npy") == 0;
  return npy ? read_trajectory_npy(path, limits) : read_trajectory_csv(path, limits);
}

}  // namespace pera::io
