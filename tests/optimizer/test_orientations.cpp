// recommend() with two horizontal components and two footprint axes (recommend_orient.cpp,
// docs/physics.md "Two horizontal components"): a pair with a zero second component is today's planar run,
// a pair turned by 90 degrees swaps the axes, the worst orientation of a harmonic pair is the
// closed-form RotD100 direction, and the orientation screen against the full sweep.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "plinth/objects/generators.hpp"
#include "plinth/objects/motion_pair.hpp"
#include "plinth/objects/motion_readers.hpp"
#include "plinth/optimizer/recommend.hpp"
#include "recommend_cases.hpp"
#include "test_support.hpp"

namespace plinth {
namespace {

constexpr double kG = kStandardGravity;
constexpr double kDeg = std::numbers::pi / 180.0;

GroundMotion harmonic(double accel_g, double f_hz, double duration_s) { return testing::harmonic_g(accel_g, f_hz, duration_s); }

GroundMotion pair_of(const GroundMotion& a, const GroundMotion& b) { return make_motion_pair(a, b); }

RecommendProblem problem_of(const RigidBody& body, std::vector<GroundMotion> motions, double clearance_m,
                            UpliftCriterion criterion = UpliftCriterion::Rigid) {
  RecommendProblem p;
  p.criterion = criterion;
  p.body = body;
  p.motions = std::move(motions);
  p.clearance_left_m = p.clearance_right_m = clearance_m;
  return p;
}

RecommendOptions fast_options() {
  RecommendOptions o;
  o.sensitivity = false;
  o.simulation.after_motion_s = 2.0;
  return o;
}

// The planar run and the same motion as a pair with a zero second component, at orientation 0
// and swept: the same friction search on the same planar motion gives bit-identical bounds (the
// other cases are scaled-down copies, cos psi a(t), which lift and slide less).
TEST(Orientations, PairWithAZeroSecondComponentEqualsThePlanarRun) {
  const RigidBody body = make_body({0.24, 0.6, 10.0});
  const GroundMotion a = harmonic(0.5, 2.0, 3.0);
  GroundMotion zero = a;
  for (double& x : zero.accel_h_mps2) x = 0.0;
  const RecommendOptions o = fast_options();
  const Recommendation planar = recommend(problem_of(body, {a}, 0.10), o);
  ASSERT_TRUE(planar.feasible());
  for (bool swept : {false, true}) {
    RecommendProblem p = problem_of(body, {pair_of(a, zero)}, 0.10);
    if (!swept) p.orientations.fixed_deg = 0.0;
    const Recommendation r = recommend(p, o);
    ASSERT_TRUE(r.feasible()) << swept;
    EXPECT_DOUBLE_EQ(r.mu_lo, planar.mu_lo) << swept;
    EXPECT_DOUBLE_EQ(r.mu_hi, planar.mu_hi) << swept;
    EXPECT_DOUBLE_EQ(r.recommended_mu_s, planar.recommended_mu_s) << swept;
    ASSERT_TRUE(r.per_motion[0].orientation_deg);
    EXPECT_EQ(*r.per_motion[0].orientation_deg, 0.0);
    EXPECT_EQ(r.per_motion[0].axis, "width");
    EXPECT_EQ(r.upper.motion, 0);
    ASSERT_TRUE(r.orientations);
    EXPECT_EQ(r.orientations->psi_deg.size(), swept ? 36u : 1u);
    EXPECT_EQ(r.warnings.back().code, "planar_axes");
  }
}

// Object A (width profile W, depth profile D) under the pair (a1, a2), and object B (W and D
// exchanged) under the pair turned by 90 degrees, (a2, -a1): each axis of A sees what the other
// axis of B sees (-a1 on a symmetric block with equal clearances is the mirror image of a1). The
// windows agree to within the bound tolerance mu_tol (the mirrored runs agree to the solver's
// tolerance, so a pass/fail test within mu_tol of a bound may differ), and the axes swap.
TEST(Orientations, APairTurnedByNinetyDegreesSwapsTheAxes) {
  const RigidBody w = make_body({0.24, 0.6, 10.0}), d = make_body({0.36, 0.6, 10.0});
  const GroundMotion a1 = harmonic(0.5, 2.0, 3.0), a2 = harmonic(0.3, 3.0, 3.0);
  const GroundMotion minus_a1 = scaled(a1, -1.0);
  const RecommendOptions o = fast_options();
  RecommendProblem pa = problem_of(w, {pair_of(a1, a2)}, 0.10);
  pa.depth_body = d;
  pa.orientations.fixed_deg = 0.0;
  RecommendProblem pb = problem_of(d, {pair_of(a2, minus_a1)}, 0.10);
  pb.depth_body = w;
  pb.orientations.fixed_deg = 0.0;
  const Recommendation ra = recommend(pa, o), rb = recommend(pb, o);
  ASSERT_EQ(ra.feasible(), rb.feasible());
  ASSERT_TRUE(ra.feasible());
  EXPECT_NEAR(ra.mu_lo, rb.mu_lo, o.mu_tol);
  EXPECT_NEAR(ra.mu_hi, rb.mu_hi, o.mu_tol);
  EXPECT_TRUE(ra.orientations->two_profiles);
  EXPECT_EQ(ra.per_motion[0].axis == "width", rb.per_motion[0].axis == "depth");
  // The narrower profile W lifts first under a1 (0.5 g along b/h = 0.4 against 0.3 g along 0.6).
  EXPECT_EQ(ra.per_motion[0].axis, "width");
}

// A linearly polarised harmonic pair along beta = 30 degrees: the worst orientation is beta, where
// the axis sees the whole amplitude A = RotD100 (closed form: the vector norm). With A above the
// safeguard limit b_eff / (FS h) and A cos(beta) below it, the first component alone passes and
// the pair does not: the direction-independent peak governs.
TEST(Orientations, WorstOrientationOfAHarmonicPairIsTheClosedFormRotD100) {
  const RigidBody body = make_body({0.4, 1.0, 10.0});  // b/h = 0.4, limit 0.4 / 1.3 = 0.3077
  const double A = 0.34, beta = 30.0;
  const GroundMotion s = harmonic(A, 2.0, 3.0);  // 0.005 s steps: a sample on every crest
  const GroundMotion pair = pair_of(scaled(s, std::cos(beta * kDeg)), scaled(s, std::sin(beta * kDeg)));
  const RecommendOptions o = fast_options();
  const Recommendation r = recommend(problem_of(body, {pair}, 0.05, UpliftCriterion::Safeguard), o);
  EXPECT_FALSE(r.feasible());
  EXPECT_EQ(r.upper.limit, Limit::Safeguard);
  EXPECT_EQ(r.upper.motion, 0);
  const MotionOutcome& mo = r.per_motion[0];
  ASSERT_TRUE(mo.orientation_deg);
  EXPECT_DOUBLE_EQ(*mo.orientation_deg, beta);
  EXPECT_NEAR(mo.demand_ratio, A, 1e-12);        // RotD100 / g, exact at the samples
  EXPECT_NEAR(mo.axis_demand_ratio, A, 1e-12);   // the axis at beta sees all of it
  const Recommendation one = recommend(problem_of(body, {scaled(s, std::cos(beta * kDeg))}, 0.05, UpliftCriterion::Safeguard), o);
  EXPECT_FALSE(one.per_motion[0].above_safeguard_limit);

  // Equal sines in quadrature: every orientation sees A (to 1 - cos(pi / 100) at 100 samples per
  // period), RotD100 = A exactly.
  GroundMotion q = s;
  for (std::size_t k = 0; k < q.size(); ++k) q.accel_h_mps2[k] = accel_h_at(s, q.time_s[k] + 0.125);  // a quarter period
  const Recommendation rq = recommend(problem_of(body, {pair_of(s, q)}, 0.05, UpliftCriterion::Safeguard), o);
  EXPECT_NEAR(rq.per_motion[0].demand_ratio, A, 1e-12);
  EXPECT_NEAR(rq.per_motion[0].axis_demand_ratio, A, A * (1 - std::cos(std::numbers::pi / 100)) + 1e-12);
}

// A required fraction counts pairs: with two profiles, a pair's cases on both axes pass or fail
// together. Three harmonic pairs under a 0.6 x 0.4 x 1.2 m block (safeguard limits 0.385 along the
// width, 0.256 along the depth): A and B stay below both, C (0.4 g) is above the depth axis's limit
// at most orientations. Every pair required: no window. Two of three: C is the failure allowed,
// and the window is the one of A and B alone with every pair required (the same cases' bounds
// from the same searches, here through the two axes' separate problems: equal to mu_tol, exactly
// equal in practice).
TEST(Orientations, ARequiredFractionCountsPairsOverBothProfiles) {
  const RigidBody w = make_body({0.6, 1.2, 700.0}), d = make_body({0.4, 1.2, 700.0});
  const GroundMotion a = pair_of(harmonic(0.15, 2.0, 3.0), harmonic(0.10, 3.0, 3.0));
  const GroundMotion b = pair_of(harmonic(0.12, 1.5, 3.0), harmonic(0.17, 2.5, 3.0));
  const GroundMotion c = pair_of(harmonic(0.40, 2.0, 3.0), harmonic(0.30, 2.0, 3.0));
  const RecommendOptions o = fast_options();
  RecommendProblem three = problem_of(w, {a, b, c}, 0.02, UpliftCriterion::Safeguard);
  three.depth_body = d;
  EXPECT_FALSE(recommend(three, o).feasible());
  three.required_fraction = 0.66;
  const Recommendation most = recommend(three, o);
  RecommendProblem two = problem_of(w, {a, b}, 0.02, UpliftCriterion::Safeguard);
  two.depth_body = d;
  const Recommendation both = recommend(two, o);
  ASSERT_TRUE(most.feasible());
  ASSERT_TRUE(both.feasible());
  EXPECT_NEAR(most.mu_lo, both.mu_lo, o.mu_tol);
  EXPECT_NEAR(most.mu_hi, both.mu_hi, o.mu_tol);
  std::printf("2 of 3 pairs: window %.4f..%.4f (%ld simulations); A and B: %.4f..%.4f (%ld)\n", most.mu_lo, most.mu_hi,
              most.simulations, both.mu_lo, both.mu_hi, both.simulations);
  EXPECT_EQ(most.required_motions, 2);
  ASSERT_EQ(most.per_motion.size(), 3u);
  EXPECT_FALSE(most.per_motion[2].at_reference.passes);
  EXPECT_TRUE(most.per_motion[2].above_safeguard_limit);
  EXPECT_EQ(most.per_motion[2].axis, "depth");
  EXPECT_TRUE(most.per_motion[0].at_reference.passes);
  EXPECT_TRUE(most.per_motion[1].at_reference.passes);
  EXPECT_TRUE(most.orientations->two_profiles);
  EXPECT_TRUE(most.lower.confirmed);
  EXPECT_GE(most.lower.motion, 0);
  EXPECT_LT(most.lower.motion, 2);  // a pair index (A or B), not a case's
}

// The screen (simulated_per_axis = 2: the most energetic and the largest-demand orientations,
// then every other orientation checked at the window's edges) against every orientation searched,
// on a real pair: the windows agree to mu_tol, for a small fraction of the simulations. (Ranking
// alone gave mu_lo 0.218 against the full sweep's 0.271 here: the edge checks are what make it safe.)
TEST(Orientations, ScreenedSweepMatchesTheFullSweepOnARealPair) {
  const auto dir = testing::records_dir();
  if (!dir) GTEST_SKIP() << "no records folder";
  const GroundMotion a1 = read_peer_at2(*dir / "at2/RSN763_LOMAP_GIL067.AT2");
  const GroundMotion a2 = read_peer_at2(*dir / "at2/RSN763_LOMAP_GIL337.AT2");
  const RigidBody body = make_body({0.3, 0.9, 40.0});
  RecommendProblem p = problem_of(body, {pair_of(a1, a2)}, 0.01);
  const RecommendOptions o = fast_options();
  const Recommendation screened = recommend(p, o);
  p.orientations.simulated_per_axis = 0;
  const Recommendation full = recommend(p, o);
  EXPECT_EQ(screened.feasible(), full.feasible());
  EXPECT_NEAR(screened.mu_lo, full.mu_lo, o.mu_tol);
  EXPECT_NEAR(screened.mu_hi, full.mu_hi, o.mu_tol);
  EXPECT_TRUE(screened.feasible());
  EXPECT_LT(screened.simulations * 3, full.simulations);
  std::printf("screened: %ld simulations, window %.4f..%.4f; full: %ld simulations, window %.4f..%.4f\n",
              screened.simulations, screened.mu_lo, screened.mu_hi, full.simulations, full.mu_lo, full.mu_hi);
}

// Two profiles that cannot lift (0.6 and 0.8 m wide, 1 m tall, under the Gilroy pair at RotD100
// 0.2 g: D <= 0.2 against b/h 0.6 and 0.8): every depth case at psi is the width case at psi +- 90,
// which slides alike, so the width axis answers for it. The same problem with an acceleration
// limit that never binds (1000 m/s^2: it turns off every demand-ratio shortcut, this one included)
// searches and probes the depth axis itself; the windows agree to mu_tol (the bisections of the
// governing case are the same, their brackets may differ), and so do the sensitivity rows and the
// robust placement in their common window, for fewer simulations.
TEST(Orientations, DepthCasesThatSlideAsTheWidthAxisAreCarriedByIt) {
  const auto dir = testing::records_dir();
  if (!dir) GTEST_SKIP() << "no records folder";
  const GroundMotion a1 = read_peer_at2(*dir / "at2/RSN763_LOMAP_GIL067.AT2");
  const GroundMotion a2 = read_peer_at2(*dir / "at2/RSN763_LOMAP_GIL337.AT2");
  GroundMotion xy = pair_of(a1, a2);
  xy = scaled(xy, 0.2 * kG / rotd100_pga(xy));
  RecommendProblem p = problem_of(make_body({0.6, 1.0, 150.0}), {xy}, 0.005, UpliftCriterion::Safeguard);
  p.depth_body = make_body({0.8, 1.0, 150.0});
  RecommendOptions o = fast_options();
  o.sensitivity = true;  // the carry must hold in every row too
  const Recommendation carried = recommend(p, o);
  ASSERT_TRUE(carried.orientations);
  EXPECT_EQ(carried.orientations->same_as_width, 36);
  p.limits.max_abs_acceleration_mps2 = 1000.0;
  const Recommendation searched = recommend(p, o);
  EXPECT_EQ(searched.orientations->same_as_width, 0);
  EXPECT_EQ(carried.feasible(), searched.feasible());
  EXPECT_TRUE(carried.feasible());
  EXPECT_NEAR(carried.mu_lo, searched.mu_lo, o.mu_tol);
  EXPECT_NEAR(carried.mu_hi, searched.mu_hi, o.mu_tol);
  EXPECT_NEAR(carried.recommended_mu_s, searched.recommended_mu_s, o.mu_tol);
  ASSERT_EQ(carried.sensitivity.size(), searched.sensitivity.size());
  for (std::size_t k = 0; k < carried.sensitivity.size(); ++k) {
    EXPECT_NEAR(carried.sensitivity[k].mu_lo, searched.sensitivity[k].mu_lo, o.mu_tol) << carried.sensitivity[k].input;
    EXPECT_NEAR(carried.sensitivity[k].mu_hi, searched.sensitivity[k].mu_hi, o.mu_tol) << carried.sensitivity[k].input;
  }
  EXPECT_LT(carried.simulations, searched.simulations);
  std::printf("carried: %ld simulations, window %.4f..%.4f; searched: %ld simulations, window %.4f..%.4f\n",
              carried.simulations, carried.mu_lo, carried.mu_hi, searched.simulations, searched.mu_lo, searched.mu_hi);
}

}  // namespace
}  // namespace plinth
