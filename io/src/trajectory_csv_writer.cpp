#include "pera/io/trajectory_csv_writer.hpp"

#include <charconv>

namespace pera::io {

void append_csv_header(std::string& out, const std::vector<std::string>& columns) {
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (c) out += ',';
    out += columns[c];
  }
  out += '\n';
}

void append_csv_row(std::string& out, const double* row, std::size_t cols) {
  char buf[32];
  for (std::size_t c = 0; c < cols; ++c) {
    if (c) out += ',';
    const auto res = std::to_chars(buf, buf + sizeof buf, row[c]);
    out.append(buf, res.ptr);
  }
  out += '\n';
}

TrajectoryCsvWriter::TrajectoryCsvWriter(common::TempFile file,
                                         const std::vector<std::string>& columns)
    : file_(std::move(file)) {
  // A row is at most 25 characters a number: a chunk plus one row never reallocates.
  buffer_.reserve(kChunkBytes + 25 * columns.size() + 64);
  append_csv_header(buffer_, columns);
}

bool TrajectoryCsvWriter::add_row(const double* row, std::size_t cols) {
  if (failed()) return false;
  append_csv_row(buffer_, row, cols);
  ++rows_;
  if (buffer_.size() >= kChunkBytes) flush();
  return !failed();
}

void TrajectoryCsvWriter::flush() {
  if (failed()) return;
  try {
    file_.write(buffer_.data(), buffer_.size());
  } catch (const common::OutputError& e) {
    error_ = e.what();
    file_.discard();  // free the disk at once: a full disk is the usual cause
  }
  buffer_.clear();
}

common::TempFile& TrajectoryCsvWriter::finish() {
  flush();
  if (failed()) throw common::OutputError(error_);
  return file_;
}

}  // namespace pera::io
