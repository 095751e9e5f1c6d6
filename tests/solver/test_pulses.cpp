// Overturning under acceleration pulses: closed forms of the linearised rocking equation
// (Housner 1963; Zhang & Makris 2001), found by bisection on the pulse amplitude.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "closed_forms.hpp"
#include "scenes.hpp"

namespace plinth {
namespace {

using testing::kG;

// Smallest amplitude in [lo, hi] for which pred holds (pred monotone there), to rel 1e-6.
double bisect_amplitude(double lo, double hi, const std::function<bool(double)>& pred) {
  EXPECT_FALSE(pred(lo));
  EXPECT_TRUE(pred(hi));
  while (hi - lo > 1e-6 * hi) (pred(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

SimulationOptions linearised() {
  SimulationOptions o;
  o.rocking = RockingModel::Linearized;
  o.rtol = 1e-11;
  o.atol = 1e-13;
  o.after_motion_s = 20.0;
  return o;
}

TEST(Pulses, HousnerRectangularPulseOverturningAmplitude) {
  // Linearised: during the pulse phi = alpha (beta - 1)(cosh p t - 1), beta = A / (g alpha);
  // it overturns iff phi' + p (phi - alpha) >= 0 at the end: beta_min = 1 / (1 - exp(-p td)).
  const RigidBody body = testing::block(0.1, 1.0);
  const double alpha = corner_alpha(body, Corner::Right), p = frequency_parameter(body, Corner::Right);
  const Surface s = testing::surface(2.0, 2.0, 0.9);
  for (double ptd : {0.5, 1.0, 2.0}) {
    const double td = ptd / p;
    auto overturns = [&](double A) {
      const GroundMotion m{"rect", {0.0, td, td + 1e-9, td + 1.0}, {A, A, 0.0, 0.0}, {}};
      return simulate(body, s, m, linearised()).overturned;
    };
    const double beta_min = 1.0 / (1.0 - std::exp(-ptd));
    const double A = bisect_amplitude(0.5 * beta_min * kG * alpha, 2 * beta_min * kG * alpha, overturns);
    // The 1e-9 s ramp and bisection to 1e-6 bound the difference; 1e-5 relative leaves margin.
    EXPECT_NEAR(A / (kG * alpha), beta_min, 1e-5 * beta_min) << "p td = " << ptd;
  }
}

TEST(Pulses, OneSinePulseOverturningWithoutImpactMatchesClosedForm) {
  const RigidBody body = testing::block(0.1, 1.0);
  const double alpha = corner_alpha(body, Corner::Right), p = frequency_parameter(body, Corner::Right);
  const Surface s = testing::surface(2.0, 2.0, 0.9);
  for (double ratio : {2.0, 4.0, 8.0}) {  // omega_p / p
    const double w = ratio * p, T = 2 * M_PI / w;
    auto overturns_without_impact = [&](double A) {
      const GroundMotion m = testing::sampled([&](double t) { return t <= T ? A * std::sin(w * t) : 0.0; },
                                              T + 0.5, T / 4000);
      SimulationOptions o = linearised();
      const SimulationResult r = simulate(body, s, m, o);
      return r.overturned && r.impacts == 0;
    };
    const double exact = testing::one_sine_no_impact_threshold(alpha, p, w);
    const double A = bisect_amplitude(0.8 * exact, 1.25 * exact, overturns_without_impact);
    // The pulse is sampled at T/4000; its piecewise-linear interpolation lowers the sine by
    // ~(w dt)^2 / 8 ~ 3e-7 relative; the bar set is 1 %, this holds to 1e-4.
    EXPECT_NEAR(A, exact, 1e-4 * exact) << "omega_p/p = " << ratio;
  }
}

TEST(Pulses, HalfSinePulseOverturningMatchesClosedForm) {
  // Housner's half-sine pulse: the same linearised solution, the pulse ending at pi / w; the
  // block overturns after the pulse (in free rocking) rather than during it.
  const RigidBody body = testing::block(0.1, 1.0);
  const double alpha = corner_alpha(body, Corner::Right), p = frequency_parameter(body, Corner::Right);
  const Surface s = testing::surface(2.0, 2.0, 0.9);
  for (double ratio : {1.0, 3.0, 6.0}) {
    const double w = ratio * p, T = M_PI / w;
    auto overturns_without_impact = [&](double A) {
      const GroundMotion m = testing::sampled([&](double t) { return t <= T ? A * std::sin(w * t) : 0.0; },
                                              T + 3.0, T / 4000);
      const SimulationResult r = simulate(body, s, m, linearised());
      return r.overturned && r.impacts == 0;
    };
    const double exact = testing::one_sine_no_impact_threshold(alpha, p, w, 0.5);
    const double A = bisect_amplitude(0.8 * exact, 1.25 * exact, overturns_without_impact);
    EXPECT_NEAR(A, exact, 1e-4 * exact) << "omega_p/p = " << ratio;  // as for the one-sine pulse
  }
}

TEST(Pulses, LinearisedAndNonlinearThresholdsAgreeForASlenderBlock) {
  // alpha = 0.1: the small-angle model overturns at nearly the same amplitude (a standalone
  // RK4 integration of both rocking equations gives 5.121 vs 5.151 m/s^2, 0.6 %).
  const RigidBody body = testing::block(0.1, 1.0);
  const double p = frequency_parameter(body, Corner::Right);
  const double w = 4 * p, T = 2 * M_PI / w;
  const Surface s = testing::surface(2.0, 2.0, 0.9);
  const double exact_linear = testing::one_sine_no_impact_threshold(corner_alpha(body, Corner::Right), p, w);
  auto threshold = [&](RockingModel model) {
    SimulationOptions o = linearised();
    o.rocking = model;
    // Bracket near the linear value: far above it a falling block may slip or fly at large
    // angles (real contact physics, absent from the pure rocking equations compared here).
    return bisect_amplitude(0.95 * exact_linear, 1.1 * exact_linear, [&](double A) {
      const GroundMotion m = testing::sampled([&](double t) { return t <= T ? A * std::sin(w * t) : 0.0; },
                                              T + 0.5, T / 2000);
      const SimulationResult r = simulate(body, s, m, o);
      return r.overturned && r.impacts == 0;
    });
  };
  const double lin = threshold(RockingModel::Linearized), nonlin = threshold(RockingModel::Nonlinear);
  EXPECT_NEAR(nonlin / lin, 5.1509 / 5.1206, 2e-3);
}

}  // namespace
}  // namespace plinth
