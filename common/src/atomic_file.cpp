#include "pera/common/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>

namespace pera::common {

namespace fs = std::filesystem;

namespace {

std::string errno_text(int err) { return std::strerror(err); }

// A random suffix for temporary names: unpredictable (a name planted in advance is unlikely to
// be hit, and one that is gets EEXIST, never followed) and distinct across threads and processes.
std::string random_suffix() {
  thread_local std::mt19937_64 gen([] {
    std::random_device rd;
    const auto now = std::chrono::steady_clock::now().time_since_epoch().count();
    return (static_cast<std::uint64_t>(rd()) << 32) ^ rd() ^ static_cast<std::uint64_t>(now) ^
           (static_cast<std::uint64_t>(getpid()) << 16);
  }());
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(gen()));
  return buf;
}

}  // namespace

TempFile::TempFile(fs::path target) : target_(std::move(target)) {
  const fs::path dir = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  for (int attempt = 0; attempt < 64; ++attempt) {
    fs::path candidate = dir / (".pera-tmp." + target_.filename().string() + "." + random_suffix());
    fd_ = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd_ >= 0) {
      temp_ = std::move(candidate);
      return;
    }
    if (errno != EEXIST) {
      throw OutputError("cannot create a file in " + dir.string() + ": " + errno_text(errno));
    }
  }
  throw OutputError("cannot create a temporary file in " + dir.string() + ": every name taken");
}

TempFile::~TempFile() { discard(); }

TempFile::TempFile(TempFile&& o) noexcept
    : fd_(o.fd_), target_(std::move(o.target_)), temp_(std::move(o.temp_)) {
  o.fd_ = -1;
  o.temp_.clear();
}

TempFile& TempFile::operator=(TempFile&& o) noexcept {
  if (this != &o) {
    discard();
    fd_ = o.fd_;
    target_ = std::move(o.target_);
    temp_ = std::move(o.temp_);
    o.fd_ = -1;
    o.temp_.clear();
  }
  return *this;
}

void TempFile::write(const char* data, std::size_t size) {
  if (fd_ < 0) throw OutputError("write to a closed file " + target_.string());
  while (size > 0) {
    const ssize_t n = ::write(fd_, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw OutputError("cannot write " + target_.string() + ": " + errno_text(errno));
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

std::int64_t TempFile::seek(std::int64_t offset, int whence) {
  if (fd_ < 0) throw OutputError("seek in a closed file " + target_.string());
  const off_t at = ::lseek(fd_, static_cast<off_t>(offset), whence);
  if (at < 0) throw OutputError("cannot seek in " + target_.string() + ": " + errno_text(errno));
  return static_cast<std::int64_t>(at);
}

void TempFile::commit() {
  if (fd_ < 0) throw OutputError("commit of a closed file " + target_.string());
  if (::fsync(fd_) != 0) {
    const int err = errno;
    discard();
    throw OutputError("cannot sync " + target_.string() + ": " + errno_text(err));
  }
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const int err = errno;
    discard();
    throw OutputError("cannot close " + target_.string() + ": " + errno_text(err));
  }
  // rename() replaces a symlink at the target itself, never what it points to.
  if (::rename(temp_.c_str(), target_.c_str()) != 0) {
    const int err = errno;
    discard();
    throw OutputError("cannot rename onto " + target_.string() + ": " + errno_text(err));
  }
  temp_.clear();
}

void TempFile::discard() noexcept {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  if (!temp_.empty()) {
    ::unlink(temp_.c_str());
    temp_.clear();
  }
}

void write_file_atomically(const std::string& path, const std::string& content) {
  TempFile f{fs::path(path)};
  f.write(content.data(), content.size());
  f.commit();
}

}  // namespace pera::common
