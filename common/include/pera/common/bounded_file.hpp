// Reading a whole input file with a size limit, for every file a user hands in (scenario, URDF):
// it stops one byte past the limit instead of filling memory (a path can name /dev/zero), and
// it grows its buffer as the bytes arrive, so that a small file costs what it holds, not the
// limit (a 16 MB zeroed buffer for a 10 kB URDF took 15 ms).
#pragma once

#include <algorithm>
#include <cstddef>
#include <fstream>
#include <string>

namespace pera::common {

enum class BoundedRead { kOk, kCannotOpen, kTooLarge };

/// Reads `path` into `text`: kTooLarge when it holds more than max_bytes (text then holds the
/// first max_bytes + 1 bytes), kCannotOpen when it cannot be opened.
inline BoundedRead read_bounded_file(const std::string& path, std::size_t max_bytes,
                                     std::string& text) {
  text.clear();
  std::ifstream in(path, std::ios::binary);
  if (!in) return BoundedRead::kCannotOpen;
  constexpr std::size_t kChunk = std::size_t{64} << 10;
  while (text.size() <= max_bytes) {
    const std::size_t old = text.size();
    const std::size_t want = std::min(kChunk, max_bytes + 1 - old);
    text.resize(old + want);
    in.read(text.data() + old, static_cast<std::streamsize>(want));
    text.resize(old + static_cast<std::size_t>(in.gcount()));
    if (!in) break;  // end of file (or a read error: what was read is all there is)
  }
  return text.size() > max_bytes ? BoundedRead::kTooLarge : BoundedRead::kOk;
}

}  // namespace pera::common
