// Floor motion (objects/floor.hpp): the sanity limits of the modal building filter (a rigid
// building and z/H = 0 give the ground; a harmonic at resonance reaches the closed-form steady
// state), the flexible support cascaded after it, and the code check beside it.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "plinth/objects/body.hpp"
#include "plinth/objects/design_spectrum.hpp"
#include "plinth/objects/floor.hpp"
#include "plinth/objects/generators.hpp"

namespace plinth {
namespace {

constexpr double kPi = std::numbers::pi;

double max_abs(const std::vector<double>& v) {
  double p = 0;
  for (double x : v) p = std::max(p, std::abs(x));
  return p;
}

GroundMotion harmonic(double f_hz, double amplitude, double duration, double dt) {
  HarmonicSpec h;
  h.frequency_hz = f_hz;
  h.acceleration_amplitude_mps2 = amplitude;
  h.duration_s = duration;
  h.dt_s = dt;
  return make_harmonic(h);
}

// Amplitude of the W-harmonic in the samples of the last `cycles` cycles, by least squares on
// sin and cos (exact for a pure steady state; the transient is below 1e-10 by then).
double harmonic_amplitude(const GroundMotion& m, double W, double from_s, double to_s) {
  double ss = 0, cc = 0, sc = 0, ys = 0, yc = 0;
  for (std::size_t k = 0; k < m.size(); ++k) {
    if (m.time_s[k] < from_s || m.time_s[k] > to_s) continue;
    const double s = std::sin(W * m.time_s[k]), c = std::cos(W * m.time_s[k]), y = m.accel_h_mps2[k];
    ss += s * s, cc += c * c, sc += s * c, ys += y * s, yc += y * c;
  }
  const double det = ss * cc - sc * sc;
  const double a = (ys * cc - yc * sc) / det, b = (yc * ss - ys * sc) / det;
  return std::hypot(a, b);
}

FloorSpec floor_of(double t1, double z_over_h, int modes = 1, double zeta = 0.05) {
  FloorSpec f;
  f.z_over_h = z_over_h;
  f.modes = shear_building_modes(t1, zeta, modes);
  return f;
}

TEST(Floor, UniformShearBuildingModes) {
  // Gamma_n phi_n(H) = 4 / ((2n - 1) pi) (-1)^(n+1); their sum over all modes is 1 at every z.
  EXPECT_NEAR(shear_building_participation(1, 1.0), 4 / kPi, 1e-15);
  EXPECT_NEAR(shear_building_participation(2, 1.0), -4 / (3 * kPi), 1e-15);
  double sum = 0;
  for (int n = 1; n <= 20000; ++n) sum += shear_building_participation(n, 0.7);
  EXPECT_NEAR(sum, 1.0, 1e-4);  // the series converges like 1/N
  const auto modes = shear_building_modes(0.9, 0.03, 3);
  ASSERT_EQ(modes.size(), 3u);
  EXPECT_DOUBLE_EQ(modes[2].period_s, 0.9 / 5);
}

TEST(Floor, GroundFloorReturnsTheGround) {
  const GroundMotion g = harmonic(2.0, 1.5, 4.0, 0.005);
  FloorSpec f = floor_of(0.6, 0.0, 3);
  f.tail_s = 0.0;
  const GroundMotion out = floor_motion(g, f);
  // The grid is refined to T_3/40 = 3 ms, exact for the piecewise-linear ground; at z = 0 every
  // phi_i vanishes, so the output is the ground itself to rounding.
  for (std::size_t k = 0; k < out.size(); ++k) ASSERT_NEAR(out.accel_h_mps2[k], accel_h_at(g, out.time_s[k]), 1e-12) << k;
  EXPECT_EQ(out.name, g.name + "@floor");
}

TEST(Floor, RigidBuildingReturnsTheGround) {
  const GroundMotion g = harmonic(2.0, 1.5, 2.0, 0.002);
  // As T -> 0 the modal relative acceleration vanishes like (w_g / w)^2 times the ground's; the
  // piecewise-linear kinks add a decaying ringing of order (slope jump) / w. Both shrink with T:
  // at T = 1 ms the floor differs from the ground by < 1 % of the peak, and 10x less stiff is worse.
  double previous = 0;
  for (double T : {0.01, 0.001}) {
    FloorSpec f = floor_of(T, 1.0);
    f.tail_s = 0.0;
    const GroundMotion out = floor_motion(g, f);
    double diff = 0;
    for (std::size_t k = 0; k < out.size(); ++k) diff = std::max(diff, std::abs(out.accel_h_mps2[k] - accel_h_at(g, out.time_s[k])));
    if (T == 0.001) {
      EXPECT_LT(diff, 0.01 * 1.5);
      EXPECT_LT(diff, previous / 3);
    }
    previous = diff;
  }
}

// The complex steady-state ratio of the floor's to the ground's harmonic: a_f = a_g (1 + sum_i
// Gamma_i phi_i (H_i - 1)), H_i = (1 + 2 i zeta r) / (1 - r^2 + 2 i zeta r) the oscillator's
// absolute-acceleration transfer, r = W / w_i. At resonance of mode 1 alone: |1 - i Gphi / (2 zeta)|.
double steady_state_ratio(const FloorSpec& f, double W) {
  std::complex<double> ratio = 1.0;
  for (std::size_t i = 0; i < f.modes.size(); ++i) {
    const double r = W * f.modes[i].period_s / (2 * kPi), z = f.modes[i].damping;
    const std::complex<double> H = std::complex<double>(1, 2 * z * r) / std::complex<double>(1 - r * r, 2 * z * r);
    ratio += shear_building_participation(static_cast<int>(i) + 1, f.z_over_h) * (H - 1.0);
  }
  return std::abs(ratio);
}

TEST(Floor, HarmonicAtResonanceReachesTheClosedFormSteadyState) {
  const double T1 = 0.5, A = 1.0, W = 2 * kPi / T1;
  // 60 s: the transient has decayed by exp(-zeta w t) = exp(-38); 400 samples a cycle make the
  // piecewise-linear sine's fundamental differ from the sine's by (W dt)^2 / 12 = 2e-5.
  const GroundMotion g = harmonic(1 / T1, A, 60.0, T1 / 400);
  for (int modes : {1, 3}) {
    for (double z : {1.0, 0.6}) {
      FloorSpec f = floor_of(T1, z, modes);
      f.tail_s = 0.0;
      const GroundMotion out = floor_motion(g, f);
      const double expected = steady_state_ratio(f, W);
      if (modes == 1 && z == 1.0) {
        EXPECT_NEAR(expected, std::hypot(1.0, 4 / kPi / (2 * 0.05)), 1e-12);  // 12.77
      }
      EXPECT_NEAR(harmonic_amplitude(out, W, 55.0, 59.0) / A / expected, 1.0, 1e-4) << modes << " modes, z " << z;
    }
  }
}

TEST(Floor, FlexibleSupportIsCascadedAfterTheFloor) {
  // On the ground floor the support alone filters the ground: at its resonance the steady state
  // is |H| = sqrt(1 + 1/(2 zeta)^2) (zeta = 0.1: 5.10).
  const double Ts = 0.25, W = 2 * kPi / Ts;
  const GroundMotion g = harmonic(1 / Ts, 1.0, 30.0, Ts / 400);
  FloorSpec f = floor_of(0.8, 0.0);
  f.support = FlexibleSupport{Ts, 0.1};
  f.tail_s = 0.0;
  const GroundMotion out = floor_motion(g, f);
  EXPECT_NEAR(harmonic_amplitude(out, W, 25.0, 29.0) / std::sqrt(1 + 1 / (0.2 * 0.2)), 1.0, 1e-4);
  // On an upper floor the two filters multiply in the steady state.
  f.z_over_h = 1.0;
  const GroundMotion up = floor_motion(g, f);
  const double r = W * 0.8 / (2 * kPi);
  const std::complex<double> Hb = std::complex<double>(1, 0.1 * r) / std::complex<double>(1 - r * r, 0.1 * r);
  const double building = std::abs(1.0 + 4 / kPi * (Hb - 1.0)), support = std::sqrt(1 + 1 / (0.2 * 0.2));
  EXPECT_NEAR(harmonic_amplitude(up, W, 25.0, 29.0) / (building * support), 1.0, 1e-4);
}

TEST(Floor, TailKeepsTheFreeVibrationAndTheCodeCheckStandsBeside) {
  const GroundMotion g = harmonic(1.0, 2.0, 5.0, 0.005);
  FloorSpec f = floor_of(1.0, 0.5);
  const GroundMotion out = floor_motion(g, f);
  // Default tail: until exp(-zeta w t) = 1 %, ln(100) / (0.05 * 2 pi) = 14.7 s.
  EXPECT_NEAR(out.end_time() - g.end_time(), std::log(100.0) / (0.05 * 2 * kPi), 0.006);
  EXPECT_GT(max_abs(out.accel_h_mps2), max_abs(g.accel_h_mps2));
  const FloorCheck c = floor_check(g, out, f);
  EXPECT_DOUBLE_EQ(c.ground_pga_mps2, max_abs(g.accel_h_mps2));
  EXPECT_DOUBLE_EQ(c.floor_pfa_mps2, max_abs(out.accel_h_mps2));
  EXPECT_DOUBLE_EQ(c.asce7_16_factor, 2.0);
  EXPECT_DOUBLE_EQ(c.asce7_22_factor, asce7_22_height_factor(0.5, 1.0));
  EXPECT_DOUBLE_EQ(c.ec8_factor, 3 * 1.5 / 2 - 0.5);
  EXPECT_DOUBLE_EQ(c.ec8_demand_ratio, c.ec8_factor * c.ground_pga_mps2 / kStandardGravity);
  EXPECT_DOUBLE_EQ(c.demand_ratio, c.floor_pfa_mps2 / kStandardGravity);
}

TEST(Floor, RejectsUnphysicalFloors) {
  const GroundMotion g = harmonic(1.0, 2.0, 2.0, 0.005);
  EXPECT_THROW(floor_motion(g, floor_of(0.5, 1.2)), std::invalid_argument);
  EXPECT_THROW(floor_motion(g, floor_of(-0.5, 0.5)), std::invalid_argument);
  FloorSpec none;
  none.z_over_h = 0.5;
  EXPECT_THROW(floor_motion(g, none), std::invalid_argument);
  FloorSpec bad_support = floor_of(0.5, 0.5);
  bad_support.support = FlexibleSupport{0.0, 0.05};
  EXPECT_THROW(floor_motion(g, bad_support), std::invalid_argument);
}

}  // namespace
}  // namespace plinth
