// Response spectra (objects/spectra.hpp) against closed forms of the linear oscillator.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "plinth/objects/spectra.hpp"

namespace plinth {
namespace {

// A step load a_g = A from t = 0 held for `hold` s: the damped oscillator's first peak is
// Sd = A / w^2 (1 + exp(-zeta pi / sqrt(1 - zeta^2))) at t = pi / w_d (Chopra, Dynamics of
// Structures, 4.3). Output points every <= T/200 bound the sampled-peak error by 1.3e-4.
TEST(Spectra, StepLoadPeakMatchesTheClosedForm) {
  for (double zeta : {0.0, 0.05, 0.2}) {
    for (double T : {0.1, 0.5, 2.0}) {
      const double A = 2.0, hold = 10 * T;
      const GroundMotion m{"step", {0.0, hold}, {A, A}, {}};
      const double w = 2 * std::numbers::pi / T;
      double expected = A * (1 + std::exp(-zeta * std::numbers::pi / std::sqrt(1 - zeta * zeta)));
      if (zeta == 0.0) expected = 2 * A;  // the release at the end of the step can reach at most 2A again
      EXPECT_NEAR(spectral_acceleration(m, T, zeta) / expected, 1.0, 1.5e-4) << "zeta " << zeta << " T " << T;
      EXPECT_NEAR(spectral_displacement(m, T, zeta) * w * w / expected, 1.0, 1.5e-4);
    }
  }
}

TEST(Spectra, ExactOverLinearPiecesWhateverTheSampling) {
  // The same ramp sampled coarsely and finely is the same piecewise-linear signal.
  const GroundMotion coarse{"ramp", {0.0, 1.0, 2.0}, {0.0, 3.0, 0.0}, {}};
  GroundMotion fine{"ramp", {}, {}, {}};
  for (int i = 0; i <= 200; ++i) {
    const double t = i * 0.01;
    fine.time_s.push_back(t);
    fine.accel_h_mps2.push_back(t <= 1.0 ? 3.0 * t : 3.0 * (2.0 - t));
  }
  fine.time_s.back() = 2.0;
  fine.accel_h_mps2.back() = 0.0;
  // The output points (where the peak is sampled) differ between the two, so they agree
  // within the sampled-peak bound 1.3e-4, not to rounding; a sampling-dependent integration
  // (e.g. treating samples as steps) would differ by percent here.
  for (double T : {0.05, 0.3, 1.0}) {
    EXPECT_NEAR(spectral_acceleration(coarse, T) / spectral_acceleration(fine, T), 1.0, 1.3e-4) << T;
  }
}

TEST(Spectra, RigidLimitAndSymmetry) {
  const GroundMotion m{"m", {0.0, 0.5, 1.0, 1.5}, {0.0, 1.5, -2.5, 0.0}, {}};
  EXPECT_DOUBLE_EQ(spectral_acceleration(m, 0.0), 2.5);  // T = 0 is the PGA
  // A very stiff oscillator follows the ground: Sa -> PGA (within (w dt)-small dynamic overshoot).
  EXPECT_NEAR(spectral_acceleration(m, 0.005, 0.05), 2.5, 0.02);
  GroundMotion flipped = m;
  for (double& a : flipped.accel_h_mps2) a = -a;
  EXPECT_DOUBLE_EQ(spectral_acceleration(m, 0.4), spectral_acceleration(flipped, 0.4));
  EXPECT_THROW(spectral_acceleration(m, -1.0), std::invalid_argument);
  EXPECT_THROW(spectral_acceleration(m, 0.5, 1.0), std::invalid_argument);
  EXPECT_EQ(response_spectrum(m, {0.0, 0.4}).size(), 2u);
}

}  // namespace
}  // namespace plinth
