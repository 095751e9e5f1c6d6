// Initial mode under a uniform base acceleration (Shenton 1996), derived in docs/physics.md
// ("Leaving rest") from the equations of motion at t = 0+ with mu_k = mu_s.
#include <gtest/gtest.h>

#include <cmath>

#include "plinth/objects/criteria.hpp"
#include "scenes.hpp"

namespace plinth {
namespace {

using testing::kG;

// The regions of plinth/objects/criteria.hpp (A_sr: shenton_slide_rock_boundary; the seed's
// eq. 3.1 has its form with gamma = h/b).
Mode shenton_mode(double gamma, double mu, double A) {
  if (stays_at_rest(gamma, mu, A)) return Mode::Rest;
  if (mu < gamma) return Mode::Slide;
  return A <= shenton_slide_rock_boundary(gamma, mu) ? Mode::Rock : Mode::SlideRock;
}

double distance_to_boundaries(double gamma, double mu, double A) {
  return std::min({std::abs(A - mu), std::abs(A - gamma), std::abs(mu - gamma),
                   std::abs(A - shenton_slide_rock_boundary(gamma, mu))});
}

TEST(Shenton, InitialModeOverAGrid) {
  int checked = 0;
  for (double gamma : {0.2, 0.35, 0.5, 0.75, 1.0, 1.5}) {
    for (double mu = 0.05; mu < 1.6; mu += 0.05) {
      for (double A = 0.05; A < 2.5; A += 0.05) {
        if (distance_to_boundaries(gamma, mu, A) < 1e-6) continue;
        const RigidBody body = testing::block(0.2 * gamma, 0.2);
        SimulationOptions o;
        o.stop_at_first_uplift = true;
        for (double sign : {-1.0, 1.0}) {
          const SimulationResult r =
              simulate(body, testing::surface(mu, mu), testing::constant(sign * A * kG, 0.05), o);
          ASSERT_EQ(r.first_mode, shenton_mode(gamma, mu, A))
              << "gamma=" << gamma << " mu=" << mu << " A=" << A << " sign=" << sign;
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 4000);
}

TEST(Shenton, RockingDirectionFollowsTheInertialForce) {
  // Base accelerating to -x pushes the block to +x: rotation about the right corner, theta > 0.
  const RigidBody body = testing::block(0.1, 0.4);
  SimulationOptions o;
  o.record_events = true;
  o.stop_at_first_uplift = false;
  o.after_motion_s = 0.0;
  const SimulationResult r = simulate(body, testing::surface(0.9, 0.9), testing::constant(-0.3 * kG, 0.05), o);
  ASSERT_EQ(r.first_mode, Mode::Rock);
  EXPECT_GT(r.final_state.theta, 0.0);
  EXPECT_EQ(r.events.front().pivot_after, Corner::Right);
}

TEST(Shenton, UpliftThresholdOfAnOffCentreBody) {
  // A statue whose CG sits 3 cm left of the base centre: it lifts about the right corner at
  // |a| = g b_r / h and about the left one at g b_l / h.
  RigidBody body{0.07, 0.13, 0.5, 40.0, 40.0 * 0.15 * 0.15, 1.0};
  SimulationOptions o;
  o.stop_at_first_uplift = true;
  const Surface s = testing::surface(1.2, 1.2);
  auto lifts = [&](double a) { return !std::isnan(simulate(body, s, testing::constant(a, 0.05), o).first_uplift_time_s); };
  const double right = kG * 0.13 / 0.5, left = kG * 0.07 / 0.5;
  EXPECT_FALSE(lifts(-right * 0.999));
  EXPECT_TRUE(lifts(-right * 1.001));
  EXPECT_FALSE(lifts(left * 0.999));
  EXPECT_TRUE(lifts(left * 1.001));
}

}  // namespace
}  // namespace plinth
