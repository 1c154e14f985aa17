// Reading a whole input file with a size limit, for every file a user hands in (scenario, URDF,
// waypoint csv, sweep and tune files): only a regular file is read (a FIFO would block the
// reader for ever until a writer comes, a device such as /dev/zero never ends), found without
// blocking; it stops one byte past the limit instead of filling memory, and it grows its buffer
// as the bytes arrive, so that a small file costs what it holds, not the limit (a 16 MB zeroed
// buffer for a 10 kB URDF took 15 ms).
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <string>

namespace pera::common {

enum class BoundedRead { kOk, kCannotOpen, kNotRegular, kTooLarge };

/// Reads `path` into `text`: kNotRegular (nothing read) for a folder, a FIFO, a socket or a
/// device; kTooLarge when it holds more than max_bytes (text then holds the first max_bytes + 1
/// bytes); kCannotOpen when it cannot be opened (or read).
inline BoundedRead read_bounded_file(const std::string& path, std::size_t max_bytes,
                                     std::string& text) {
  text.clear();
  // Checked by name first, so that a device is never opened (opening some has effects: a tty,
  // a tape, a watchdog), then on the open descriptor (the name may have changed in between).
  struct stat named {};
  if (::stat(path.c_str(), &named) == 0 && !S_ISREG(named.st_mode)) return BoundedRead::kNotRegular;
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer. A regular file
  // ignores the flag; it is cleared before reading all the same.
  int fd = -1;
  do {
    fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  } while (fd < 0 && errno == EINTR);
  if (fd < 0) return BoundedRead::kCannotOpen;
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) return BoundedRead::kCannotOpen;
  if (!S_ISREG(st.st_mode)) return BoundedRead::kNotRegular;
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0) return BoundedRead::kCannotOpen;
  constexpr std::size_t kChunk = std::size_t{64} << 10;
  while (text.size() <= max_bytes) {
    const std::size_t old = text.size();
    const std::size_t want = std::min(kChunk, max_bytes + 1 - old);
    text.resize(old + want);
    const ssize_t got = ::read(fd, text.data() + old, want);
    if (got < 0 && errno == EINTR) {
      text.resize(old);
      continue;
    }
    if (got < 0) {
      text.clear();
      return BoundedRead::kCannotOpen;
    }
    text.resize(old + static_cast<std::size_t>(got));
    if (got == 0) break;  // end of file
  }
  return text.size() > max_bytes ? BoundedRead::kTooLarge : BoundedRead::kOk;
}

}  // namespace pera::common
