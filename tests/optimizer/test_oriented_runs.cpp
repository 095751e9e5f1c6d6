// One motion along both footprint axes at every orientation (plinth/optimizer/orientation.hpp),
// what `plinth simulate`, `sweep` and `fragility` run for a pair: a pair with a zero second
// component is the planar run, a pair turned by 90 degrees swaps the axes' results, and the worst
// orientation of a harmonic pair under a square block is the closed-form RotD100 direction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "plinth/objects/generators.hpp"
#include "plinth/objects/motion_pair.hpp"
#include "plinth/optimizer/orientation.hpp"
#include "plinth/optimizer/recommend.hpp"
#include "plinth/optimizer/sweep.hpp"
#include "recommend_cases.hpp"

namespace plinth {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

GroundMotion scaled_copy(const GroundMotion& m, double k) { return scaled(m, k); }

GroundMotion zero_like(const GroundMotion& m) {
  GroundMotion z = m;
  std::fill(z.accel_h_mps2.begin(), z.accel_h_mps2.end(), 0.0);
  return z;
}

SimulationOptions quick() {
  SimulationOptions o;
  o.after_motion_s = 1.0;
  return o;
}

// Relative closeness with an absolute floor (for quantities that are zero at rest).
bool close(double a, double b, double rel, double abs_floor) {
  return std::abs(a - b) <= std::max(abs_floor, rel * std::max(std::abs(a), std::abs(b)));
}

// A rocking block (b/h = 0.4 under 0.5 g, mu_s 0.6: no slip) and a sliding one.
const RigidBody kRocker = make_body({0.4, 1.0, 50.0});
const Surface kNoSlip{0.6, std::nullopt, std::nullopt};

TEST(OrientedRuns, AnglesOfASweepAndOfAGivenPlacement) {
  EXPECT_EQ(orientation_angles(OrientationSweep{}).size(), 36u);
  OrientationSweep s;
  s.step_deg = 45;
  EXPECT_EQ(orientation_angles(s), (std::vector<double>{0, 45, 90, 135}));
  s.fixed_deg = 30;
  EXPECT_EQ(orientation_angles(s), std::vector<double>{30});
  s.fixed_deg = NAN;
  EXPECT_THROW(orientation_angles(s), std::invalid_argument);
  s.fixed_deg.reset();
  s.step_deg = 0;
  EXPECT_THROW(orientation_angles(s), std::invalid_argument);
}

// At orientation 0 the width axis feels a_1 cos 0 + a_2 sin 0 = a_1 exactly: bit-identical to
// the planar run. Swept, the other cases are scaled copies cos(psi) a_1; rocking is not monotonic
// in the amplitude (here psi = 10 degrees rocks more), so the swept result is at least as severe
// as the planar run. A sliding block's Newmark slide grows with the amplitude: swept, it governs at
// a_1 itself (psi 0, width) or its mirror -a_1 (psi 90, depth: cos 180 = -1 exactly), equal to
// the planar slide to rounding (1e-9, the solver's mirror-test tolerance).
TEST(OrientedRuns, PairWithAZeroSecondComponentEqualsThePlanarRun) {
  const GroundMotion a = testing::harmonic_g(0.5, 2.0, 3.0);
  const GroundMotion pair = make_motion_pair(a, zero_like(a));
  const SimulationResult planar = simulate(kRocker, kNoSlip, a, quick());
  ASSERT_GT(planar.max_theta_over_alpha, 0.05);  // it rocks: the comparison means something
  OrientationSweep fixed;
  fixed.fixed_deg = 0.0;
  const OrientedResult at0 = simulate_oriented(kRocker, kRocker, kNoSlip, pair, quick(), fixed);
  EXPECT_EQ(at0.axis, FootprintAxis::Width);
  EXPECT_EQ(at0.orientations, 1);
  EXPECT_EQ(at0.width.max_theta_over_alpha, planar.max_theta_over_alpha);
  EXPECT_EQ(at0.width.max_abs_slide, planar.max_abs_slide);
  EXPECT_EQ(at0.width.impacts, planar.impacts);
  EXPECT_EQ(at0.depth.max_theta_over_alpha, 0.0);  // 6e-17 a_1: rest

  const OrientedResult swept = simulate_oriented(kRocker, kRocker, kNoSlip, pair, quick(), OrientationSweep{});
  EXPECT_EQ(swept.orientations, 36);
  EXPECT_FALSE(more_severe(planar, swept.governing()));

  const RigidBody squat = make_body({1.0, 0.4, 50.0});
  const Surface slippery{0.2, std::nullopt, std::nullopt};
  const SimulationResult slide = simulate(squat, slippery, a, quick());
  ASSERT_GT(slide.max_abs_slide, 0.01);
  const OrientedResult sliding = simulate_oriented(squat, squat, slippery, pair, quick(), OrientationSweep{});
  const double dir = sliding.orientation_deg + (sliding.axis == FootprintAxis::Depth ? 90.0 : 0.0);
  EXPECT_TRUE(dir == 0.0 || dir == 180.0) << dir;
  EXPECT_TRUE(close(sliding.governing().max_abs_slide, slide.max_abs_slide, 1e-9, 1e-15));
}

// The pair turned by +90 degrees, (a_1, a_2) -> (-a_2, a_1), under a square block at the same
// placement: the depth axis now feels what the width axis felt (a_1), and the width axis the
// mirror of what the depth axis felt (-a_2). Equal to 1e-6: the projections differ by
// cos(90 deg) ~ 6e-17 of the other component, which the rocking impacts may amplify a little.
TEST(OrientedRuns, APairTurnedBy90DegreesSwapsTheAxes) {
  const GroundMotion a1 = testing::harmonic_g(0.5, 2.0, 3.0);
  const GroundMotion a2 = testing::harmonic_g(0.45, 1.5, 3.0);
  const GroundMotion pair = make_motion_pair(a1, a2);
  const GroundMotion turned = make_motion_pair(scaled_copy(a2, -1.0), a1);
  OrientationSweep at;
  at.fixed_deg = 0.0;
  const OrientedResult p = simulate_oriented(kRocker, kRocker, kNoSlip, pair, quick(), at);
  const OrientedResult q = simulate_oriented(kRocker, kRocker, kNoSlip, turned, quick(), at);
  ASSERT_GT(p.width.max_theta_over_alpha, 0.05);
  ASSERT_GT(p.depth.max_theta_over_alpha, 0.05);
  ASSERT_NE(p.width.max_theta_over_alpha, p.depth.max_theta_over_alpha);  // two different axes
  EXPECT_TRUE(close(q.depth.max_theta_over_alpha, p.width.max_theta_over_alpha, 1e-6, 1e-12));
  EXPECT_TRUE(close(q.width.max_theta_over_alpha, p.depth.max_theta_over_alpha, 1e-6, 1e-12));
  EXPECT_EQ(q.depth.impacts, p.width.impacts);
  EXPECT_EQ(q.width.impacts, p.depth.impacts);
  EXPECT_NE(q.axis, p.axis);  // the governing axis swaps with them
}

// A harmonic pair polarised at 30 degrees, amplitude A: the direction psi feels A cos(psi - 30)
// s(t), so RotD100 = A, along 30 degrees. A squat square block slides (b/h = 2.5, mu_s 0.2 under
// A = 0.4 g) and its Newmark slide grows with the amplitude: the worst direction is 30 degrees
// (width at psi 30 or depth at psi 120), its axis's peak is the closed-form RotD100 (1e-12), and
// its outcome is the planar run at A (1e-9: the projection rounds A cos^2 30 + A sin^2 30).
TEST(OrientedRuns, WorstOrientationOfAHarmonicPairIsTheRotD100Direction) {
  const RigidBody squat = make_body({1.0, 0.4, 50.0});
  const Surface slippery{0.2, std::nullopt, std::nullopt};
  const double amplitude_g = 0.4;
  const GroundMotion s = testing::harmonic_g(amplitude_g, 1.5, 3.0);
  const GroundMotion pair = make_motion_pair(scaled_copy(s, std::cos(30 * kDeg)), scaled_copy(s, std::sin(30 * kDeg)));
  const OrientedResult o = simulate_oriented(squat, squat, slippery, pair, quick(), OrientationSweep{});
  const double dir = std::fmod(o.orientation_deg + (o.axis == FootprintAxis::Depth ? 90.0 : 0.0), 180.0);
  EXPECT_NEAR(dir, 30.0, 1e-9);
  const GroundMotion along = axis_motion(pair, o.orientation_deg, o.axis);
  double peak = 0.0;
  for (double x : along.accel_h_mps2) peak = std::max(peak, std::abs(x));
  EXPECT_NEAR(peak, rotd100_pga(pair), 1e-12 * rotd100_pga(pair));
  EXPECT_NEAR(rotd100_pga(pair), amplitude_g * kStandardGravity, 1e-12 * kStandardGravity);
  const SimulationResult planar = simulate(squat, slippery, s, quick());
  ASSERT_GT(planar.max_abs_slide, 0.01);
  EXPECT_EQ(planar.max_theta_over_alpha, 0.0);
  EXPECT_TRUE(close(o.governing().max_abs_slide, planar.max_abs_slide, 1e-9, 1e-15));
}

// Histories are off for the sweep and the governing case is run again with them.
TEST(OrientedRuns, HistoriesComeFromTheGoverningCase) {
  const GroundMotion a1 = testing::harmonic_g(0.5, 2.0, 2.0);
  const GroundMotion pair = make_motion_pair(a1, testing::harmonic_g(0.2, 2.0, 2.0));
  SimulationOptions o = quick();
  o.histories.push_back(HistoryRequest{Channel::Theta});
  OrientationSweep step;
  step.step_deg = 30;
  const OrientedResult r = simulate_oriented(kRocker, kRocker, kNoSlip, pair, o, step);
  EXPECT_FALSE(r.governing().history.names.empty());
  const SimulationResult again =
      simulate(kRocker, kNoSlip, axis_motion(pair, r.orientation_deg, r.axis), o);
  EXPECT_EQ(r.governing().history.columns, again.history.columns);
}

// The fragility run of a pair is the worst orientation's, and names it.
TEST(OrientedRuns, FragilityRunOfAPairCarriesTheGoverningOrientation) {
  const GroundMotion a = testing::harmonic_g(0.5, 2.0, 2.0);
  const GroundMotion pair = make_motion_pair(a, zero_like(a));
  OrientationSweep step;
  step.step_deg = 45;
  const LimitState uplift{"uplift", LimitKind::Uplift, 0.0, NAN};
  const FragilityRun run = fragility_run(kRocker, kRocker, kNoSlip, pair, 1.0, quick(), step, {uplift});
  const FragilityRun planar = fragility_run(kRocker, kNoSlip, a, 1.0, quick(), {uplift});
  EXPECT_TRUE(run.axis == "width" || run.axis == "depth");
  EXPECT_TRUE(run.orientation_deg == 0.0 || run.orientation_deg == 90.0);
  EXPECT_TRUE(close(run.max_theta_over_alpha, planar.max_theta_over_alpha, 1e-9, 1e-15));
  EXPECT_EQ(run.exceeded, planar.exceeded);
  EXPECT_TRUE(std::isnan(planar.orientation_deg));
  EXPECT_TRUE(planar.axis.empty());
}

// recommend() with two profiles: per_motion[].at_reference is simulated at the combined reference
// friction, also for a motion whose worst case lies on the axis that does not close the window.
// Pair A shakes mostly along Y (depth axis worst), pair B along X and harder (it sets the combined
// lower bound on the width axis). With no scatter and mu_k / mu_s fixed at 0.8, the check's
// slide run is one simulation at mu_s = reference: equal to it exactly (the same arithmetic).
TEST(OrientedRecommend, TwoProfilesCheckEveryMotionAtTheCombinedReference) {
  RecommendProblem p;
  p.criterion = UpliftCriterion::Rigid;
  p.body = make_body({0.6, 1.0, 50.0});
  p.depth_body = make_body({1.2, 1.0, 50.0});
  p.orientations.fixed_deg = 0.0;
  p.clearance_left_m = p.clearance_right_m = 0.05;
  p.pad.mu_s_scatter = 0.0;
  p.pad.mu_k_ratio_min = p.pad.mu_k_ratio_max = 0.8;
  GroundMotion a = make_motion_pair(testing::harmonic_g(0.1, 1.5, 3.0), testing::harmonic_g(0.45, 1.5, 3.0));
  a.name = "A";
  GroundMotion b = make_motion_pair(testing::harmonic_g(0.5, 1.5, 3.0), testing::harmonic_g(0.1, 1.5, 3.0));
  b.name = "B";
  p.motions = {a, b};
  RecommendOptions o;
  o.sensitivity = false;
  o.simulation.after_motion_s = 1.0;
  o.uncapped_lower_margin = 0.0;  // the reference at the window's lower end, where A still slides
  const Recommendation r = recommend(p, o);
  ASSERT_TRUE(r.feasible());
  EXPECT_EQ(r.reference_mu_s, r.recommended_mu_s);
  ASSERT_EQ(r.per_motion.size(), 2u);
  EXPECT_EQ(r.per_motion[0].axis, "depth");
  EXPECT_EQ(r.per_motion[1].axis, "width");
  for (std::size_t i = 0; i < 2; ++i) {
    const MotionOutcome& mo = r.per_motion[i];
    const FootprintAxis axis = mo.axis == "depth" ? FootprintAxis::Depth : FootprintAxis::Width;
    SimulationOptions so = o.simulation;
    so.stop_on_overturn = true;
    const SimulationResult direct = simulate(axis == FootprintAxis::Depth ? *p.depth_body : p.body,
                                             Surface{r.reference_mu_s, 0.8 * r.reference_mu_s, std::nullopt},
                                             axis_motion(p.motions[i], *mo.orientation_deg, axis), so);
    EXPECT_GT(direct.max_abs_slide, 0.0) << mo.name;  // it slides at the reference: the check means something
    EXPECT_EQ(mo.at_reference.max_slide_m, direct.max_abs_slide) << mo.name;
    EXPECT_TRUE(mo.at_reference.passes) << mo.name;
  }
}

}  // namespace
}  // namespace plinth
