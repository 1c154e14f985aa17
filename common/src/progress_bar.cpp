#include "pera/common/progress_bar.hpp"

#include <unistd.h>

#include <cstdio>
#include <utility>

namespace pera::common {

ProgressBar::ProgressBar(std::string label, std::string unit, long total, long already, bool quiet)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      already_(already),
      quiet_(quiet),
      tty_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()) {}

void ProgressBar::finish(long done) {
  if (quiet_ || total_ <= 0 || !shown_) return;
  if (done >= total_) return update(total_);  // its last line ends the bar
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "%s%s: finished at %ld of at most %ld %s, %.1f s\n", tty_ ? "\n" : "",
               label_.c_str(), done, total_, unit_.c_str(), s);
}

void ProgressBar::update(long done) {
  if (quiet_ || total_ <= 0) return;
  shown_ = true;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = s > 0.0 ? static_cast<double>(done - already_) / s : 0.0;
  const double eta = rate > 0.0 ? static_cast<double>(total_ - done) / rate : 0.0;
  if (tty_) {
    const int width = 30;
    const int filled = static_cast<int>(width * done / total_);
    std::fprintf(stderr, "\r[%s%s] %ld/%ld %s, %.1f %s/s, %.0f s left ",
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), '.').c_str(), done, total_,
                 unit_.c_str(), rate, unit_.c_str(), eta);
    if (done == total_) std::fprintf(stderr, "\n");
  } else if (done == total_ || done * 10 / total_ > last_tenth_) {
    last_tenth_ = done * 10 / total_;
    std::fprintf(stderr, "%s: %ld/%ld %s, %.1f %s/s\n", label_.c_str(), done, total_, unit_.c_str(),
                 rate, unit_.c_str());
  }
}

}  // namespace pera::common
