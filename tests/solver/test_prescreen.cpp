// The rest pre-screen agrees with the simulator: whatever it settles stays at rest, and just
// above its bound the simulator does leave rest (for a motion whose peak is the bound).
#include <gtest/gtest.h>

#include <cmath>

#include "scenes.hpp"

namespace plinth {
namespace {

TEST(PreScreen, SettlesOnlyScenesThatRestAndIsTightForAConstantPush) {
  const RigidBody body = testing::block(0.1, 0.3);  // b/h = 1/3
  for (double mu : {0.1, 0.2, 0.5}) {
    const double bound = std::min(mu, 1.0 / 3.0) * testing::kG;
    for (double f : {0.99, 1.01}) {
      const GroundMotion m = testing::constant(-f * bound, 0.2);
      const bool screened = stays_at_rest(motion_peaks(m), body, testing::surface(mu, mu));
      const SimulationResult r = simulate(body, testing::surface(mu, mu), m);
      EXPECT_EQ(screened, f < 1.0) << "mu " << mu;
      EXPECT_EQ(r.first_mode == Mode::Rest, f < 1.0) << "mu " << mu;
    }
  }
}

TEST(PreScreen, VerticalMotionLowersTheBound) {
  const RigidBody body = testing::block(0.3, 0.3);
  GroundMotion m = testing::constant(0.25 * testing::kG, 0.2);
  EXPECT_TRUE(stays_at_rest(motion_peaks(m), body, testing::surface(0.3, 0.3)));
  m.accel_v_mps2 = {-0.2 * testing::kG, 0.1};
  EXPECT_FALSE(stays_at_rest(motion_peaks(m), body, testing::surface(0.3, 0.3)));  // 0.25 > 0.3 * 0.8
}

}  // namespace
}  // namespace plinth
