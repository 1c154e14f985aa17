#include "pera/sim/error_spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unsupported/Eigen/FFT>

namespace pera::sim {
namespace {

long segment_for(long expected_ticks) {
  long s = kMinSpectrumTicks;
  while (2 * s <= expected_ticks / 2 && 2 * s <= kMaxSegmentTicks) s *= 2;
  return s;
}

}  // namespace

ErrorSpectrum::ErrorSpectrum(int dof, long expected_ticks, double period)
    : n_(dof), segment_(segment_for(expected_ticks)), period_(period) {
  ring_.assign(static_cast<std::size_t>(n_),
               std::vector<double>(static_cast<std::size_t>(segment_)));
  power_.assign(static_cast<std::size_t>(n_),
                std::vector<double>(static_cast<std::size_t>(segment_ / 2 + 1), 0.0));
  windowed_.assign(static_cast<std::size_t>(segment_), 0.0);
  spectrum_.reserve(static_cast<std::size_t>(segment_));
}

double ErrorSpectrum::bin_width() const { return 1.0 / (static_cast<double>(segment_) * period_); }

void ErrorSpectrum::add(const Vector& error) {
  const long slot = added_ % segment_;
  for (int i = 0; i < n_; ++i) {
    ring_[static_cast<std::size_t>(i)][static_cast<std::size_t>(slot)] = error(i);
  }
  ++added_;
  // A segment ends every half segment once the first is full (half-overlapping).
  if (added_ >= segment_ && (added_ - segment_) % (segment_ / 2) == 0) {
    process(ring_, segment_, added_ % segment_, power_, segments_);
  }
}

// The periodogram of `length` samples of each joint's ring, oldest at `start`, added to
// `power` (zero-padded to the segment when shorter).
void ErrorSpectrum::process(const std::vector<std::vector<double>>& buffers, long length,
                            long start, std::vector<std::vector<double>>& power,
                            long& count) const {
  // The scratch is the spectrum's own, made once: a segment ends inside the loop, which makes
  // no allocation per tick (the FFT's plan for this length is made at the first segment).
  std::vector<double>& x = windowed_;
  std::fill(x.begin(), x.end(), 0.0);
  std::vector<std::complex<double>>& spectrum = spectrum_;
  double window_power = 0.0;
  for (long k = 0; k < length; ++k) {
    const double w = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * (k + 0.5) / length);
    window_power += w * w;
  }
  for (int i = 0; i < n_; ++i) {
    const std::vector<double>& b = buffers[static_cast<std::size_t>(i)];
    double mean = 0.0;
    for (long k = 0; k < length; ++k) mean += b[static_cast<std::size_t>((start + k) % segment_)];
    mean /= static_cast<double>(length);
    for (long k = 0; k < length; ++k) {
      const double w = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * (k + 0.5) / length);
      x[static_cast<std::size_t>(k)] =
          w * (b[static_cast<std::size_t>((start + k) % segment_)] - mean);
    }
    fft_.fwd(spectrum, x);
    // Parseval: sum_k |X_k|^2 = N sum (w x)^2, and sum (w x)^2 / sum w^2 estimates the
    // variance; the interior bins count twice (their negative frequencies).
    std::vector<double>& p = power[static_cast<std::size_t>(i)];
    const double scale = 1.0 / (static_cast<double>(segment_) * window_power);
    for (long k = 0; k <= segment_ / 2; ++k) {
      const double twice = k == 0 || k == segment_ / 2 ? 1.0 : 2.0;
      p[static_cast<std::size_t>(k)] +=
          twice * scale * std::norm(spectrum[static_cast<std::size_t>(k)]);
    }
  }
  ++count;
}

std::vector<JointOscillation> ErrorSpectrum::result(double cut) const {
  std::vector<std::vector<double>> power = power_;
  long count = segments_;
  if (count == 0) {
    if (added_ < kMinSpectrumTicks) return {};
    process(ring_, added_, 0, power, count);
  }
  const double df = bin_width();
  const long first = std::max(4L, static_cast<long>(std::floor(cut / df)) + 1);
  std::vector<JointOscillation> out(static_cast<std::size_t>(n_));
  for (int i = 0; i < n_; ++i) {
    const std::vector<double>& p = power[static_cast<std::size_t>(i)];
    double total = 0.0, band = 0.0, peak = -1.0;
    JointOscillation& o = out[static_cast<std::size_t>(i)];
    for (long k = 0; k <= segment_ / 2; ++k) {
      const double pk = p[static_cast<std::size_t>(k)];
      total += pk;
      if (k < first) continue;
      band += pk;
      if (pk > peak) {
        peak = pk;
        o.frequency = static_cast<double>(k) * df;
      }
    }
    o.amplitude = std::sqrt(band / static_cast<double>(count));
    o.share = total > 0.0 ? band / total : 0.0;
  }
  return out;
}

}  // namespace pera::sim
