// Scenes that once went wrong, kept so they stay right.
#include <gtest/gtest.h>

#include <cmath>

#include "plinth/objects/motion_readers.hpp"
#include "scenes.hpp"
#include "test_support.hpp"

namespace plinth {
namespace {

TEST(Regressions, SlideRockImpactsDissipate) {
  // Harmonic slide-rock with many impacts: applying e to a slipping pivot added energy at
  // impacts (impact_j < 0) and broke the energy balance at 1e-5.
  const RigidBody body = testing::block(0.1, 0.3, 10);
  const GroundMotion m = testing::sampled(
      [](double t) { return 0.6 * testing::kG * std::sin(2 * M_PI * 2 * t) * std::min(1.0, t / 2); }, 10.0, 0.005);
  const SimulationResult r = simulate(body, testing::surface(0.35, 0.308), m);
  ASSERT_EQ(r.termination, Termination::EndOfMotion) << r.message;
  EXPECT_GT(r.time_in_mode.slide_rock, 0.1);
  EXPECT_GE(r.energy.impact_j, 0.0);
  // rtol 1e-8 on O(1) s of integrated modes: 1e-8 of the input is generous.
  EXPECT_LT(std::abs(r.energy.balance_error_j), 1e-8 * r.energy.input_j);
}

TEST(Regressions, OverturningThroughGrazingLiftOffTerminates) {
  // A slender block slide-rocking over under a near-fault pulse record scaled x4: the pivot's
  // normal force reached zero while the free corner would have dropped, and rock <-> flight
  // chattered at one instant ("no progress"). It now slips and overturns.
  const auto dir = plinth::testing::records_dir();
  if (!dir) GTEST_SKIP() << "records folder absent";
  const GroundMotion m = scaled(read_record(*dir / "at2" / "PulseClassification_example1.AT2", {}), 4.0);
  const SimulationResult r = simulate(testing::block(0.04, 0.2, 5), testing::surface(0.3, 0.264), m);
  EXPECT_EQ(r.termination, Termination::Overturned) << r.message;
  EXPECT_TRUE(r.overturned);
}

}  // namespace
}  // namespace plinth
