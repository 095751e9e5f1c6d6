// Two horizontal components (objects/motion_pair.hpp): projection, RotD100 of the PGA and of the
// spectrum against closed forms, directional energy (the "pair" motion and "depth" JSON: tests/cli/test_spec_pair.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "plinth/objects/motion_pair.hpp"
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

}  // namespace
}  // namespace plinth
