// Sliding: Newmark's (1965) rigid-plastic block closed forms and Coulomb stick-slip.
#include <gtest/gtest.h>

#include <cmath>

#include "scenes.hpp"

namespace plinth {
namespace {

using testing::kG;

// A squat block that cannot rock for these friction values (mu_s < b/h = 2).
const RigidBody kSquat = testing::block(0.4, 0.2, 3.0);

// Rectangular pulse of amplitude A and duration td, ending with a 1e-9 s ramp (a jump cannot
// be sampled); the ramp changes the displacement by O(A 1e-9 td), far below the tolerances.
GroundMotion rectangular_pulse(double A, double td, double total) {
  return GroundMotion{"rect", {0.0, td, td + 1e-9, total}, {A, A, 0.0, 0.0}, {}};
}

TEST(Newmark, RectangularPulseDisplacement) {
  for (double mu : {0.1, 0.3, 0.5}) {
    const double A = 0.9 * kG, td = 0.25;
    const SimulationResult r = simulate(kSquat, testing::surface(mu, mu), rectangular_pulse(A, td, 3.0));
    // d = (A - mu g) A td^2 / (2 mu g): acceleration phase plus deceleration by mu g to rest.
    const double d = (A - mu * kG) * A * td * td / (2 * mu * kG);
    // 1e-8: the 1e-9 s ramp adds A 1e-9 / 2 to the velocity, ~4e-9 of d after deceleration.
    EXPECT_NEAR(r.residual_slide, -d, 1e-8 * d) << "mu = " << mu;  // base pushed +x, block lags
    EXPECT_NEAR(r.max_abs_slide, d, 1e-8 * d);
    // It only ever moves left (x < 0): the left excursion is the slide, the right one zero.
    EXPECT_NEAR(r.max_slide_left, d, 1e-8 * d);
    EXPECT_EQ(r.max_slide_right, 0.0);
    const SimulationResult mirrored = simulate(kSquat, testing::surface(mu, mu), rectangular_pulse(-A, td, 3.0));
    EXPECT_NEAR(mirrored.max_slide_right, d, 1e-8 * d);
    EXPECT_EQ(mirrored.max_slide_left, 0.0);
    EXPECT_NEAR(r.slide_path, d, 1e-8 * d);
    EXPECT_NEAR(r.first_slip_time_s, 0.0, 0.0);
    EXPECT_NEAR(r.time_in_mode.slide, td * A / (mu * kG), 1e-8);
    EXPECT_EQ(r.first_mode, Mode::Slide);
    EXPECT_EQ(r.impacts, 0);
    EXPECT_EQ(r.max_abs_theta, 0.0);
    // Work in = friction dissipated once it is back at rest.
    EXPECT_NEAR(r.energy.input_j, r.energy.friction_j, 1e-9 * r.energy.input_j);
  }
}

TEST(Newmark, KineticFrictionGovernsOnceItSlips) {
  // mu_s decides whether it slips, mu_k how far: the same pulse with mu_k < mu_s slides by
  // Newmark's formula with mu_k; below mu_s g it does not slide at all.
  const double A = 0.5 * kG, td = 0.2, mu_s = 0.4, mu_k = 0.3;
  const SimulationResult r = simulate(kSquat, testing::surface(mu_s, mu_k), rectangular_pulse(A, td, 3.0));
  const double d = (A - mu_k * kG) * A * td * td / (2 * mu_k * kG);
  EXPECT_NEAR(r.max_abs_slide, d, 1e-8 * d);
  const SimulationResult none = simulate(kSquat, testing::surface(0.55, 0.3), rectangular_pulse(A, td, 3.0));
  EXPECT_EQ(none.max_abs_slide, 0.0);
  EXPECT_EQ(none.first_mode, Mode::Rest);
  EXPECT_TRUE(std::isnan(none.first_slip_time_s));
}

TEST(Newmark, HarmonicSlipOnsetAndFirstStick) {
  // a = A sin(w t): slip starts when A sin(w t_s) = mu_s g; then
  // x'(t) = -(A/w)(cos w t_s - cos w t) + mu_k g (t - t_s) until it reaches zero.
  const double A = 0.6 * kG, f = 2.0, w = 2 * M_PI * f, mu_s = 0.35, mu_k = 0.3;
  const GroundMotion m = testing::sampled([&](double t) { return A * std::sin(w * t); }, 1.0, 2e-5);
  SimulationOptions o;
  o.record_events = true;
  const SimulationResult r = simulate(kSquat, testing::surface(mu_s, mu_k), m, o);
  const double ts = std::asin(mu_s * kG / A) / w;
  auto v = [&](double t) { return -(A / w) * (std::cos(w * ts) - std::cos(w * t)) + mu_k * kG * (t - ts); };
  double lo = ts + 1e-3, hi = ts + 1.0 / f;  // v < 0 just after the onset, > 0 a period on
  ASSERT_LT(v(lo), 0.0);
  ASSERT_GT(v(hi), 0.0);
  for (int i = 0; i < 200; ++i) (v(0.5 * (lo + hi)) < 0 ? lo : hi) = 0.5 * (lo + hi);
  ASSERT_GE(r.events.size(), 2u);
  EXPECT_EQ(r.events[0].kind, EventKind::Slip);
  // Sampling the sine at 2e-5 s shifts the onset by ~A w^2 dt^2 / 8 / (A w cos) ~ 1e-9 s.
  EXPECT_NEAR(r.events[0].time_s, ts, 1e-7);
  // The relative velocity first returns to zero at `lo`: it sticks if the base acceleration
  // there is within mu_s g, else it slides back (a reversal).
  const bool holds = std::abs(A * std::sin(w * lo)) <= mu_s * kG;
  EXPECT_EQ(r.events[1].kind, holds ? EventKind::Stick : EventKind::Reverse);
  EXPECT_NEAR(r.events[1].time_s, lo, 1e-7);
}

TEST(Newmark, FrictionlessBodyKeepsItsPlaceWhileTheBaseMoves) {
  // mu = 0: it never rocks and its relative motion is exactly minus the base's.
  const double A = 2.0, f = 1.5;
  const GroundMotion m = testing::sampled([&](double t) { return A * std::sin(2 * M_PI * f * t); }, 2.0, 1e-3);
  SimulationOptions o;
  o.after_motion_s = 0.0;
  const SimulationResult r = simulate(testing::block(0.1, 0.5), testing::surface(0.0, 0.0), m, o);
  EXPECT_EQ(r.max_abs_theta, 0.0);
  // Exact double integral of the piecewise-linear samples (x'' = -a).
  double x = 0.0, v = 0.0;
  for (std::size_t k = 0; k + 1 < m.size(); ++k) {
    const double dt = m.time_s[k + 1] - m.time_s[k], a0 = m.accel_h_mps2[k], a1 = m.accel_h_mps2[k + 1];
    x += v * dt - (2 * a0 + a1) * dt * dt / 6;
    v -= 0.5 * (a0 + a1) * dt;
  }
  EXPECT_NEAR(r.residual_slide, x, 1e-12 * std::abs(x) * m.size());  // round-off over the samples
  EXPECT_EQ(r.energy.friction_j, 0.0);
  EXPECT_EQ(r.termination, Termination::EndOfMotion);
}

}  // namespace
}  // namespace plinth
