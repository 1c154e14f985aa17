#include "pera/io/trajectory_npy_writer.hpp"

#include <bit>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace pera::io {

namespace {

// The largest row count's digits: the header is laid out for it, then the real count takes its
// place and the padding grows by the difference.
constexpr std::uint64_t kWidestCount = 99'999'999'999'999'999ull;

std::string header_dict(const std::vector<std::string>& columns, std::uint64_t rows) {
  const char* const type = std::endian::native == std::endian::little ? "'<f8'" : "'>f8'";
  std::string d = "{'descr': [";
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const std::string& name = columns[c];
    if (name.empty()) throw std::invalid_argument("npy: a column without a name");
    for (const char ch : name) {
      const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                      (ch >= '0' && ch <= '9') || ch == '_';
      if (!ok) throw std::invalid_argument("npy: column '" + name + "' is not a field name");
    }
    if (c) d += ", ";
    d += "('";
    d += name;
    d += "', ";
    d += type;
    d += ')';
  }
  d += "], 'fortran_order': False, 'shape': (";
  d += std::to_string(rows);
  d += ",), }";
  return d;
}

}  // namespace

std::string npy_header(const std::vector<std::string>& columns, std::uint64_t rows) {
  const std::size_t widest = header_dict(columns, kWidestCount).size();
  std::string dict = header_dict(columns, rows);
  // magic (6) + version (2) + length (2 in 1.0, 4 in 2.0) + dict + padding + '\n', to 64 bytes.
  const bool v2 = 10 + widest + 1 > 65535;
  const std::size_t prefix = v2 ? 12 : 10;
  const std::size_t total = (prefix + widest + 1 + 63) / 64 * 64;
  dict.append(total - prefix - dict.size() - 1, ' ');
  dict += '\n';
  std::string h = "\x93NUMPY";
  h += static_cast<char>(v2 ? 2 : 1);
  h += '\0';
  const std::size_t length = dict.size();
  for (std::size_t byte = 0; byte < (v2 ? 4u : 2u); ++byte) {
    h += static_cast<char>((length >> (8 * byte)) & 0xff);  // little-endian, as the format says
  }
  return h + dict;
}

std::string format_trajectory_npy(const sim::RecordedTable& table) {
  std::string out = npy_header(table.columns(), table.rows());
  const std::size_t bytes = table.rows() * table.cols() * sizeof(double);
  const std::size_t at = out.size();
  out.resize(at + bytes);
  if (bytes > 0) std::memcpy(out.data() + at, table.row(0), bytes);
  return out;
}

TrajectoryNpyWriter::TrajectoryNpyWriter(common::TempFile file,
                                         const std::vector<std::string>& columns)
    : file_(std::move(file)), columns_(columns) {
  buffer_.reserve(kChunkBytes + columns.size() * sizeof(double));
  // The header goes first with no rows, and is written again with the count by finish().
  buffer_.append(npy_header(columns_, 0));
}

bool TrajectoryNpyWriter::add_row(const double* row, std::size_t cols) {
  if (failed()) return false;
  buffer_.append(reinterpret_cast<const char*>(row), cols * sizeof(double));
  ++rows_;
  if (buffer_.size() >= kChunkBytes) flush();
  return !failed();
}

void TrajectoryNpyWriter::flush() {
  if (failed()) return;
  try {
    file_.write(buffer_.data(), buffer_.size());
  } catch (const common::OutputError& e) {
    error_ = e.what();
    file_.discard();  // free the disk at once: a full disk is the usual cause
  }
  buffer_.clear();
}

common::TempFile& TrajectoryNpyWriter::finish() {
  flush();
  if (!failed()) {
    try {
      const std::string header = npy_header(columns_, static_cast<std::uint64_t>(rows_));
      file_.seek(0, SEEK_SET);
      file_.write(header.data(), header.size());
    } catch (const common::OutputError& e) {
      error_ = e.what();
      file_.discard();
    }
  }
  if (failed()) throw common::OutputError(error_);
  return file_;
}

}  // namespace pera::io
