// Intensity measures against closed forms of simple signals.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "plinth/objects/body.hpp"
#include "plinth/objects/default_set.hpp"
#include "plinth/objects/generators.hpp"
#include "plinth/objects/intensity.hpp"

namespace plinth {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Intensity, AriasOfSine) {
  // a = A sin(2 pi f t), f = 2 Hz, 10 whole periods, 200 samples per period.
  // I_a = pi/(2g) * A^2 T / 2. The linear interpolant of the sine differs by O((w dt)^2)
  // = 1e-3 in a^2, averaging to ~(w dt)^2 / 12 < 1e-4 relative; tolerance 2e-4.
  const double A = 3.0, f = 2.0, T = 5.0;
  std::vector<double> a(2001);
  for (std::size_t k = 0; k < a.size(); ++k) a[k] = A * std::sin(2.0 * kPi * f * static_cast<double>(k) * 0.0025);
  const GroundMotion m = make_uniform_motion("sine", 0.0025, a);
  const IntensityMeasures im = intensity_measures(m);
  const double expected = kPi / (2.0 * kStandardGravity) * A * A * T / 2.0;
  EXPECT_NEAR(im.arias_intensity_mps, expected, 2e-4 * expected);
  EXPECT_NEAR(im.pga_mps2, A, 1e-12);
  EXPECT_NEAR(im.pga_time_s, 0.125, 1e-12);  // first peak, a quarter period
  EXPECT_DOUBLE_EQ(im.duration_s, T);
  // Husid curve of a sine over whole periods is nearly linear: D5-95 ~ 0.9 T, to within
  // the half-period wobble of sin^2 (|H - t/T| <= 1/(4 pi f T) ~ 0.008 of T).
  EXPECT_NEAR(im.significant_duration_s, 0.9 * T, 0.01 * T);
}

TEST(Intensity, ConstantSignalClosedForms) {
  // a = c on [0, T]: v = c t, d = c t^2 / 2, Husid linear so D5-95 = 0.9 T exactly
  // (linear interpolation of a linear curve); integrals exact, so 1e-12.
  const GroundMotion m = make_uniform_motion("c", 0.01, std::vector<double>(401, 1.5));
  const IntensityMeasures im = intensity_measures(m);
  EXPECT_NEAR(im.pgv_mps, 1.5 * 4.0, 1e-12);
  EXPECT_NEAR(im.pgd_m, 1.5 * 16.0 / 2.0, 1e-11);
  EXPECT_NEAR(im.significant_duration_s, 0.9 * 4.0, 1e-9);
  EXPECT_NEAR(im.arias_intensity_mps, kPi / (2.0 * kStandardGravity) * 1.5 * 1.5 * 4.0, 1e-12);
  EXPECT_EQ(im.pga_v_mps2, 0.0);
}

TEST(Intensity, PeakVelocityInsideASegmentIsFound) {
  // a goes 1 -> -1 over 1 s: v = t - t^2 peaks at 0.25 mid-segment and is 0 at the end;
  // d = t^2/2 - t^3/3 = 1/6 at t = 1 (v >= 0 throughout, so that is the peak).
  GroundMotion m = make_uniform_motion("tri", 1.0, {1.0, -1.0}, {0.0, -4.0});
  const IntensityMeasures im = intensity_measures(m);
  EXPECT_NEAR(im.pgv_mps, 0.25, 1e-15);
  EXPECT_NEAR(im.pgd_m, 1.0 / 6.0, 1e-15);
  EXPECT_EQ(im.pga_v_mps2, 4.0);
  // Displacement peak inside a segment: a = -1 -> -1 from v0 = 1 over 2 s: v = 1 - t,
  // d = t - t^2/2 peaks at t = 1 with 0.5 and is 0 at t = 2.
  GroundMotion m2;
  m2.time_s = {0.0, 1e-9, 2.0 + 1e-9};
  m2.accel_h_mps2 = {2e9, -1.0, -1.0};  // the first 1e-9 s is an impulse giving v = 1
  const IntensityMeasures im2 = intensity_measures(m2);
  EXPECT_NEAR(im2.pgd_m, 0.5, 1e-6);  // the impulse segment shifts d by O(1e-9)
}

TEST(Intensity, OneSinePulseVelocityAndDisplacement) {
  // a = A sin(w t) on [0, T]: v = A/w (1 - cos w t), PGV = 2A/w = A/(pi f) at T/2;
  // d = A/w (t - sin(w t)/w), at T: A T / w = A / (2 pi f^2); v(T) = 0 so d stays there.
  // The piecewise-linear pulse (800 samples) is within (w h)^2/12 ~ 5e-6 of the sine.
  PulseSpec p;
  p.shape = PulseShape::OneSine;
  p.amplitude_mps2 = 2.0;
  p.frequency_hz = 1.25;
  p.dt_s = 0.001;
  const GroundMotion m = make_pulse(p);
  const IntensityMeasures im = intensity_measures(m);
  EXPECT_NEAR(im.pgv_mps, 2.0 / (kPi * 1.25), 1e-5);
  EXPECT_NEAR(im.pgd_m, 2.0 / (2.0 * kPi * 1.25 * 1.25), 1e-5);
  EXPECT_NEAR(im.pga_mps2, 2.0, 1e-12);
}

TEST(Intensity, ZeroMotion) {
  const IntensityMeasures im = intensity_measures(make_uniform_motion("z", 0.1, std::vector<double>(5, 0.0)));
  EXPECT_EQ(im.pga_mps2, 0.0);
  EXPECT_EQ(im.arias_intensity_mps, 0.0);
  EXPECT_EQ(im.significant_duration_s, 0.0);
}

TEST(DefaultSet, EightDeterministicMotionsAtThePga) {
  const auto set = default_seismic_set(0.3);
  ASSERT_EQ(set.size(), 8u);
  const auto again = default_seismic_set(0.3);
  EXPECT_EQ(set, again);
  std::vector<std::string> names;
  for (const GroundMotion& m : set) {
    validate(m);
    EXPECT_FALSE(m.has_vertical()) << m.name;
    // Scaled by the peak sample, so equal to rounding.
    EXPECT_NEAR(intensity_measures(m).pga_mps2, 0.3 * kStandardGravity, 1e-12) << m.name;
    names.push_back(m.name);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"kt_firm_seed1", "kt_firm_seed2", "kt_soft_seed3", "kt_soft_seed4",
                                             "pulse_one_sine_1hz", "pulse_ricker_1p5hz", "harmonic_2hz",
                                             "harmonic_5hz"}));
  EXPECT_NEAR(intensity_measures(default_seismic_set(0.5)[0]).pga_mps2, 0.5 * kStandardGravity, 1e-12);
  EXPECT_THROW(default_seismic_set(0.0), std::invalid_argument);
  EXPECT_THROW(default_seismic_set(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace plinth
