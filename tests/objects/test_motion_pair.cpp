// Two horizontal components (objects/motion_pair.hpp): projection, RotD100 of the PGA, the PGV and
// the spectrum against closed forms, directional energy (the "pair" motion and "depth" JSON: tests/cli/test_spec_pair.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "plinth/objects/intensity.hpp"
#include "plinth/objects/motion_pair.hpp"
#include "plinth/objects/motion_readers.hpp"
#include "plinth/objects/spectra.hpp"
#include "test_support.hpp"

namespace plinth {
namespace {

constexpr double kPiD = std::numbers::pi;

// a_1 = A sin(w t + phase_1), a_2 = B sin(w t + phase_2) at n samples per period over `periods`.
GroundMotion sine_pair(double A, double B, double phase2, double f_hz = 2.0, int n = 200, int periods = 10) {
  GroundMotion m;
  m.name = "pair";
  const double w = 2 * kPiD * f_hz, dt = 1.0 / (f_hz * n);
  for (int k = 0; k <= n * periods; ++k) {
    const double t = k * dt;
    m.time_s.push_back(t);
    m.accel_h_mps2.push_back(A * std::sin(w * t));
    m.accel_h2_mps2.push_back(B * std::sin(w * t + phase2));
  }
  validate(m);
  return m;
}

TEST(MotionPair, ProjectionAtZeroAndNinetyDegreesGivesTheComponents) {
  const GroundMotion m = sine_pair(2.0, 1.0, 0.3);
  const GroundMotion x = project(m, 0.0), y = project(m, kPiD / 2);
  EXPECT_FALSE(x.is_pair());
  for (std::size_t k = 0; k < m.size(); ++k) {
    EXPECT_EQ(x.accel_h_mps2[k], m.accel_h_mps2[k]);
    // cos(pi/2) is 6e-17, not 0: the first component leaks in at that level only.
    EXPECT_NEAR(y.accel_h_mps2[k], m.accel_h2_mps2[k], 1e-15);
  }
  // A one-component motion projects as a pair with a zero second component.
  GroundMotion one = x;
  EXPECT_NEAR(project(one, kPiD / 3).accel_h_mps2[50], 0.5 * one.accel_h_mps2[50], 1e-15);
}

// Equal-amplitude sines in quadrature trace a circle: every direction sees amplitude A, and
// RotD100 = A (the samples lie on the circle, so only rounding separates them).
TEST(MotionPair, QuadratureSinesHaveRotD100EqualToTheAmplitude) {
  const double A = 3.0;
  const GroundMotion m = sine_pair(A, A, kPiD / 2);
  EXPECT_NEAR(rotd100_pga(m), A, 1e-12 * A);
  EXPECT_NEAR(rotd100_demand_ratio(m), A / kStandardGravity, 1e-12);
  // Any one direction's sampled peak is below A by at most 1 - cos(pi / n) (n = 200 samples per period).
  for (double psi_deg : {0.0, 17.0, 45.0, 133.0}) {
    double peak = 0.0;
    for (double a : project(m, psi_deg * kPiD / 180).accel_h_mps2) peak = std::max(peak, std::abs(a));
    EXPECT_LE(peak, A * (1 + 1e-12));
    EXPECT_GE(peak, A * std::cos(kPiD / 200));
  }
}

// In phase, the pair is linearly polarised along atan(B / A): RotD100 is the vector norm.
TEST(MotionPair, LinearlyPolarisedPairHasRotD100EqualToTheVectorNorm) {
  const double A = 3.0, B = 4.0;
  const GroundMotion m = sine_pair(A, B, 0.0);
  double peak_x = 0.0;
  for (double a : m.accel_h_mps2) peak_x = std::max(peak_x, std::abs(a));
  // The sampled peak of sin is 1 here (n = 200 puts a sample at the crest): the norm is 5 peak_x / 3.
  EXPECT_NEAR(rotd100_pga(m), std::hypot(A, B) * peak_x / A, 1e-12);
  // The projection onto the polarisation direction carries the whole norm.
  const GroundMotion along = project(m, std::atan2(B, A));
  double peak = 0.0;
  for (double a : along.accel_h_mps2) peak = std::max(peak, std::abs(a));
  EXPECT_NEAR(peak, rotd100_pga(m), 1e-12);
}

// Spectrum: a polarised pair's RotD100 is the spectrum of the signal along the polarisation
// (the oscillator is linear), and RotD100 does not change when the pair is rotated. Both against
// spectral_acceleration's exact peak; the RotD100 peak is taken at samples <= T/100 apart, a
// relative error of at most (w dt)^2 / 2 = 2e-3.
TEST(MotionPair, RotD100SpectrumOfAPolarisedPairIsTheSpectrumAlongIt) {
  const double beta = 0.7;
  GroundMotion base = sine_pair(1.0, 0.0, 0.0, 1.3, 37, 8);  // 37 samples per period: not aligned with T
  base.accel_h2_mps2.clear();
  GroundMotion pol = base;
  pol.accel_h2_mps2.resize(base.size());
  for (std::size_t k = 0; k < base.size(); ++k) {
    pol.accel_h_mps2[k] = std::cos(beta) * base.accel_h_mps2[k];
    pol.accel_h2_mps2[k] = std::sin(beta) * base.accel_h_mps2[k];
  }
  const std::vector<double> periods{0.1, 0.5, 0.77, 2.0};
  const std::vector<double> rot = rotd100_spectrum(pol, periods);
  const std::vector<double> one = rotd100_spectrum(base, periods);
  for (std::size_t i = 0; i < periods.size(); ++i) {
    const double exact = spectral_acceleration(base, periods[i]);
    EXPECT_NEAR(rot[i] / exact, 1.0, 2e-3) << "T " << periods[i];
    EXPECT_NEAR(one[i] / exact, 1.0, 2e-3) << "T " << periods[i];
    EXPECT_LE(rot[i], exact * (1 + 1e-9));  // sampled peaks never exceed the exact one
  }
  // Rotating the pair rotates both responses: the norm, hence RotD100, is unchanged (rounding only).
  const GroundMotion q = sine_pair(1.0, 0.4, 1.1, 1.3, 37, 8);
  GroundMotion turned = q;
  const double c = std::cos(0.9), s = std::sin(0.9);
  for (std::size_t k = 0; k < q.size(); ++k) {
    turned.accel_h_mps2[k] = c * q.accel_h_mps2[k] - s * q.accel_h2_mps2[k];
    turned.accel_h2_mps2[k] = s * q.accel_h_mps2[k] + c * q.accel_h2_mps2[k];
  }
  const std::vector<double> a = rotd100_spectrum(q, periods), b = rotd100_spectrum(turned, periods);
  for (std::size_t i = 0; i < periods.size(); ++i) EXPECT_NEAR(a[i] / b[i], 1.0, 1e-10);
}

// A constant a_1 = A over L seconds: the energy along psi is A^2 cos^2(psi) L exactly.
TEST(MotionPair, DirectionalEnergyOfAConstantPair) {
  const GroundMotion m{"c", {0.0, 2.0}, {3.0, 3.0}, {}, {0.0, 0.0}};
  for (double psi : {0.0, 0.4, 1.2}) EXPECT_NEAR(directional_energy(m, psi), 9 * std::pow(std::cos(psi), 2) * 2, 1e-12);
}

// The pair turned by psi_rad: (a_1, a_2) rotated as a vector at every sample.
GroundMotion turned_by(const GroundMotion& m, double psi_rad) {
  GroundMotion out = m;
  const double c = std::cos(psi_rad), s = std::sin(psi_rad);
  for (std::size_t k = 0; k < m.size(); ++k) {
    out.accel_h_mps2[k] = c * m.accel_h_mps2[k] - s * m.accel_h2_mps2[k];
    out.accel_h2_mps2[k] = s * m.accel_h_mps2[k] + c * m.accel_h2_mps2[k];
  }
  return out;
}

// a_1 = A sin(w t + phi), a_2 = A cos(w t + phi) from rest: v = (A / w) (cos phi - cos(w t + phi),
// sin(w t + phi) - sin phi), whose norm (A / w) sqrt(2 - 2 cos w t) peaks at 2 A / w at w t = pi,
// half a period, pointing along -phi. Each component alone peaks lower, at (1 + cos phi) A / w and
// (1 + sin phi) A / w. The piecewise-linear samples differ from the sines by at most
// A w^2 dt^2 / 8, so over one period T the velocity by at most T A w^2 dt^2 / 8: relative to
// 2 A / w that is pi (w dt)^2 / 8 = 3.9e-6 at 2000 samples per period.
TEST(MotionPair, QuadratureSinesHaveRotD100PgvOfTwiceTheAmplitudeOverOmega) {
  const double A = 1.5, f = 2.0, w = 2 * kPiD * f, phi = kPiD / 5;
  const int n = 2000;
  GroundMotion m;
  m.name = "quadrature";
  for (int k = 0; k <= n; ++k) {
    const double t = k / (f * n);
    m.time_s.push_back(t);
    m.accel_h_mps2.push_back(A * std::sin(w * t + phi));
    m.accel_h2_mps2.push_back(A * std::cos(w * t + phi));
  }
  const double tol = 3.9e-6;
  EXPECT_NEAR(rotd100_pgv(m), 2 * A / w, tol * 2 * A / w);
  EXPECT_NEAR(intensity_measures(project(m, 0.0)).pgv_mps, (1 + std::cos(phi)) * A / w, tol * 2 * A / w);
  EXPECT_NEAR(intensity_measures(second_component(m)).pgv_mps, (1 + std::sin(phi)) * A / w, tol * 2 * A / w);
}

// With the second component zero the vector's peak is the first component's PGV, to the bit (the
// same closed form on every interval); a one-component motion is such a pair.
TEST(MotionPair, RotD100PgvWithAZeroSecondComponentIsTheComponentsPgv) {
  GroundMotion m = sine_pair(2.0, 0.0, 0.0, 1.7, 23, 5);  // a coarse grid: peaks between samples
  for (double& a : m.accel_h2_mps2) a = 0.0;
  GroundMotion one = m;
  one.accel_h2_mps2.clear();
  EXPECT_EQ(rotd100_pgv(m), intensity_measures(one).pgv_mps);
  EXPECT_EQ(rotd100_pgv(one), intensity_measures(one).pgv_mps);
}

// Turning the pair turns the velocity vector without changing its norm: 1e-12 relative bounds
// the rounding of the turned samples and of the root location (|v| is stationary there).
TEST(MotionPair, RotD100PgvIsTheSameForThePairTurnedByAnyAngle) {
  const GroundMotion q = sine_pair(1.0, 0.4, 1.1, 1.3, 37, 8);
  const double pgv = rotd100_pgv(q);
  for (double psi : {0.3, 0.9, 2.0, -1.2}) EXPECT_NEAR(rotd100_pgv(turned_by(q, psi)), pgv, 1e-12 * pgv) << psi;
}

// A real pair (Loma Prieta, Gilroy - Gavilan College, 67 and 337 degrees, 5 ms samples) against a
// brute force: on every interval |v| at 400 points (the quadratic v evaluated directly, from the
// same trapezoid velocities at the samples). The brute force can only fall short of the peak, by
// at most max|d2|v|/dt2| (dt/400)^2 / 8; with d2|v|/dt2 <= |da/dt| + |a|^2/|v| (jerk below 1e3
// m/s^3, |a|^2/|v| below 1e3 s^-1 near a peak of 0.3 m/s) that is below 2e-8 m/s, so 1e-7
// relative. The samples alone fall short by more (asserted), so the interior roots are needed.
TEST(MotionPair, RotD100PgvOfARealPairMatchesAFineBruteForce) {
  const auto dir = testing::records_dir();
  if (!dir) GTEST_SKIP() << "no records folder";
  const GroundMotion m = make_motion_pair(read_peer_at2(*dir / "at2/RSN763_LOMAP_GIL067.AT2"),
                                          read_peer_at2(*dir / "at2/RSN763_LOMAP_GIL337.AT2"));
  const int sub = 400;
  double v1 = 0, v2 = 0, brute = 0, at_samples = 0;
  for (std::size_t k = 0; k + 1 < m.size(); ++k) {
    const double h = m.time_s[k + 1] - m.time_s[k];
    const double a1 = m.accel_h_mps2[k], a2 = m.accel_h2_mps2[k];
    const double s1 = (m.accel_h_mps2[k + 1] - a1) / h, s2 = (m.accel_h2_mps2[k + 1] - a2) / h;
    for (int i = 1; i < sub; ++i) {
      const double tau = h * i / sub;
      brute = std::max(brute, std::hypot(v1 + tau * (a1 + tau * s1 / 2), v2 + tau * (a2 + tau * s2 / 2)));
    }
    v1 += h * (a1 + m.accel_h_mps2[k + 1]) / 2;
    v2 += h * (a2 + m.accel_h2_mps2[k + 1]) / 2;
    at_samples = std::max(at_samples, std::hypot(v1, v2));
  }
  brute = std::max(brute, at_samples);
  const double pgv = rotd100_pgv(m);
  EXPECT_GE(pgv, brute * (1 - 1e-15));
  EXPECT_NEAR(pgv, brute, 1e-7 * pgv);
  EXPECT_GT(pgv - at_samples, 1e-6 * pgv);
  // Above either component's PGV and above the peak along any one direction of a 1-degree grid.
  EXPECT_GT(pgv, intensity_measures(project(m, 0.0)).pgv_mps);
  EXPECT_GT(pgv, intensity_measures(second_component(m)).pgv_mps);
  for (int deg = 0; deg < 180; ++deg) EXPECT_LE(intensity_measures(project(m, deg * kPiD / 180)).pgv_mps, pgv * (1 + 1e-12));
  // And the same for the pair turned by 37 degrees (1e-12: rounding of the turned samples).
  EXPECT_NEAR(rotd100_pgv(turned_by(m, 37 * kPiD / 180)), pgv, 1e-12 * pgv);
}

}  // namespace
}  // namespace plinth
