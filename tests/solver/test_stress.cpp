// Stress tests: the extremes of every input, each with the result it must give.
// Restitution 0 and 1, aspect ratios from alpha = 0.01 to 1.5 rad, sizes from 1 cm to 50 m,
// PGA from 0 to 5 g, sample steps from 1e-4 to 0.05 s, friction from 0 to 2 and exactly at the
// rocking threshold b/h, a record of 1e6 samples, and degenerate inputs that must be refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "plinth/objects/criteria.hpp"
#include "random_scenes.hpp"
#include "closed_forms.hpp"
#include "scenes.hpp"

namespace plinth {
namespace {

using testing::block;
using testing::kG;
using testing::still;

bool clean(const SimulationResult& r) {
  return r.termination == Termination::EndOfMotion || r.termination == Termination::Overturned;
}

// Every summary number finite (overturn_time_s and the first-event times may be NaN: "never").
bool finite_summary(const SimulationResult& r) {
  const ModeTimes& m = r.time_in_mode;
  const EnergyReport& e = r.energy;
  for (double v : {r.max_abs_theta, r.max_theta_over_alpha, r.max_abs_slide, r.residual_slide, r.slide_path, m.rest,
                   m.slide, m.rock, m.slide_rock, m.flight, r.peak_abs_acceleration_mps2, e.input_j, e.friction_j,
                   e.impact_j, e.final_j, e.initial_j, e.balance_error_j, r.end_time_s, r.final_state.x,
                   r.final_state.theta})
    if (!std::isfinite(v)) return false;
  return true;
}

using testing::quarter_time;

// --- restitution 0 and 1 -------------------------------------------------------------------

TEST(StressRestitution, ZeroStopsTheBodyAtItsFirstImpact) {
  // e = 0: the impact takes all the rotation, the block lands flat and stays at rest. That
  // stops the CG's horizontal velocity too, an impulse of |P_x| / P_y = h / b = 3: it needs
  // mu_s >= 3 (3.5 here; with less the block slides on: RockingImpact.* in test_impacts.cpp).
  const RigidBody body = block(0.1, 0.3, 7.0);
  const double alpha = corner_alpha(body, Corner::Right), p = frequency_parameter(body, Corner::Right);
  SimulationOptions o;
  o.initial.theta = 0.6 * alpha;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  const SimulationResult r = simulate(body, {3.5, 3.5, 0.0}, still(2.0), o);
  ASSERT_EQ(r.termination, Termination::EndOfMotion) << r.message;
  EXPECT_EQ(r.impacts, 1);
  EXPECT_EQ(r.final_mode, Mode::Rest);
  EXPECT_EQ(r.final_state.theta, 0.0);
  // It rocks for one quarter cycle; rtol 1e-10 and event_tol 1e-10 s locate it to ~1e-9 s.
  EXPECT_NEAR(r.time_in_mode.rock, quarter_time(alpha, p, 0.6 * alpha), 1e-8);
  // All the initial potential energy is dissipated by that impact.
  EXPECT_NEAR(r.energy.impact_j, r.energy.initial_j, 1e-8 * r.energy.initial_j);
  EXPECT_NEAR(r.energy.final_j, 0.0, 1e-12 * r.energy.initial_j);
}

TEST(StressRestitution, OneConservesTheEnergyOfFreeRocking) {
  // e = 1 on a uniform block: the impact keeps |theta'| and the kinetic energy (both corners have
  // the same I_O), so free rocking goes on at the initial amplitude, with half-cycles of
  // 2 t_q(theta0); it never comes to rest.
  const RigidBody body = block(0.1, 0.3, 7.0);
  const double alpha = corner_alpha(body, Corner::Right), p = frequency_parameter(body, Corner::Right);
  const double theta0 = 0.5 * alpha, duration = 5.0;
  SimulationOptions o;
  o.initial.theta = theta0;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  o.after_motion_s = 0.0;
  const SimulationResult r = simulate(body, {0.8, 0.8, 1.0}, still(duration), o);
  ASSERT_EQ(r.termination, Termination::EndOfMotion) << r.message;
  const double E0 = r.energy.initial_j;
  EXPECT_NEAR(r.energy.impact_j, 0.0, 1e-12 * E0);
  // 9 impacts and ~800 steps at rtol 1e-10 (1e-9 of E0 measured): the energy drifts by less
  // than 1e-8 of E0, and the amplitude, which follows from the energy, by as little.
  EXPECT_NEAR(r.energy.final_j, E0, 1e-8 * E0);
  EXPECT_NEAR(r.max_abs_theta, theta0, 1e-8 * theta0);
  const double tq = quarter_time(alpha, p, theta0);
  EXPECT_EQ(r.impacts, 1 + static_cast<int>(std::floor((duration - tq) / (2 * tq))));
  EXPECT_EQ(r.time_in_mode.rest, 0.0);
}

// --- aspect ratio ---------------------------------------------------------------------------

TEST(StressAspectRatio, ThresholdsFromSlenderToSquat) {
  // A block at rest under a uniform push a stays at rest while a < g min(tan alpha, mu_s); just
  // above, it rocks (tan alpha < mu_s, below the slide-rock boundary) or slides (tan alpha > mu_s).
  // mu = 2 puts the switch between alpha = 1.1 and 1.2.
  const double mu = 2.0, R = 0.5;
  for (double alpha : {0.01, 0.03, 0.1, 0.3, 0.6, 0.9, 1.2, 1.4, 1.5}) {
    const RigidBody body = block(R * std::sin(alpha), R * std::cos(alpha));
    const double gamma = std::tan(alpha);
    const double threshold = std::min(gamma, mu) * kG;
    SimulationOptions o;
    o.stop_at_first_uplift = true;
    for (double sign : {-1.0, 1.0}) {
      const SimulationResult below = simulate(body, {mu, mu, std::nullopt}, testing::constant(sign * 0.99 * threshold, 0.5), o);
      EXPECT_EQ(below.first_mode, Mode::Rest) << "alpha " << alpha;
      EXPECT_EQ(below.max_abs_theta, 0.0);
      EXPECT_EQ(below.max_abs_slide, 0.0);
      const SimulationResult above = simulate(body, {mu, mu, std::nullopt}, testing::constant(sign * 1.01 * threshold, 0.5), o);
      EXPECT_TRUE(clean(above) || above.termination == Termination::FirstUplift) << above.message;
      const Mode expected = gamma > mu ? Mode::Slide
                                       : (1.01 * gamma <= shenton_slide_rock_boundary(gamma, mu) ? Mode::Rock : Mode::SlideRock);
      EXPECT_EQ(above.first_mode, expected) << "alpha " << alpha << " sign " << sign;
      EXPECT_TRUE(finite_summary(above)) << "alpha " << alpha;
    }
  }
}

TEST(StressAspectRatio, ExtremeBlocksUnderStrongShaking) {
  // Kanai-Tajimi noise of 1 g PGA, mu_s 0.5: the slenderest block (uplift at 0.01 g) overturns;
  // the squattest (uplift at tan 1.5 = 14 g) never lifts, it only slides; all results are finite.
  const GroundMotion m = testing::kanai_tajimi_motion(15.6, 0.6, 1.0 * kG, 10.0, 0.005, 7);
  for (double alpha : {0.01, 0.1, 0.5, 1.0, 1.5}) {
    const RigidBody body = block(0.5 * std::sin(alpha), 0.5 * std::cos(alpha), 20.0);
    const SimulationResult r = simulate(body, {0.5, 0.44, std::nullopt}, m);
    EXPECT_TRUE(clean(r)) << "alpha " << alpha << ": " << r.message;
    EXPECT_TRUE(finite_summary(r)) << "alpha " << alpha;
    EXPECT_LE(std::abs(r.energy.balance_error_j), testing::energy_tolerance(body, m, r, 1e-8)) << "alpha " << alpha;
    if (alpha == 0.01) {
      EXPECT_TRUE(r.overturned);
    }
    if (alpha == 1.5) {
      EXPECT_EQ(r.max_abs_theta, 0.0);
      EXPECT_GT(r.max_abs_slide, 0.0);
    }
  }
}

TEST(StressAspectRatio, SquatBlockUnderFiveGSlidesFlat) {
  // alpha = 1.5 (b/h = 14.1), mu = 2, 5 g harmonic at 2 Hz (with and without 0.5 g vertical):
  // slip starts at mu g = 2 g, uplift would need 14 g, and while sliding the friction moment
  // mu_k N h stays below the restoring N b (mu_k < b/h), so it slides flat.
  const RigidBody body = block(0.5 * std::sin(1.5), 0.5 * std::cos(1.5), 50.0);
  GroundMotion m = testing::harmonic_motion(2.0, 5.0 * kG, 3.0, 0.0, 0.0);
  for (bool vertical : {false, true}) {
    if (vertical) m = testing::with_vertical(m, testing::harmonic_motion(3.0, 0.5 * kG, 3.0, 0.0, 0.0));
    const SimulationResult r = simulate(body, {2.0, 1.9, std::nullopt}, m);
    ASSERT_EQ(r.termination, Termination::EndOfMotion) << r.message;
    EXPECT_EQ(r.first_mode, Mode::Slide);
    EXPECT_EQ(r.max_abs_theta, 0.0);
    EXPECT_EQ(r.impacts, 0);
    EXPECT_GT(r.max_abs_slide, 0.01);
    EXPECT_TRUE(finite_summary(r));
    EXPECT_LE(std::abs(r.energy.balance_error_j), testing::energy_tolerance(body, m, r, 1e-8));
  }
}

// --- size -------------------------------------------------------------------------------------

TEST(StressSize, SimilarityFromOneCentimetreToFiftyMetres) {
  // Rocking of a block depends only on alpha, a/g and the time scaled by p = sqrt(3 g / 4R)
  // (Housner 1963; Makris & Konstantinidis 2003), and slides scale with R. A one-sine pulse of
  // omega_p = 3 p, sampled at T_p / 400, gives the same theta(p t) and x / R for R = 1 cm ...
  // 50 m when every time option is scaled by 1/p too. At A = 1.3 g tan(alpha) the block rocks
  // (~175 impacts, Zeno ends) and comes back; at 2.5 g tan(alpha) it slide-rocks and overturns.
  const double alpha = 0.25;
  struct Scaled {
    double max_theta, uplift_pt, rock_pt, slide_rock_pt, slide_over_r;
    int impacts;
    bool overturned;
  };
  auto run = [&](double R, double amplitude) {
    const RigidBody body = block(R * std::sin(alpha), R * std::cos(alpha), 3.0);
    const double p = frequency_parameter(body, Corner::Right);
    PulseSpec pulse;
    pulse.shape = PulseShape::OneSine;
    pulse.amplitude_mps2 = amplitude * kG * std::tan(alpha);
    pulse.frequency_hz = 3.0 * p / (2 * std::numbers::pi);
    pulse.dt_s = 1.0 / *pulse.frequency_hz / 400.0;
    pulse.total_s = 1.0 / *pulse.frequency_hz + 5.0 / p;
    SimulationOptions o;
    o.rtol = 1e-10;
    o.atol = 1e-14;
    o.event_tol_s = 1e-10 / p;
    o.zeno_tail_s = 1e-6 / p;
    o.after_motion_s = 30.0 / p;
    const SimulationResult r = simulate(body, {0.7, 0.62, std::nullopt}, make_pulse(pulse), o);
    EXPECT_TRUE(clean(r)) << "R = " << R << ": " << r.message;
    return Scaled{r.max_abs_theta, r.first_uplift_time_s * p, r.time_in_mode.rock * p, r.time_in_mode.slide_rock * p,
                  r.residual_slide / R, r.impacts, r.overturned};
  };
  for (double amplitude : {1.3, 2.5}) {
    const Scaled ref = run(1.0, amplitude);
    if (amplitude == 1.3) {
      EXPECT_FALSE(ref.overturned);
      EXPECT_GT(ref.impacts, 100);
    } else {
      EXPECT_TRUE(ref.overturned);
      EXPECT_GT(ref.slide_rock_pt, 0.1);
    }
    for (double R : {0.01, 0.1, 10.0, 50.0}) {
      const Scaled s = run(R, amplitude);
      // rtol 1e-10 over a few hundred steps: the scaled histories agree to ~1e-9 (measured).
      const std::string at = "R = " + std::to_string(R) + ", A = " + std::to_string(amplitude) + " g tan(alpha)";
      EXPECT_NEAR(s.max_theta, ref.max_theta, 1e-8 * ref.max_theta) << at;
      EXPECT_NEAR(s.uplift_pt, ref.uplift_pt, 1e-9 * ref.uplift_pt) << at;
      EXPECT_NEAR(s.rock_pt, ref.rock_pt, 1e-7 * ref.rock_pt) << at;
      EXPECT_NEAR(s.slide_rock_pt, ref.slide_rock_pt, 1e-7 * std::max(1.0, ref.slide_rock_pt)) << at;
      EXPECT_NEAR(s.slide_over_r, ref.slide_over_r, 1e-7 * std::max(1e-3, std::abs(ref.slide_over_r))) << at;
      EXPECT_EQ(s.impacts, ref.impacts) << at;
      EXPECT_EQ(s.overturned, ref.overturned) << at;
    }
  }
}

// --- intensity ---------------------------------------------------------------------------------

TEST(StressIntensity, ZeroMotionLeavesEveryBodyAtRest) {
  // No base motion, whatever the body and the friction (also mu = 0): nothing moves, nothing is
  // integrated, and the run ends with the record.
  for (const RigidBody& body : {block(0.005, 0.5), block(1.0, 0.1), RigidBody{0.1, 0.3, 0.4, 5.0, 0.2, 1.0}}) {
    for (double mu : {0.0, 0.5, 2.0}) {
      const SimulationResult r = simulate(body, {mu, mu, std::nullopt}, still(10.0));
      ASSERT_EQ(r.termination, Termination::EndOfMotion) << r.message;
      EXPECT_EQ(r.first_mode, Mode::Rest);
      EXPECT_EQ(r.max_abs_theta, 0.0);
      EXPECT_EQ(r.max_abs_slide, 0.0);
      EXPECT_EQ(r.impacts, 0);
      EXPECT_EQ(r.time_in_mode.rest, 10.0);
      EXPECT_EQ(r.energy.input_j, 0.0);
      EXPECT_EQ(r.tolerances.steps, 0);
      EXPECT_TRUE(std::isnan(r.first_slip_time_s) && std::isnan(r.first_uplift_time_s));
    }
  }
}

TEST(StressIntensity, PgaFromZeroToFiveG) {
  // One record scaled from 0 to 5 g on a block that lifts at g tan(alpha) = g / 3 (mu_s 0.6):
  // up to 0.3 g it rests exactly (piecewise-linear samples never exceed the PGA); above, every
  // run ends cleanly with finite results and a closed energy balance.
  const RigidBody body = block(0.15, 0.45, 30.0);
  const GroundMotion unit = testing::kanai_tajimi_motion(15.6, 0.6, 1.0, 8.0, 0.005, 3);  // PGA 1 m/s^2
  bool overturned_at_5g = false;
  for (double pga_g : {0.0, 0.05, 0.1, 0.3, 0.5, 1.0, 2.0, 3.0, 5.0}) {
    const GroundMotion m = scaled(unit, pga_g * kG);
    const SimulationResult r = simulate(body, {0.6, 0.53, std::nullopt}, m);
    EXPECT_TRUE(clean(r)) << pga_g << " g: " << r.message;
    EXPECT_TRUE(finite_summary(r)) << pga_g << " g";
    EXPECT_LE(std::abs(r.energy.balance_error_j), testing::energy_tolerance(body, m, r, 1e-8)) << pga_g << " g";
    if (pga_g <= 0.3) {
      EXPECT_EQ(r.max_abs_theta, 0.0) << pga_g << " g";
      EXPECT_EQ(r.max_abs_slide, 0.0) << pga_g << " g";
    } else {
      EXPECT_GT(r.max_abs_theta + r.max_abs_slide, 0.0) << pga_g << " g";
    }
    if (pga_g == 5.0) overturned_at_5g = r.overturned;
  }
  EXPECT_TRUE(overturned_at_5g) << "a 0.9 m block at 15 times its uplift acceleration";
}

// --- sample step -------------------------------------------------------------------------------

TEST(StressSampleStep, FromATenthOfAMillisecondToFiftyMilliseconds) {
  // a = A sin(w t) sampled at dt and interpolated linearly deviates from the sine by at most
  // A (w dt)^2 / 8; the solver integrates the interpolant exactly, so the response converges to
  // the continuous one as O((w dt)^2). A squat sliding block (Newmark, 1 Hz) and a rocking block
  // (2 Hz, 0.15 rad, no overturning), each against its dt = 1e-4 s run:
  // |difference| <= (w dt)^2 |reference|, 8 times the input's relative deviation.
  const RigidBody squat = block(0.4, 0.2, 10.0);
  const RigidBody slender = block(0.1, 0.4, 10.0);
  auto motion = [&](double A, double f, double dt) {
    const double w = 2 * std::numbers::pi * f;
    return testing::sampled([&](double t) { return A * std::sin(w * t); }, 4.0, dt);
  };
  // mu_k = 0.88 mu_s, the default (mu_k = mu_s at every dt: PropertyRegressions.StickSlipAtMuKEqualsMuS).
  const Surface slide_pad{0.3, std::nullopt, std::nullopt}, rock_pad{0.8, std::nullopt, std::nullopt};
  const SimulationResult slide_ref = simulate(squat, slide_pad, motion(0.5 * kG, 1.0, 1e-4));
  const SimulationResult rock_ref = simulate(slender, rock_pad, motion(0.3 * kG, 2.0, 1e-4));
  ASSERT_GT(std::abs(slide_ref.residual_slide), 1e-3);
  ASSERT_GT(slide_ref.slide_path, 0.1);
  ASSERT_GT(rock_ref.max_abs_theta, 0.1);
  ASSERT_FALSE(rock_ref.overturned);
  for (double dt : {1e-3, 0.01, 0.02, 0.05}) {
    const SimulationResult s = simulate(squat, slide_pad, motion(0.5 * kG, 1.0, dt));
    ASSERT_TRUE(clean(s)) << s.message;
    const double slide_bound = std::pow(2 * std::numbers::pi * 1.0 * dt, 2);
    EXPECT_NEAR(s.residual_slide, slide_ref.residual_slide, slide_bound * std::abs(slide_ref.residual_slide)) << "dt " << dt;
    EXPECT_NEAR(s.slide_path, slide_ref.slide_path, slide_bound * slide_ref.slide_path) << "dt " << dt;
    const SimulationResult r = simulate(slender, rock_pad, motion(0.3 * kG, 2.0, dt));
    ASSERT_TRUE(clean(r)) << r.message;
    const double rock_bound = std::pow(2 * std::numbers::pi * 2.0 * dt, 2);
    EXPECT_NEAR(r.max_abs_theta, rock_ref.max_abs_theta, rock_bound * rock_ref.max_abs_theta) << "dt " << dt;
  }
}

// --- friction ----------------------------------------------------------------------------------

TEST(StressFriction, FrictionlessBodyNeverRocksAndMovesOppositeToTheBase) {
  // mu = 0: the base can exert no horizontal force, so there is no moment to tip the body (with
  // or without vertical motion) and its relative slide is minus the base displacement,
  // x(t) = -u_g(t) with u_g'' = a_h (both at rest at t = 0). After the record it keeps the
  // relative velocity -v_g(T) for after_motion_s.
  const RigidBody body = block(0.03, 0.5, 4.0);  // uplift at 0.06 g if it had friction
  const GroundMotion horizontal = testing::kanai_tajimi_motion(15.6, 0.6, 0.8 * kG, 6.0, 0.005, 11);
  for (bool vertical : {false, true}) {
    const GroundMotion m =
        vertical ? testing::with_vertical(horizontal, testing::harmonic_motion(4.0, 0.5 * kG, 5.0, 0.0, 0.2)) : horizontal;
    SimulationOptions o;
    o.histories = {{Channel::X}, {Channel::Theta}};
    o.history_dt_s = 0.005;
    const SimulationResult r = simulate(body, {0.0, 0.0, std::nullopt}, m, o);
    ASSERT_EQ(r.termination, Termination::EndOfMotion) << r.message;
    EXPECT_EQ(r.max_abs_theta, 0.0);
    EXPECT_EQ(r.impacts, 0);
    EXPECT_TRUE(std::isnan(r.first_uplift_time_s));
    EXPECT_EQ(r.energy.friction_j, 0.0);
    // Exact double integration of the piecewise-linear record at its samples.
    std::vector<double> u(m.size(), 0.0), v(m.size(), 0.0);
    double u_max = 0.0;
    for (std::size_t k = 0; k + 1 < m.size(); ++k) {
      const double dt = m.time_s[k + 1] - m.time_s[k], a0 = m.accel_h_mps2[k], a1 = m.accel_h_mps2[k + 1];
      v[k + 1] = v[k] + 0.5 * (a0 + a1) * dt;
      u[k + 1] = u[k] + v[k] * dt + (2 * a0 + a1) * dt * dt / 6;
      u_max = std::max(u_max, std::abs(u[k + 1]));
    }
    const auto& t = r.history.columns[0];
    const auto& x = r.history.columns[1];
    ASSERT_GE(t.size(), m.size());
    for (std::size_t k = 0; k < m.size(); k += 50) {
      ASSERT_NEAR(t[k], m.time_s[k], 1e-12);
      // The closed-form slide is exact: only rounding over 1200 intervals separates them.
      EXPECT_NEAR(x[k], -u[k], 1e-10 * u_max) << "t = " << t[k] << (vertical ? " with vertical" : "");
    }
    const double T = m.end_time();
    EXPECT_NEAR(r.residual_slide, -(u.back() + v.back() * (r.end_time_s - T)), 1e-9 * (u_max + std::abs(v.back()) * 10));
  }
}

TEST(StressFriction, ExactlyAtTheRockingThreshold) {
  // mu_s = mu_k = b/h: the push that starts a slip is the one that starts uplift. Below it the
  // block rests. Above it the pivot cannot hold the friction a rocking start needs (F/N ~ a/g >
  // mu), and slipping under mu_k N the moment about the CG, N (b - mu_k h), is zero: the block
  // slides flat with its trailing corner just unloaded. mu = b/h is where Shenton's slide and
  // slide-rock regions meet (A_sr(gamma, mu = gamma) = gamma), so either is a consistent start,
  // pure rocking is not. Under noise exactly at this double threshold every run ends cleanly.
  const double b = 0.2, h = 0.5;
  const RigidBody body = block(b, h, 10.0);
  const double mu = body.half_width_right_m / body.cg_height_m;
  const Surface s{mu, mu, std::nullopt};
  for (double sign : {-1.0, 1.0}) {
    const SimulationResult below = simulate(body, s, testing::constant(sign * 0.999 * mu * kG, 0.5));
    EXPECT_EQ(below.first_mode, Mode::Rest);
    EXPECT_EQ(below.max_abs_slide, 0.0);
    EXPECT_EQ(below.max_abs_theta, 0.0);
    const SimulationResult above = simulate(body, s, testing::constant(sign * 1.001 * mu * kG, 0.5));
    EXPECT_TRUE(above.first_mode == Mode::Slide || above.first_mode == Mode::SlideRock) << "sign " << sign;
    EXPECT_TRUE(clean(above)) << above.message;
    EXPECT_TRUE(finite_summary(above));
  }
  for (std::uint64_t seed : {1, 2, 3, 4, 5}) {
    const GroundMotion m = testing::kanai_tajimi_motion(15.6, 0.6, 0.6 * kG, 8.0, 0.005, seed);
    const SimulationResult r = simulate(body, s, m);
    EXPECT_TRUE(clean(r)) << "seed " << seed << ": " << r.message;
    EXPECT_TRUE(finite_summary(r));
    EXPECT_LE(std::abs(r.energy.balance_error_j), testing::energy_tolerance(body, m, r, 1e-8)) << "seed " << seed;
  }
}

TEST(PropertyRegressions, EnergyBalanceAtTheDoubleThreshold) {
  // At mu_s = mu_k = b/h under Kanai-Tajimi seed 3 the balance error was 1.6e-5 J (tolerance
  // 8.1e-6 J) at any rtol: slide-rock integrated friction as mu_k N |x'|, whose kink at the stick
  // event sat inside the step that the event cut, so the dense output of the friction was wrong
  // there. It is integrated as mu_k N sigma x' now (smooth, equal while the mode holds).
  const RigidBody body = block(0.2, 0.5, 10.0);
  const double mu = 0.2 / 0.5;
  const GroundMotion m = testing::kanai_tajimi_motion(15.6, 0.6, 0.6 * kG, 8.0, 0.005, 3);
  const SimulationResult r = simulate(body, {mu, mu, std::nullopt}, m);
  EXPECT_LE(std::abs(r.energy.balance_error_j), testing::energy_tolerance(body, m, r, 1e-8));
}

// --- record length -----------------------------------------------------------------------------

TEST(StressRecordLength, MillionSamplesComplete) {
  // 1e6 samples (1000 s at 1 ms) through rest, slide and rock: the run completes (time-bounded by
  // the ctest timeout; ~0.5 s in Release) and every instant is accounted for in some mode.
  const GroundMotion m = testing::kanai_tajimi_motion(15.6, 0.6, 0.25 * kG, 1000.0, 0.001, 5);
  ASSERT_EQ(m.size(), 1000001u);
  for (const auto& [body, surface] : {std::pair{block(0.3, 0.2, 10.0), Surface{0.15, 0.13, std::nullopt}},
                                      std::pair{block(0.12, 0.5, 10.0), Surface{0.7, 0.62, std::nullopt}}}) {
    const SimulationResult r = simulate(body, surface, m);
    ASSERT_TRUE(clean(r)) << r.message;
    EXPECT_TRUE(finite_summary(r));
    const ModeTimes& t = r.time_in_mode;
    EXPECT_NEAR(t.rest + t.slide + t.rock + t.slide_rock + t.flight, r.end_time_s, 1e-9 * r.end_time_s);
    if (r.termination == Termination::EndOfMotion) {
      EXPECT_GE(r.end_time_s, m.end_time());
    }
    EXPECT_LE(std::abs(r.energy.balance_error_j), testing::energy_tolerance(body, m, r, 1e-8));
    EXPECT_GT(r.max_abs_slide + r.max_abs_theta, 0.0);
  }
}

// --- degenerate inputs -------------------------------------------------------------------------

// `call` must throw std::invalid_argument whose message contains `needle`.
void expect_refused(const std::function<void()>& call, const std::string& needle) {
  try {
    call();
    ADD_FAILURE() << "accepted; expected std::invalid_argument mentioning '" << needle << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(needle));
  }
}

TEST(StressDegenerateInputs, RefusedWithAClearMessage) {
  const RigidBody ok = block(0.1, 0.3, 5.0);
  const Surface pad{0.5, 0.4, std::nullopt};
  const GroundMotion m = testing::constant(1.0, 1.0);
  auto run = [&](const RigidBody& b, const Surface& s, const GroundMotion& g) {
    return [=] { simulate(b, s, g); };
  };
  // Sizes and masses: zero, negative, NaN.
  expect_refused([] { make_body({0.0, 0.5, 1.0}); }, "width_m");
  expect_refused([] { make_body({0.2, -0.5, 1.0}); }, "height_m");
  expect_refused([] { make_body({0.2, 0.5, 0.0}); }, "mass_kg");
  expect_refused([] { make_body({NAN, 0.5, 1.0}); }, "width_m");
  RigidBody b = ok;
  b.half_width_left_m = 0.0;
  expect_refused(run(b, pad, m), "half_width_left_m");
  b = ok;
  b.cg_height_m = -0.1;
  expect_refused(run(b, pad, m), "cg_height_m");
  b = ok;
  b.inertia_cg_kgm2 = 0.0;
  expect_refused(run(b, pad, m), "inertia_cg_kgm2");
  b = ok;
  b.mass_kg = -1.0;
  expect_refused(run(b, pad, m), "mass_kg");
  // Surfaces: mu_k > mu_s, negative or NaN friction, e outside [0, 1].
  expect_refused(run(ok, {0.3, 0.4, std::nullopt}, m), "mu_k 0.4 is larger than mu_s 0.3");
  expect_refused(run(ok, {-0.1, std::nullopt, std::nullopt}, m), "mu_s");
  expect_refused(run(ok, {NAN, std::nullopt, std::nullopt}, m), "mu_s");
  expect_refused(run(ok, {0.5, 0.4, 1.5}, m), "restitution");
  expect_refused(run(ok, {0.5, 0.4, -0.1}, m), "restitution");
  // Motions: NaN or infinite samples, a single sample, no sample, times not increasing,
  // channels of different lengths.
  GroundMotion g = testing::sampled([](double t) { return t; }, 1.0, 0.1);
  g.accel_h_mps2[3] = NAN;
  expect_refused(run(ok, pad, g), "accel_h_mps2[3]");
  g = testing::sampled([](double t) { return t; }, 1.0, 0.1);
  g.accel_v_mps2.assign(g.size(), 0.0);
  g.accel_v_mps2[5] = INFINITY;
  expect_refused(run(ok, pad, g), "accel_v_mps2[5]");
  expect_refused(run(ok, pad, GroundMotion{"one", {0.0}, {1.0}, {}}), "at least 2");
  expect_refused(run(ok, pad, GroundMotion{"none", {}, {}, {}}), "at least 2");
  expect_refused(run(ok, pad, GroundMotion{"back", {0.0, 0.2, 0.1}, {0.0, 1.0, 0.0}, {}}), "time");
  expect_refused(run(ok, pad, GroundMotion{"dup", {0.0, 0.1, 0.1}, {0.0, 1.0, 0.0}, {}}), "time");
  expect_refused(run(ok, pad, GroundMotion{"short", {0.0, 0.1, 0.2}, {0.0, 1.0}, {}}), "accel_h_mps2 has 2");
  // Options.
  SimulationOptions o;
  o.rtol = 0.0;
  expect_refused([&] { simulate(ok, pad, m, o); }, "rtol");
  o = {};
  o.initial.theta = NAN;
  expect_refused([&] { simulate(ok, pad, m, o); }, "initial");
}

}  // namespace
}  // namespace plinth
