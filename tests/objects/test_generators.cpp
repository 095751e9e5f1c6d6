// Synthetic motions: amplitudes and shapes at known instants, exact pulse boundaries,
// Kanai-Tajimi determinism and variance, input validation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "plinth/objects/generators.hpp"
#include "plinth/objects/intensity.hpp"

namespace plinth {
namespace {

constexpr double kPi = std::numbers::pi;

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no exception>";
}

double peak(const GroundMotion& m) {
  double p = 0.0;
  for (double a : m.accel_h_mps2) p = std::max(p, std::abs(a));
  return p;
}

bool has_sample_at(const GroundMotion& m, double t) {
  return std::find(m.time_s.begin(), m.time_s.end(), t) != m.time_s.end();
}

TEST(Harmonic, DisplacementAmplitudeGivesAccelerationAmplitude) {
  // Seed table: D = 1.5 mm; A_a = (2 pi f)^2 D.
  HarmonicSpec spec;
  spec.frequency_hz = 3.0;
  spec.displacement_amplitude_m = 1.5e-3;
  spec.duration_s = 2.0;
  const GroundMotion m = make_harmonic(spec);
  validate(m);
  const double A = std::pow(2.0 * kPi * 3.0, 2) * 1.5e-3;
  // Every sample is the formula to rounding (1e-12 relative to A).
  for (std::size_t k = 0; k < m.size(); ++k)
    EXPECT_NEAR(m.accel_h_mps2[k], -A * std::sin(2.0 * kPi * 3.0 * m.time_s[k]), 1e-12 * A);
  // dt = period / 64 and whole periods: the quarter-period peaks are samples.
  EXPECT_NEAR(peak(m), A, 1e-12 * A);
  EXPECT_DOUBLE_EQ(m.end_time(), 2.0);
  EXPECT_LE(m.time_s[1] - m.time_s[0], 1.0 / 3.0 / 64.0 * (1 + 1e-12));
}

TEST(Harmonic, RampStartAndPhase) {
  HarmonicSpec spec;
  spec.frequency_hz = 2.0;
  spec.acceleration_amplitude_mps2 = 4.0;
  spec.duration_s = 5.0;
  spec.ramp_s = 1.0;
  spec.start_s = 0.5;
  spec.phase_rad = 0.3;
  const GroundMotion m = make_harmonic(spec);
  EXPECT_EQ(accel_h_at(m, 0.25), 0.0);  // before the start
  EXPECT_TRUE(has_sample_at(m, 0.5));
  // t = 0.5 + 0.5: half way up the ramp.
  EXPECT_NEAR(accel_h_at(m, 1.0), -4.0 * 0.5 * std::sin(2.0 * kPi * 2.0 * 0.5 + 0.3), 1e-12);
  EXPECT_NEAR(accel_h_at(m, 3.0), -4.0 * std::sin(2.0 * kPi * 2.0 * 2.5 + 0.3), 1e-12);
  EXPECT_NEAR(m.accel_h_mps2.back(), 0.0, 1e-12);  // ramped down at the end
  EXPECT_DOUBLE_EQ(m.end_time(), 5.5);
}

TEST(Harmonic, InvalidInputsNameTheField) {
  HarmonicSpec ok;
  ok.frequency_hz = 2.0;
  ok.displacement_amplitude_m = 1e-3;
  ok.duration_s = 1.0;
  auto s = ok;
  s.acceleration_amplitude_mps2 = 1.0;
  EXPECT_NE(error_of([&] { make_harmonic(s); }).find("exactly one"), std::string::npos);
  s = ok;
  s.displacement_amplitude_m.reset();
  EXPECT_NE(error_of([&] { make_harmonic(s); }).find("exactly one"), std::string::npos);
  s = ok;
  s.frequency_hz = 0.0;
  EXPECT_NE(error_of([&] { make_harmonic(s); }).find("frequency_hz 0"), std::string::npos);
  s = ok;
  s.duration_s = -1.0;
  EXPECT_NE(error_of([&] { make_harmonic(s); }).find("duration_s -1"), std::string::npos);
  s = ok;
  s.ramp_s = 0.6;
  EXPECT_NE(error_of([&] { make_harmonic(s); }).find("ramp_s"), std::string::npos);
  s = ok;
  s.dt_s = -0.1;
  EXPECT_NE(error_of([&] { make_harmonic(s); }).find("dt_s"), std::string::npos);
  s = ok;
  s.dt_s = 1e-12;
  s.duration_s = 1e3;  // 1e15 samples: refused rather than allocated
  EXPECT_NE(error_of([&] { make_harmonic(s); }).find("samples"), std::string::npos);
}

PulseSpec pulse(PulseShape shape, double f, double t0 = 0.5) {
  PulseSpec p;
  p.shape = shape;
  p.amplitude_mps2 = 2.0;
  p.frequency_hz = f;
  p.start_s = t0;
  return p;
}

// Shape values at samples are the formula to rounding; 1e-12 absolute for A = 2.
TEST(Pulse, OneSineShapeAndExactBoundaries) {
  const GroundMotion m = make_pulse(pulse(PulseShape::OneSine, 2.0));
  validate(m);
  EXPECT_TRUE(has_sample_at(m, 0.5));
  EXPECT_TRUE(has_sample_at(m, 1.0));
  EXPECT_NEAR(accel_h_at(m, 0.5 + 0.125), 2.0, 1e-12);
  EXPECT_NEAR(accel_h_at(m, 0.5 + 0.375), -2.0, 1e-12);
  EXPECT_NEAR(accel_h_at(m, 0.75), 0.0, 1e-12);
  EXPECT_EQ(accel_h_at(m, 0.3), 0.0);
  EXPECT_EQ(accel_h_at(m, 1.2), 0.0);
  EXPECT_DOUBLE_EQ(m.end_time(), 3.0);  // default total: pulse end + 2 s
}

TEST(Pulse, OneCosineHalfSineRectangularRicker) {
  const GroundMotion cosine = make_pulse(pulse(PulseShape::OneCosine, 1.0));
  EXPECT_NEAR(accel_h_at(cosine, 0.5 + 0.5), -2.0, 1e-12);
  EXPECT_NEAR(accel_h_at(cosine, 0.5 + 0.25), 0.0, 1e-12);
  EXPECT_NEAR(accel_h_at(cosine, 0.5 + 1e-5), 2.0, 1e-3);  // just after the jump to A
  EXPECT_EQ(accel_h_at(cosine, 0.5 - 1e-5), 0.0);          // just before it
  EXPECT_NEAR(accel_h_at(cosine, 1.5 - 1e-5), 2.0, 1e-3);
  EXPECT_EQ(accel_h_at(cosine, 1.5 + 1e-5), 0.0);

  const GroundMotion half = make_pulse(pulse(PulseShape::HalfSine, 1.0));  // lasts 0.5 s
  EXPECT_NEAR(accel_h_at(half, 0.75), 2.0, 1e-12);
  EXPECT_TRUE(has_sample_at(half, 1.0));
  EXPECT_EQ(accel_h_at(half, 1.1), 0.0);

  PulseSpec rect = pulse(PulseShape::Rectangular, 1.0);
  rect.frequency_hz.reset();
  rect.duration_s = 0.3;
  const GroundMotion r = make_pulse(rect);
  EXPECT_NEAR(accel_h_at(r, 0.65), 2.0, 1e-12);
  EXPECT_EQ(accel_h_at(r, 0.49), 0.0);
  EXPECT_EQ(accel_h_at(r, 0.81), 0.0);
  // The jumps are symmetric ramps, so the area (velocity step) is A * duration exactly.
  EXPECT_NEAR(intensity_measures(r).pgv_mps, 2.0 * 0.3, 1e-12);

  const GroundMotion ricker = make_pulse(pulse(PulseShape::Ricker, 1.5, 0.0));
  const double t_peak = std::sqrt(6.0) / (kPi * 1.5);
  EXPECT_TRUE(has_sample_at(ricker, 0.0));
  EXPECT_NEAR(accel_h_at(ricker, t_peak), 2.0, 1e-12);  // centre sample
  // (1 - 2 x^2) e^{-x^2} at x = pi f t_peak = sqrt(6): -11 e^{-6} at the wavelet's ends.
  EXPECT_NEAR(ricker.accel_h_mps2.front(), 2.0 * -11.0 * std::exp(-6.0), 1e-12);
  // Zero crossings at x^2 = 1/2.
  EXPECT_NEAR(accel_h_at(ricker, t_peak + 1.0 / (std::sqrt(2.0) * kPi * 1.5)), 0.0, 2e-4);  // linear interp. error
}

TEST(Pulse, DurationIsAnAlternativeToFrequency) {
  PulseSpec p = pulse(PulseShape::OneSine, 1.0);
  p.frequency_hz.reset();
  p.duration_s = 0.8;  // f_p = 1.25 Hz
  p.total_s = 1.3;     // exactly the pulse end
  const GroundMotion m = make_pulse(p);
  EXPECT_NEAR(accel_h_at(m, 0.5 + 0.2), 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.end_time(), 1.3);
}

TEST(Pulse, InvalidInputsNameTheField) {
  PulseSpec p = pulse(PulseShape::OneSine, 1.0);
  p.duration_s = 1.0;
  EXPECT_NE(error_of([&] { make_pulse(p); }).find("exactly one"), std::string::npos);
  p = pulse(PulseShape::OneSine, -1.0);
  EXPECT_NE(error_of([&] { make_pulse(p); }).find("frequency_hz -1"), std::string::npos);
  p = pulse(PulseShape::OneSine, 1.0);
  p.total_s = 1.0;  // the pulse ends at 1.5 s
  EXPECT_NE(error_of([&] { make_pulse(p); }).find("total_s"), std::string::npos);
  p = pulse(PulseShape::OneSine, 1.0);
  p.amplitude_mps2 = std::nan("");
  EXPECT_NE(error_of([&] { make_pulse(p); }).find("amplitude_mps2"), std::string::npos);
  p = pulse(PulseShape::OneSine, 1.0);
  p.start_s = -1.0;
  EXPECT_NE(error_of([&] { make_pulse(p); }).find("start_s"), std::string::npos);
}

KanaiTajimiSpec kt(std::uint64_t seed) {
  KanaiTajimiSpec s;
  s.seed = seed;
  s.s0_m2_s3 = 0.01;
  return s;
}

TEST(KanaiTajimi, DeterministicPerSeedAndSeedsDiffer) {
  const GroundMotion a = make_kanai_tajimi(kt(1));
  const GroundMotion b = make_kanai_tajimi(kt(1));
  const GroundMotion c = make_kanai_tajimi(kt(2));
  validate(a);
  EXPECT_EQ(a, b);
  EXPECT_NE(a.accel_h_mps2, c.accel_h_mps2);
  EXPECT_EQ(a.size(), 4001u);  // 20 s at 0.005 s
  // The envelope starts at zero: (t/t1)^2 = 0 at t = 0.
  EXPECT_EQ(a.accel_h_mps2.front(), 0.0);
}

TEST(KanaiTajimi, TargetPgaRescalesExactly) {
  KanaiTajimiSpec s = kt(3);
  s.s0_m2_s3.reset();
  s.target_pga_mps2 = 2.5;
  EXPECT_NEAR(peak(make_kanai_tajimi(s)), 2.5, 1e-12);
  s.s0_m2_s3 = 1.0;
  EXPECT_NE(error_of([&] { make_kanai_tajimi(s); }).find("exactly one"), std::string::npos);
  s = kt(1);
  s.zeta_g = 0.0;
  EXPECT_NE(error_of([&] { make_kanai_tajimi(s); }).find("zeta_g 0"), std::string::npos);
  s = kt(1);
  s.plateau_end_s = 1.0;  // before rise_s = 2
  EXPECT_NE(error_of([&] { make_kanai_tajimi(s); }).find("plateau_end_s"), std::string::npos);
  s = kt(1);
  s.dt_s = 0.0;
  EXPECT_NE(error_of([&] { make_kanai_tajimi(s); }).find("dt_s 0"), std::string::npos);
}

// Stationary Kanai-Tajimi variance: sigma^2 = integral of S0 (w_g^4 + 4 z^2 w_g^2 w^2) /
// ((w_g^2 - w^2)^2 + 4 z^2 w_g^2 w^2) over all w = pi S0 w_g (1 + 4 z^2) / (2 z).
// Tolerance 8 %: the sample variance of 3 x 300 s (~5000 correlation times) scatters by
// ~2-3 %, and the held (zero-order) noise lacks the spectrum beyond Nyquist (~1 %).
TEST(KanaiTajimi, StationaryVarianceMatchesSpectrum) {
  double sum2 = 0.0;
  std::size_t count = 0;
  for (std::uint64_t seed : {11u, 12u, 13u}) {
    KanaiTajimiSpec s = kt(seed);
    s.enveloped = false;
    s.duration_s = 300.0;
    const GroundMotion m = make_kanai_tajimi(s);
    for (double a : m.accel_h_mps2) sum2 += a * a;
    count += m.size();
  }
  const double w = 15.6, z = 0.6, s0 = 0.01;
  const double expected = kPi * s0 * w * (1.0 + 4.0 * z * z) / (2.0 * z);
  EXPECT_NEAR(sum2 / static_cast<double>(count), expected, 0.08 * expected);
}

}  // namespace
}  // namespace plinth
