// plinth::recommend against windows known from theory: Shenton's uplift threshold under
// harmonic input (a uniform block cannot lift off while mu_s < b/h) and Newmark's
// rigid-plastic slide under a rectangular pulse; infeasible cases with their reasons; the
// effect of the pad uncertainty; and re-simulation of the recommended value.
#include <gtest/gtest.h>

#include <cmath>

#include "plinth/objects/generators.hpp"
#include "plinth/optimizer/recommend.hpp"

namespace plinth {
namespace {

constexpr double kG = kStandardGravity;

RigidBody block(double width, double height) { return make_body({width, height, 10.0}); }

GroundMotion harmonic(double accel_g, double f_hz, double duration_s) {
  HarmonicSpec h;
  h.frequency_hz = f_hz;
  h.acceleration_amplitude_mps2 = accel_g * kG;
  h.duration_s = duration_s;
  GroundMotion m = make_harmonic(h);
  m.name = "harmonic";
  return m;
}

// A rectangular acceleration pulse A for td seconds (zero outside the record).
GroundMotion rectangle(double accel_g, double td_s) {
  return GroundMotion{"rectangle", {0.0, td_s}, {accel_g * kG, accel_g * kG}, {}};
}

RecommendProblem problem_of(const RigidBody& body, std::vector<GroundMotion> motions, double clearance_m) {
  RecommendProblem p;
  p.body = body;
  p.motions = std::move(motions);
  p.clearance_left_m = p.clearance_right_m = clearance_m;
  return p;
}

RecommendOptions fast_options() {
  RecommendOptions o;
  o.sensitivity = false;
  o.simulation.after_motion_s = 5.0;
  return o;
}

TEST(ShentonBoundary, CorrectedFormIsContinuousAtMuEqualsGamma) {
  // At mu = gamma the rock / slide-rock boundary meets A = gamma (Shenton's triple point),
  // and below it lies under gamma: 4 (1 + gamma^2)(mu - gamma) / den < 0.
  for (double gamma : {0.2, 0.5, 1.0}) {
    EXPECT_NEAR(shenton_slide_rock_boundary(gamma, gamma), gamma, 1e-12);
    EXPECT_LT(shenton_slide_rock_boundary(gamma, 0.5 * gamma), gamma);
    EXPECT_GT(shenton_slide_rock_boundary(gamma, 1.2 * gamma), gamma);
  }
  // The enlarged criterion (eq. 3.2) then predicts uplift iff A > gamma, for every mu.
  for (double mu : {0.05, 0.2, 0.49, 0.51, 0.9}) {
    EXPECT_TRUE(enlarged_criterion_uplift(0.5, mu, 0.51)) << mu;
    EXPECT_FALSE(enlarged_criterion_uplift(0.5, mu, 0.49)) << mu;
  }
}

TEST(Recommend, RockingBoundUnderHarmonicInputIsShentonsThreshold) {
  // b/h = 1/3 under a 0.6 g harmonic: at the high corner mu_s (1 + s) the block lifts off iff
  // that exceeds b/h (rest -> rock, since the demand reaches g b/h before mu_s g); below it
  // slides, and a sliding uniform block cannot lift (friction <= mu_s N < (b/h) N).
  const double gamma = 1.0 / 3.0, s = 0.1;
  RecommendProblem p = problem_of(block(0.2, 0.6), {harmonic(0.6, 2.0, 4.0)}, 1.0);
  p.pad.mu_s_scatter = s;
  const Recommendation r = recommend(p, fast_options());
  ASSERT_TRUE(r.feasible) << r.message;
  // Bracketed to mu_tol = 1e-3 (the reported bound is the passing end).
  EXPECT_NEAR(r.mu_hi, gamma / (1 + s), 1.5e-3);
  EXPECT_LE(r.mu_hi, gamma / (1 + s) + 1e-9);
  EXPECT_EQ(r.upper.motion, 0);
  EXPECT_EQ(r.upper.limit, "uplift");
  EXPECT_TRUE(r.upper.confirmed);
  EXPECT_EQ(r.criterion, "rigid");
}

TEST(Recommend, SlidingBoundFollowsNewmarksRectangularPulse) {
  // Rectangular pulse A for td: slide = (A - mu_k g) A td^2 / (2 mu_k g) (relative sliding
  // during the pulse, then deceleration at mu_k g). slide = c gives
  // mu_k = A^2 td^2 / (g (A td^2 + 2 c)), and the low corner has mu_k = r_min (1 - s) mu.
  const double a = 0.3, td = 0.3, c = 0.05, s = 0.1, r_min = 0.8;
  RecommendProblem p = problem_of(block(0.4, 0.4), {rectangle(a, td)}, c);
  p.pad.mu_s_scatter = s;
  p.pad.mu_k_ratio_min = r_min;
  const double A = a * kG;
  const double mu_k = A * A * td * td / (kG * (A * td * td + 2 * c));
  const double expected = mu_k / (r_min * (1 - s));
  ASSERT_LT(expected * (1 - s), a) << "the low corner must slide at the bound for the test to mean anything";
  const Recommendation r = recommend(p, fast_options());
  ASSERT_TRUE(r.feasible) << r.message;
  EXPECT_NEAR(r.mu_lo, expected, 1.5e-3);
  EXPECT_GE(r.mu_lo, expected - 1e-6);  // the reported bound passes
  EXPECT_EQ(r.lower.limit, "clearance");
  EXPECT_TRUE(r.lower.confirmed);
  // b/h = 1 and A = 0.3 g: it never lifts; the search range closes the window above.
  EXPECT_EQ(r.upper.limit, "search_bound");
  EXPECT_DOUBLE_EQ(r.mu_hi, p.mu_s_max);
  EXPECT_NEAR(r.recommended_mu_s, std::sqrt(r.mu_lo * r.mu_hi), 1e-12);
}

TEST(Recommend, RecommendedValuePassesEveryLimitWhenResimulated) {
  RecommendProblem p = problem_of(block(0.2, 0.5), {harmonic(0.5, 2.0, 4.0), rectangle(0.35, 0.4)}, 0.15);
  p.limits.max_abs_acceleration_mps2 = 0.5 * kG;
  const Recommendation r = recommend(p, fast_options());
  ASSERT_TRUE(r.feasible) << r.message;
  ASSERT_EQ(r.per_motion.size(), 2u);
  for (const auto& m : r.per_motion) {
    EXPECT_TRUE(m.at_reference.passes) << m.name;
    EXPECT_LE(m.at_reference.max_slide_m, 0.15) << m.name;
    EXPECT_EQ(m.at_reference.max_theta_over_alpha, 0.0) << m.name;
    EXPECT_LE(m.at_reference.peak_abs_acceleration_mps2, 0.5 * kG) << m.name;
  }
  EXPECT_TRUE(r.upper.confirmed);
  EXPECT_TRUE(r.lower.confirmed);
  EXPECT_GT(r.margin_upper, 0.0);
  EXPECT_GT(r.margin_lower, 0.0);
  EXPECT_GT(r.simulations, 10);
}

TEST(Recommend, WindowShrinksAsThePadScatterGrows) {
  double prev_lo = 0.0, prev_hi = 10.0;
  for (double s : {0.0, 0.1, 0.2}) {
    RecommendProblem p = problem_of(block(0.2, 0.5), {harmonic(0.5, 2.0, 4.0)}, 0.1);
    p.pad.mu_s_scatter = s;
    const Recommendation r = recommend(p, fast_options());
    ASSERT_TRUE(r.feasible) << "scatter " << s << ": " << r.message;
    // The rocking bound is exactly (b/h) / (1 + s); the slide bound rises with 1 / (1 - s).
    EXPECT_NEAR(r.mu_hi, 0.4 / (1 + s), 1.5e-3) << s;
    EXPECT_LT(r.mu_hi, prev_hi) << s;
    EXPECT_GT(r.mu_lo, prev_lo) << s;
    prev_lo = r.mu_lo;
    prev_hi = r.mu_hi;
  }
}

TEST(Recommend, InfeasibleWhenTheSlideAtTheRockingBoundExceedsTheClearance) {
  // b/h = 0.2 under a long 0.5 g, 1 Hz harmonic: below mu_s ~ 0.18 it slides metres, above it
  // rocks. The reason names the limits; the clearance it would need is the slide at the best
  // friction, and with that clearance (plus 5 %) the window opens.
  RecommendProblem p = problem_of(block(0.1, 0.5), {harmonic(0.5, 1.0, 6.0)}, 0.01);
  p.base_plate = BasePlate{0.05, 0.3, 0.0};
  const Recommendation r = recommend(p, fast_options());
  ASSERT_FALSE(r.feasible);
  EXPECT_EQ(r.termination, RecommendTermination::Infeasible);
  EXPECT_NE(r.reason.find("clearance"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("harmonic"), std::string::npos) << r.reason;
  ASSERT_TRUE(r.clearance_needed_m.has_value());
  ASSERT_TRUE(r.best_mu_s.has_value());
  EXPECT_NEAR(*r.best_mu_s, 0.2 / 1.1, 1.5e-3);
  EXPECT_GT(*r.clearance_needed_m, 0.01);
  ASSERT_TRUE(r.base_plate_half_width_m.has_value());
  EXPECT_GT(*r.base_plate_half_width_m, 0.05);

  RecommendProblem wider = p;
  wider.clearance_left_m = wider.clearance_right_m = *r.clearance_needed_m * 1.05;
  EXPECT_TRUE(recommend(wider, fast_options()).feasible);
  RecommendProblem plated = p;
  plated.body = on_base_plate(p.body, *r.base_plate_half_width_m + 2e-3);
  EXPECT_TRUE(recommend(plated, fast_options()).feasible);
}

TEST(Recommend, EnlargedCriterionClosesTheWindowAndNeedsAPlateOfHalfWidthAh) {
  // Under eq. 3.2 a harmonic of A = 0.5 g lifts a block of b/h = 0.4 at any friction, although
  // the rigid model finds a window; the plate that opens it has b_p = A h.
  RecommendProblem p = problem_of(block(0.2, 0.5), {harmonic(0.5, 2.0, 4.0)}, 0.5);
  p.harmonic = {true};
  const Recommendation rigid = recommend(p, fast_options());
  ASSERT_TRUE(rigid.feasible);
  ASSERT_TRUE(rigid.per_motion[0].enlarged_uplift.has_value());
  EXPECT_TRUE(*rigid.per_motion[0].enlarged_uplift);
  ASSERT_TRUE(rigid.per_motion[0].criteria_agree.has_value());
  EXPECT_FALSE(*rigid.per_motion[0].criteria_agree);  // rigid: no uplift at the recommendation
  EXPECT_EQ(rigid.criterion, "rigid");

  p.limits.enlarged_slide_rock = true;
  p.base_plate = BasePlate{0.1, 0.4, 0.0};
  const Recommendation r = recommend(p, fast_options());
  ASSERT_FALSE(r.feasible);
  EXPECT_EQ(r.criterion, "enlarged_slide_rock");
  EXPECT_NE(r.reason.find("enlarged_slide_rock"), std::string::npos) << r.reason;
  ASSERT_TRUE(r.base_plate_half_width_m.has_value());
  // The pga of the sampled harmonic is within 0.1 % of 0.5 g; the search tolerance is 1 mm.
  EXPECT_NEAR(*r.base_plate_half_width_m, 0.5 * 0.25, 1.5e-3);
}

TEST(Recommend, RequiredFractionLetsTheWorstMotionFail) {
  // Two motions; the long pulse alone needs a high friction. With half of them required the
  // window extends down to the short pulse's own bound.
  RecommendProblem p = problem_of(block(0.4, 0.4), {rectangle(0.3, 0.3), rectangle(0.3, 0.6)}, 0.05);
  const Recommendation all = recommend(p, fast_options());
  p.required_fraction = 0.5;
  const Recommendation half = recommend(p, fast_options());
  ASSERT_TRUE(all.feasible);
  ASSERT_TRUE(half.feasible);
  EXPECT_EQ(all.lower.motion, 1);
  EXPECT_EQ(half.lower.motion, 0);
  EXPECT_LT(half.mu_lo, all.mu_lo);
  EXPECT_EQ(half.required_motions, 1);
}

TEST(Recommend, CataloguePadsInsideTheWindowAreListed) {
  RecommendProblem p = problem_of(block(0.2, 0.5), {harmonic(0.5, 2.0, 4.0)}, 0.1);
  p.catalogue = {{"inside", 0.30, 0.33, "test"}, {"straddles", 0.2, 0.5, "test"}, {"too_high", 0.6, 0.7, "test"}};
  const Recommendation r = recommend(p, fast_options());
  ASSERT_TRUE(r.feasible) << r.message;
  ASSERT_LT(r.mu_lo, 0.30);
  ASSERT_EQ(r.pads.size(), 1u);
  EXPECT_EQ(r.pads[0].name, "inside");
}

TEST(Recommend, SensitivityMovesTheRockingBoundWithTheAspectRatio) {
  RecommendProblem p = problem_of(block(0.2, 0.5), {harmonic(0.5, 2.0, 4.0)}, 0.1);
  RecommendOptions o = fast_options();
  o.sensitivity = true;
  const Recommendation r = recommend(p, o);
  ASSERT_TRUE(r.feasible);
  ASSERT_EQ(r.sensitivity.size(), 10u);
  for (const auto& row : r.sensitivity) {
    if (row.input == "aspect_ratio") {
      // mu_hi = (b/h)(1 + d) / (1 + s)
      EXPECT_NEAR(row.mu_hi, 0.4 * (1 + row.change) / 1.1, 1.5e-3) << row.change;
    }
    if (row.input == "size") {
      EXPECT_NEAR(row.mu_hi, r.mu_hi, 1.5e-3);  // b/h unchanged
    }
    if (row.input == "clearance") {
      // More room, lower friction needed.
      if (row.change > 0) {
        EXPECT_LT(row.mu_lo, r.mu_lo);
      } else {
        EXPECT_GT(row.mu_lo, r.mu_lo);
      }
    }
  }
}

TEST(Recommend, PolishByBisectionAgreesWithNlopt) {
  RecommendProblem p = problem_of(block(0.4, 0.4), {rectangle(0.3, 0.3)}, 0.05);
  RecommendOptions o = fast_options();
  const Recommendation direct = recommend(p, o);
  o.polish = BoundPolish::Bisection;
  const Recommendation bisect = recommend(p, o);
  EXPECT_NEAR(direct.mu_lo, bisect.mu_lo, 1e-3);
}

TEST(Recommend, InvalidProblemsThrowNamingTheField) {
  RecommendProblem p = problem_of(block(0.2, 0.5), {harmonic(0.5, 2.0, 1.0)}, 0.1);
  p.pad.mu_k_ratio_max = 1.2;
  try {
    (void)recommend(p);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pad.mu_k_ratio"), std::string::npos) << e.what();
  }
  p = problem_of(block(0.2, 0.5), {}, 0.1);
  EXPECT_THROW((void)recommend(p), std::invalid_argument);
}

}  // namespace
}  // namespace plinth
