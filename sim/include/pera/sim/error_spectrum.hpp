// The tracking error's spectrum after the settle time, by Welch's method, accumulated a tick at
// a time in memory bounded by the segment (never by the run's length): Hann-windowed segments
// of a power-of-two length, half-overlapping, each with its mean removed, their periodograms
// averaged. What it names: a joint's oscillation above a cut frequency (twice the trajectory's
// fundamental, and at least four of the spectrum's bins, where the slow tracking error's window
// leakage has died away): the band's dominant frequency, its RMS amplitude (the square root of
// the band's power) and its share of the error's variance. docs/loop_analysis.md.
#pragma once

#include <complex>
#include <unsupported/Eigen/FFT>
#include <vector>

#include "pera/model/types.hpp"

namespace pera::sim {

/// One joint's oscillation after the settle time.
struct JointOscillation {
  double frequency = 0.0;  ///< of the band's largest bin [Hz]
  double amplitude = 0.0;  ///< RMS of the band [rad]
  double share = 0.0;      ///< of the error's variance, 0..1
};

/// A joint oscillates (a limit cycle or chatter, not tracking error) when its band holds more
/// than this share of its error's variance, with an RMS at or above a floor: what the sensors
/// resolve (io::oscillation_floor).
inline constexpr double kOscillationShare = 0.5;
/// Fewer ticks after the settle time than this: no spectrum.
inline constexpr long kMinSpectrumTicks = 64;
inline constexpr long kMaxSegmentTicks = 1L << 16;

class ErrorSpectrum {
 public:
  /// `expected_ticks`: the ticks the run will add (after its settle time), which sets the
  /// segment: the largest power of two at most half of them (so that at least three half-
  /// overlapping segments fit), within [kMinSpectrumTicks, kMaxSegmentTicks].
  ErrorSpectrum(int dof, long expected_ticks, double period);
  void add(const Vector& error);
  /// The figures, with the band above `cut` [Hz] (raised to four bins); empty when no segment
  /// was completed (a run shorter than expected: the last partial segment is used if it holds
  /// at least kMinSpectrumTicks ticks).
  std::vector<JointOscillation> result(double cut) const;
  double bin_width() const;  ///< [Hz]
  long segment() const { return segment_; }

 private:
  void process(const std::vector<std::vector<double>>& buffers, long length, long start,
               std::vector<std::vector<double>>& power, long& count) const;

  int n_;
  long segment_;
  double period_;
  long added_ = 0;
  std::vector<std::vector<double>> ring_;   ///< per joint, the last segment_ samples
  std::vector<std::vector<double>> power_;  ///< per joint, summed one-sided periodograms
  long segments_ = 0;
  // Scratch of process(), kept so that a segment allocates nothing (result() uses it too).
  mutable Eigen::FFT<double> fft_;
  mutable std::vector<double> windowed_;
  mutable std::vector<std::complex<double>> spectrum_;
};

}  // namespace pera::sim
