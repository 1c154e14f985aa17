// The error's spectrum and the command's sign flips against signals whose answer is known in
// closed form: a sine's RMS is its amplitude / sqrt(2), two independent sines' variances add.
#include "pera/sim/error_spectrum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pera/sim/run_metrics.hpp"

namespace pera::sim {
namespace {

constexpr double kPi = std::numbers::pi;

// A slow tracking error (0.5 Hz, 3e-3 rad: a circle of period 4 s, whose band starts above
// 1 Hz) plus a fast one (27.8 Hz, 1e-3 rad) on joint 1, the slow one alone on joint 2; 20 s at
// 1 kHz.
TEST(ErrorSpectrum, NamesTheFastSineAndItsShare) {
  const double h = 1e-3;
  const long ticks = 20000;
  ErrorSpectrum s(2, ticks, h);
  EXPECT_EQ(s.segment(), 8192);  // the largest power of two <= 10000
  for (long k = 0; k < ticks; ++k) {
    const double t = k * h;
    const double slow = 3e-3 * std::sin(2.0 * kPi * 0.5 * t);
    Vector e(2);
    e << slow + 1e-3 * std::sin(2.0 * kPi * 27.8 * t + 0.3), slow;
    s.add(e);
  }
  const std::vector<JointOscillation> o = s.result(1.0);
  ASSERT_EQ(o.size(), 2u);
  // The peak bin is within one bin (0.122 Hz) of 27.8 Hz.
  EXPECT_NEAR(o[0].frequency, 27.8, s.bin_width());
  // RMS 1e-3 / sqrt 2: the Hann window's leakage stays inside the band (the main lobe is +-2
  // bins wide), so the band holds the sine's power to the Welch estimate's bias, a few percent
  // for a sine not centred on a bin (scalloping is exact in power for the Hann window summed
  // over the lobe; 3% leaves room for the segments' edges).
  EXPECT_NEAR(o[0].amplitude, 1e-3 / std::sqrt(2.0), 0.03 * 1e-3 / std::sqrt(2.0));
  // Share: 0.5e-6 / (0.5e-6 + 4.5e-6) = 0.1 of the variance; a segment (8.2 s) holds four of the
  // slow sine's periods, so its windowed variance is within a few percent of 4.5e-6 (0.01).
  EXPECT_NEAR(o[0].share, 0.1, 0.01);
  // Joint 2: nothing above 1 Hz but the slow sine's leakage, five bins and more away from it
  // (the Hann window's sidelobes there are below -50 dB).
  EXPECT_LT(o[1].share, 1e-2);
}

TEST(ErrorSpectrum, ALimitCycleAloneOscillates) {
  ErrorSpectrum s(1, 5000, 1e-3);
  for (long k = 0; k < 5000; ++k) {
    s.add(Vector::Constant(1, 2e-3 * std::cos(2.0 * kPi * 12.0 * k * 1e-3)));
  }
  const std::vector<JointOscillation> o = s.result(0.0);
  ASSERT_EQ(o.size(), 1u);
  EXPECT_NEAR(o[0].frequency, 12.0, s.bin_width());
  EXPECT_GT(o[0].share, 0.95);  // all of it but the bins below four
  EXPECT_NEAR(o[0].amplitude, 2e-3 / std::sqrt(2.0), 0.03 * 2e-3 / std::sqrt(2.0));
}

TEST(ErrorSpectrum, TooFewTicksGiveNoFigures) {
  ErrorSpectrum s(1, 1000, 1e-3);
  for (int k = 0; k < 63; ++k) s.add(Vector::Constant(1, 1.0));
  EXPECT_TRUE(s.result(0.0).empty());
}

// Flips are counted between commands beyond 1% of the limit: the dither around zero (0.5% of
// the limit) is not chatter, a swing through it is one flip.
TEST(SignFlips, CountedBeyondOnePercentOfTheLimit) {
  MetricsAccumulator m(2, 1.0, Vector::Constant(2, 10.0));
  const double commands[][2] = {{5.0, 0.05},    {-5.0, -0.05}, {0.05, 0.05},
                                {-0.05, -0.05}, {5.0, 0.05},   {0.0, -0.05},
                                {-5.0, 0.05},   {-5.0, -0.05}, {5.0, 0.05}};
  m.add_tick(0.5, Vector::Zero(2), Vector::Constant(2, -5.0), Vector::Zero(2), 0, std::nullopt);
  double t = 1.0;
  for (const auto& c : commands) {
    Vector u(2);
    u << c[0], c[1];
    m.add_tick(t, Vector::Zero(2), u, u, 0, std::nullopt);
    t += 0.5;
  }
  const RunMetrics r = m.result();
  // Joint 1, after the settle time: 5, -5, (dither), 5, (0), -5, -5, 5: four flips over 4 s.
  EXPECT_DOUBLE_EQ(r.sign_flips_per_second(0), 4.0 / 4.0);
  EXPECT_DOUBLE_EQ(r.sign_flips_per_second(1), 0.0);
}

}  // namespace
}  // namespace pera::sim
