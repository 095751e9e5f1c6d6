// plinth::recommend against windows known from theory: Shenton's uplift threshold under
// harmonic input (a uniform block cannot lift off while mu_s < b/h) and Newmark's
// rigid-plastic slide under a rectangular pulse; infeasible cases with their reasons; the
// effect of the pad uncertainty; and re-simulation of the recommended value.
#include <gtest/gtest.h>

#include <cmath>

#include "plinth/objects/generators.hpp"
#include "plinth/optimizer/recommend.hpp"
#include "recommend_cases.hpp"
#include "plinth/solver/simulate.hpp"

namespace plinth {
namespace {

constexpr double kG = kStandardGravity;

RigidBody block(double width, double height) { return make_body({width, height, 10.0}); }

GroundMotion harmonic(double accel_g, double f_hz, double duration_s) { return testing::harmonic_g(accel_g, f_hz, duration_s); }

// A rectangular acceleration pulse A for td seconds (zero outside the record).
GroundMotion rectangle(double accel_g, double td_s) {
  return GroundMotion{"rectangle", {0.0, td_s}, {accel_g * kG, accel_g * kG}, {}};
}

// Newmark's rigid-plastic slide under a rectangular pulse A for td, solved for the nominal mu_s
// whose low corner (mu_k = r_min (1 - s) mu) slides exactly c:
// c = (A - mu_k g) A td^2 / (2 mu_k g)  =>  mu_k = A^2 td^2 / (g (A td^2 + 2 c)).
double newmark_mu_lo(double accel_g, double td_s, double c_m, double s, double r_min) {
  const double A = accel_g * kStandardGravity;
  const double mu_k = A * A * td_s * td_s / (kStandardGravity * (A * td_s * td_s + 2 * c_m));
  return mu_k / (r_min * (1 - s));
}

// The rigid criterion: these tests check the rigid model's windows against theory.
RecommendProblem problem_of(const RigidBody& body, std::vector<GroundMotion> motions, double clearance_m) {
  RecommendProblem p;
  p.criterion = UpliftCriterion::Rigid;
  p.pad.mu_s_scatter = 0.10;  // these tests were derived with a 10 % pad scatter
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
  ASSERT_TRUE(r.feasible());
  // Bracketed to mu_tol = 1e-3 (the reported bound is the passing end).
  EXPECT_NEAR(r.mu_hi, gamma / (1 + s), 1.5e-3);
  EXPECT_LE(r.mu_hi, gamma / (1 + s) + 1e-9);
  EXPECT_EQ(r.upper.motion, 0);
  EXPECT_EQ(r.upper.limit, Limit::Uplift);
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
  const double expected = newmark_mu_lo(a, td, c, s, r_min);
  ASSERT_LT(expected * (1 - s), a) << "the low corner must slide at the bound for the test to mean anything";
  const Recommendation r = recommend(p, fast_options());
  ASSERT_TRUE(r.feasible());
  EXPECT_NEAR(r.mu_lo, expected, 1.5e-3);
  EXPECT_GE(r.mu_lo, expected - 1e-6);  // the reported bound passes
  EXPECT_EQ(r.lower.limit, Limit::Clearance);
  EXPECT_TRUE(r.lower.confirmed);
  // b/h = 1 and A = 0.3 g: it never lifts; the search range closes the window above.
  EXPECT_EQ(r.upper.limit, Limit::SearchBound);
  EXPECT_DOUBLE_EQ(r.mu_hi, p.mu_s_max);
  // Nothing caps it above: the lowest friction with the uncapped margin (20 %) above mu_lo, not
  // the geometric mean with the search bound.
  EXPECT_EQ(r.placement, "lowest_with_margin");
  EXPECT_NEAR(r.recommended_mu_s, r.mu_lo / (1 - RecommendOptions{}.uncapped_lower_margin), 1e-12);
}

TEST(Recommend, RecommendedValuePassesEveryLimitWhenResimulated) {
  RecommendProblem p = problem_of(block(0.2, 0.5), {harmonic(0.5, 2.0, 4.0), rectangle(0.35, 0.4)}, 0.15);
  p.limits.max_abs_acceleration_mps2 = 0.5 * kG;
  const Recommendation r = recommend(p, fast_options());
  ASSERT_TRUE(r.feasible());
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
    ASSERT_TRUE(r.feasible()) << "scatter " << s << ": ";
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
  // No base_plate in the problem: the plate that would open it is searched up to 5 x 0.05 m.
  RecommendProblem p = problem_of(block(0.1, 0.5), {harmonic(0.5, 1.0, 6.0)}, 0.01);
  const Recommendation r = recommend(p, fast_options());
  ASSERT_FALSE(r.feasible());
  EXPECT_EQ(r.termination, RecommendTermination::Infeasible);
  // The diagnosis names the limits: the harmonic slides past the clearance at the best friction.
  EXPECT_EQ(r.diagnosis.closure, Closure::Clearance);
  EXPECT_EQ(r.diagnosis.lower.motion, 0);
  EXPECT_GT(r.diagnosis.slide_m, r.diagnosis.clearance_m);
  EXPECT_EQ(r.diagnosis.mu_s, *r.best_mu_s);
  ASSERT_TRUE(r.clearance_needed_m.has_value());
  ASSERT_TRUE(r.best_mu_s.has_value());
  EXPECT_NEAR(*r.best_mu_s, 0.2 / 1.1, 1.5e-3);
  EXPECT_GT(*r.clearance_needed_m, 0.01);
  ASSERT_TRUE(r.base_plate_half_width_m.has_value());
  EXPECT_GT(*r.base_plate_half_width_m, 0.05);

  RecommendProblem wider = p;
  wider.clearance_left_m = wider.clearance_right_m = *r.clearance_needed_m * 1.05;
  EXPECT_TRUE(recommend(wider, fast_options()).feasible());
  RecommendProblem plated = p;
  plated.body = on_base_plate(p.body, *r.base_plate_half_width_m + 2e-3);
  EXPECT_TRUE(recommend(plated, fast_options()).feasible());
}

TEST(Recommend, EnlargedCriterionClosesTheWindowAndNeedsAPlateOfHalfWidthAh) {
  // Under eq. 3.2 a harmonic of A = 0.5 g lifts a block of b/h = 0.4 at any friction, although
  // the rigid model finds a window; the plate that opens it has b_p = A h.
  RecommendProblem p = problem_of(block(0.2, 0.5), {harmonic(0.5, 2.0, 4.0)}, 0.5);
  p.harmonic = {true};
  const Recommendation rigid = recommend(p, fast_options());
  ASSERT_TRUE(rigid.feasible());
  ASSERT_TRUE(rigid.per_motion[0].enlarged_uplift.has_value());
  EXPECT_TRUE(*rigid.per_motion[0].enlarged_uplift);
  ASSERT_TRUE(rigid.per_motion[0].criteria_agree.has_value());
  EXPECT_FALSE(*rigid.per_motion[0].criteria_agree);  // rigid: no uplift at the recommendation
  EXPECT_EQ(rigid.criterion, "rigid");

  p.limits.enlarged_slide_rock = true;
  const Recommendation r = recommend(p, fast_options());
  ASSERT_FALSE(r.feasible());
  EXPECT_EQ(r.criterion, "enlarged_slide_rock");
  EXPECT_EQ(r.diagnosis.upper.motion, 0);
  EXPECT_EQ(r.diagnosis.upper_limit, Limit::EnlargedSlideRock);
  ASSERT_TRUE(r.base_plate_half_width_m.has_value());
  // The pga of the sampled harmonic is within 0.1 % of 0.5 g; the search tolerance is 1 mm.
  EXPECT_NEAR(*r.base_plate_half_width_m, 0.5 * 0.25, 1.5e-3);

  // With the plate as a design variable the same width is chosen: narrower plates have no window,
  // wider ones the same (b/h > A: it cannot lift, mu_hi = mu_s_max), and ties go to the narrower.
  p.base_plate = BasePlate{0.1, 0.4, 0.0};
  const Recommendation plated = recommend(p, fast_options());
  ASSERT_TRUE(plated.feasible());
  ASSERT_TRUE(plated.base_plate.has_value());
  EXPECT_NEAR(plated.base_plate->half_width_m, 0.5 * 0.25, 2e-3);
  EXPECT_GT(plated.base_plate->half_width_m, std::min(p.body.half_width_left_m, p.body.half_width_right_m));
  EXPECT_FALSE(*plated.per_motion[0].enlarged_uplift);  // on the plate b/h > A
  EXPECT_TRUE(plated.base_plate->set_by_enlarged_criterion);
  EXPECT_EQ(plated.criterion, "enlarged_slide_rock");  // the plate width rests on eq. 3.2
}

TEST(Recommend, OneSidedPulseIsCheckedAgainstTheClearanceOnItsOwnSide) {
  // A rectangular pulse of +A pushes the base to +x: the block lags, x'' = -A + mu_k g < 0, so it
  // slides to the left only and stops there (Newmark). mu_lo must follow the left clearance and
  // ignore the right one, whichever is smaller; the solver's per-direction extremes are exact.
  const double a = 0.3, td = 0.3, s = 0.1, r_min = 0.8, near = 0.04, far = 0.12;
  double mu_lo_left_near = 0.0, mu_lo_left_far = 0.0;
  for (const bool left_small : {true, false}) {
    RecommendProblem p = problem_of(block(0.4, 0.4), {rectangle(a, td)}, 0.0);
    p.clearance_left_m = left_small ? near : far;
    p.clearance_right_m = left_small ? far : near;
    p.pad.mu_s_scatter = s;
    p.pad.mu_k_ratio_min = r_min;
    const double expected = newmark_mu_lo(a, td, p.clearance_left_m, s, r_min);
    ASSERT_LT(expected * (1 - s), a) << "the low corner must slide at the bound";
    const Recommendation r = recommend(p, fast_options());
    ASSERT_TRUE(r.feasible());
    (left_small ? mu_lo_left_near : mu_lo_left_far) = r.mu_lo;
    // Bracketed to mu_tol = 1e-3, the passing end reported.
    EXPECT_NEAR(r.mu_lo, expected, 1.5e-3) << left_small;
    EXPECT_GE(r.mu_lo, expected - 1e-6) << left_small;
    EXPECT_EQ(r.lower.limit, Limit::Clearance);
    EXPECT_TRUE(r.lower.confirmed);
    // At the low corner of mu_lo it slides (just under) the left clearance and never to the right:
    // d slide / d mu_k = -A^2 td^2 / (2 mu_k^2 g) ~ -0.75 m, times the bracket 0.8 mu_tol: 1.5 mm.
    SimulationOptions so;
    so.after_motion_s = 5.0;
    const double mu_s = r.mu_lo * (1 - s);
    const SimulationResult lo = simulate(p.body, Surface{mu_s, r_min * mu_s, {}}, p.motions[0], so);
    EXPECT_EQ(lo.max_slide_right, 0.0) << left_small;
    EXPECT_LE(lo.max_slide_left, p.clearance_left_m) << left_small;
    EXPECT_NEAR(lo.max_slide_left, p.clearance_left_m, 1.5e-3) << left_small;
  }
  // The side that matters moves the answer as the closed form says: 0.320 (4 cm) vs 0.219 (12 cm).
  EXPECT_GT(mu_lo_left_near - mu_lo_left_far, 0.09);
}

// The plate problem with a known answer: a b/h = 0.2 block (h = 0.5 m) under a 0.3 g rectangular
// pulse with 15 cm of clearance. mu_lo is Newmark's (independent of the plate: it slides flat).
// On a plate of half-width b_p < A h the step lands in Shenton's slide-rock region (A > A_sr), where
// the block turns only when the kinetic friction moment beats the restoring one, mu_k > b_p / h
// (docs/physics.md): at the high corner mu_hi = (b_p / h) / (r_max (1 + s)); from b_p = A h = 0.15 m
// on it cannot lift at all and mu_hi = mu_s_max = 1. The window (at least mu_tol wide) opens at
// b_f = h r_max (1 + s) (mu_lo + mu_tol) = 0.1026 m.
struct PlateCase {
  double a = 0.3, td = 0.3, c = 0.15, s = 0.1, r_min = 0.8, r_max = 0.95, h = 0.5;
  RecommendProblem problem(double cost_weight) const {
    RecommendProblem p = problem_of(block(0.2, 2 * h), {rectangle(a, td)}, c);
    p.pad.mu_s_scatter = s;
    p.pad.mu_k_ratio_min = r_min;
    p.base_plate = BasePlate{0.1, 0.3, cost_weight};
    return p;
  }
  double mu_lo() const { return newmark_mu_lo(a, td, c, s, r_min); }
  double narrowest() const { return h * r_max * (1 + s) * (mu_lo() + 1e-3); }
};

TEST(RecommendBasePlate, WithoutCostTheWidestUsefulPlateIsChosen) {
  const PlateCase pc;
  ASSERT_LT(pc.narrowest(), pc.a * pc.h - 0.03);  // the two answers must be apart to mean anything
  const Recommendation bare = recommend([&] { auto p = pc.problem(0.0); p.base_plate.reset(); return p; }(),
                                        fast_options());
  ASSERT_FALSE(bare.feasible()) << "mu_hi = 0.2 / (0.95 x 1.1) < mu_lo = " << pc.mu_lo();
  const Recommendation r = recommend(pc.problem(0.0), fast_options());
  ASSERT_TRUE(r.feasible());
  ASSERT_TRUE(r.base_plate.has_value());
  const PlateDesign& d = *r.base_plate;
  // The margin jumps at b_p = A h and is flat beyond: the narrowest plate on the plateau, to
  // base_plate_tol (1 mm) plus the bisection of the jump.
  EXPECT_NEAR(d.half_width_m, pc.a * pc.h, 2.5e-3);
  EXPECT_GT(d.half_width_m, d.narrowest_feasible_half_width_m + 0.03);
  // b_f to base_plate_tol (1 mm) plus h r_max (1 + s) x 2 mu_tol from the two bracketed bounds.
  EXPECT_NEAR(d.narrowest_feasible_half_width_m, pc.narrowest(), 2e-3);
  EXPECT_EQ(r.upper.limit, Limit::SearchBound);
  EXPECT_NEAR(r.mu_lo, pc.mu_lo(), 1.5e-3);
  EXPECT_NEAR(d.margin, 1 - std::sqrt(r.mu_lo / r.mu_hi), 1e-12);
  EXPECT_DOUBLE_EQ(d.cost, 0.0);
  EXPECT_DOUBLE_EQ(d.objective, d.margin);
  ASSERT_TRUE(r.base_plate_half_width_m.has_value());
  EXPECT_DOUBLE_EQ(*r.base_plate_half_width_m, d.half_width_m);
}

TEST(RecommendBasePlate, CostlyPlateIsTheNarrowestThatOpensTheWindow) {
  const PlateCase pc;
  const Recommendation r = recommend(pc.problem(10.0), fast_options());
  ASSERT_TRUE(r.feasible());
  ASSERT_TRUE(r.base_plate.has_value());
  const PlateDesign& d = *r.base_plate;
  // b_f to base_plate_tol (1 mm) plus h r_max (1 + s) x 2 mu_tol from the two bracketed bounds.
  EXPECT_NEAR(d.half_width_m, pc.narrowest(), 2e-3);
  EXPECT_NEAR(d.half_width_m, d.narrowest_feasible_half_width_m, 1e-12);
  EXPECT_NEAR(d.normalised_width, (d.half_width_m - 0.1) / 0.2, 1e-12);
  EXPECT_NEAR(d.objective, d.margin - 10.0 * d.normalised_width, 1e-12);
  EXPECT_EQ(r.upper.limit, Limit::Uplift);

  // Re-simulated on the chosen plate at the recommended mu_s, both corners, no early exit:
  // no uplift at the high one, the slide within the clearance at the low one.
  const RigidBody body = on_base_plate(block(0.2, 2 * pc.h), d.half_width_m);
  const double mu = r.recommended_mu_s;
  SimulationOptions so;
  so.after_motion_s = 5.0;
  const SimulationResult hi =
      simulate(body, Surface{mu * (1 + pc.s), pc.r_max * mu * (1 + pc.s), {}}, rectangle(pc.a, pc.td), so);
  const SimulationResult lo =
      simulate(body, Surface{mu * (1 - pc.s), pc.r_min * mu * (1 - pc.s), {}}, rectangle(pc.a, pc.td), so);
  EXPECT_TRUE(std::isnan(hi.first_uplift_time_s));
  EXPECT_EQ(hi.max_theta_over_alpha, 0.0);
  EXPECT_LE(lo.max_abs_slide, pc.c);
  for (const auto& m : r.per_motion) EXPECT_TRUE(m.at_reference.passes) << m.name;
}

TEST(RecommendBasePlate, SensitivityVariesTheObjectNotThePlate) {
  // On the narrowest plate the rock bound is quasi-static, mu_hi = (b_p / h) / (r (1 + s)) with
  // the plate's b_p, and mu_lo is Newmark's (no geometry). Widening the object by +-10 % inside
  // the fixed, massless plate changes neither; a 10 % smaller object (h x 0.9 on the same plate)
  // divides mu_hi by 0.9. Both to 2 mu_tol (two bracketed bounds).
  // The object is 0.16 m wide here (half-width 0.08), so that +10 % stays inside the plate.
  const PlateCase pc;
  RecommendOptions o = fast_options();
  o.sensitivity = true;
  RecommendProblem p = pc.problem(10.0);
  p.body = block(0.16, 2 * pc.h);
  const Recommendation r = recommend(p, o);
  ASSERT_TRUE(r.feasible());
  ASSERT_TRUE(r.base_plate.has_value());
  ASSERT_LT(0.08 * 1.1, r.base_plate->half_width_m) << "the widened object must stay inside the plate";
  int checked = 0;
  for (const SensitivityRow& row : r.sensitivity) {
    if (row.input == "aspect_ratio") {
      EXPECT_NEAR(row.mu_hi, r.mu_hi, 2e-3) << "change " << row.change;
      EXPECT_NEAR(row.mu_lo, r.mu_lo, 2e-3) << "change " << row.change;
      ++checked;
    }
    if (row.input == "size") {
      // 10 % smaller: mu_hi / 0.9. 10 % larger: mu_hi / 1.1 = 0.179 falls below mu_lo = 0.196
      // (this plate was chosen to just open the window), so the window closes.
      if (row.change < 0) {
        EXPECT_NEAR(row.mu_hi, r.mu_hi / (1 + row.change), 2e-3);
      } else {
        EXPECT_FALSE(row.feasible);
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 4);
}

TEST(RecommendBasePlate, AModerateCostStillBuysTheJumpInMargin) {
  // J is not unimodal here: from b_f it falls (the margin 1 - sqrt(mu_lo r_max (1 + s) h / b_p)
  // rises at 4.9 per m, slower than the cost w / 0.2 m), then jumps at b_p = A h = 0.15 m to
  // 1 - sqrt(mu_lo) = 0.558. J(0.15) = 0.558 - 0.25 w against J(b_f) ~ 0.002 - 0.013 w: the jump
  // wins below w ~ 2.35, the narrowest plate above it. w = 2 and 2.7 are well clear of that.
  const PlateCase pc;
  const Recommendation jump = recommend(pc.problem(2.0), fast_options());
  ASSERT_TRUE(jump.base_plate.has_value());
  EXPECT_NEAR(jump.base_plate->half_width_m, pc.a * pc.h, 2.5e-3);
  EXPECT_EQ(jump.upper.limit, Limit::SearchBound);
  const Recommendation edge = recommend(pc.problem(2.7), fast_options());
  ASSERT_TRUE(edge.base_plate.has_value());
  EXPECT_NEAR(edge.base_plate->half_width_m, pc.narrowest(), 2e-3);
  EXPECT_EQ(edge.upper.limit, Limit::Uplift);
}

TEST(RecommendBasePlate, NoPlateInRangeStaysInfeasibleAndSaysSo) {
  PlateCase pc;
  RecommendProblem p = pc.problem(0.0);
  p.base_plate = BasePlate{0.1, 0.101, 0.0};  // all narrower than b_f = 0.1026 m
  const Recommendation r = recommend(p, fast_options());
  EXPECT_FALSE(r.feasible());
  EXPECT_FALSE(r.base_plate.has_value());
  EXPECT_FALSE(r.base_plate_half_width_m.has_value());
  ASSERT_FALSE(r.diagnosis.remedies.empty());
  EXPECT_EQ(r.diagnosis.remedies.back().kind, RemedyKind::NoBasePlate);
  EXPECT_EQ(r.diagnosis.remedies.back().half_width_m, 0.101);  // the spec's bound, as given
}

TEST(EnlargedCriterion, DownwardVerticalMotionLowersTheHorizontalThreshold) {
  // Eq. 3.2 with the apparent gravity g + a_v: uplift iff max |a_h| / (g + a_v) > b/h. A downward
  // base acceleration a_v = -c g (a_h / A)^2, largest at every peak of |a_h| (the demand
  // A s / (g (1 - c s^2)), s = |sin|, grows with s), lowers the threshold on A from g b/h to
  // (1 - c) g b/h. b/h = 0.4, c = 0.2: 0.32 g instead of 0.4 g.
  const double gamma = 0.4, c = 0.2;
  auto with_vertical = [&](GroundMotion m, double amp_g) {
    m.accel_v_mps2.resize(m.accel_h_mps2.size());
    for (std::size_t k = 0; k < m.size(); ++k) {
      const double r = m.accel_h_mps2[k] / (amp_g * kG);
      m.accel_v_mps2[k] = -c * kG * r * r;
    }
    return m;
  };
  // The ratio's maximum is at a sample (it is monotone on each linear segment); the sample nearest
  // the sine peak is within (w dt / 2)^2 / 2 ~ 5e-4 of it, which the demand doubles: 2e-3.
  const GroundMotion m0 = harmonic(0.3, 2.0, 3.0);
  EXPECT_NEAR(peak_demand_ratio(with_vertical(m0, 0.3)), 0.3 / (1 - c), 2e-3 * 0.3 / (1 - c));
  EXPECT_NEAR(peak_demand_ratio(m0), 0.3, 1e-3 * 0.3);

  for (const double factor : {0.95, 1.05}) {
    const double amp = factor * (1 - c) * gamma;  // around the vertical threshold, 0.32 g
    const GroundMotion flat = harmonic(amp, 2.0, 3.0);
    RecommendProblem p = problem_of(block(0.2, 0.5), {flat, with_vertical(flat, amp)}, 0.5);
    p.harmonic = {true, true};
    const Recommendation r = recommend(p, fast_options());
    ASSERT_EQ(r.per_motion.size(), 2u);
    // Without the vertical channel: 0.30 g and 0.34 g are both below b/h = 0.4.
    EXPECT_FALSE(*r.per_motion[0].enlarged_uplift) << factor;
    EXPECT_EQ(*r.per_motion[1].enlarged_uplift, factor > 1) << factor;
    EXPECT_NEAR(r.per_motion[1].demand_ratio, amp / (1 - c), 2e-3 * amp) << factor;
  }
  // Used as a criterion it closes the window for the vertical motion above 0.32 g.
  const double amp = 1.05 * (1 - c) * gamma;
  RecommendProblem p = problem_of(block(0.2, 0.5), {with_vertical(harmonic(amp, 2.0, 3.0), amp)}, 0.5);
  p.harmonic = {true};
  p.limits.enlarged_slide_rock = true;
  const Recommendation r = recommend(p, fast_options());
  EXPECT_FALSE(r.feasible());
  EXPECT_EQ(r.criterion, "enlarged_slide_rock");
  EXPECT_EQ(r.upper.limit, Limit::EnlargedSlideRock);
}

TEST(Recommend, ClearanceNeededWithAFractionRequiredCountsWholeMotions) {
  // Mirror-image steps +-0.3 g under a b/h = 0.2 block: one slides only left, the other only
  // right, by the same Newmark distance. With 1 of 2 required and 5 cm of room the window is
  // empty (it rocks above mu_s = 0.2 / (0.95 x 1.1) under the step, slides ~0.16 m below); one motion
  // may fail, but the other still needs its whole slide on its side: per-side order statistics
  // would wrongly give 0 (each side's second-largest slide).
  GroundMotion minus = rectangle(-0.3, 0.3);
  minus.name = "minus";
  RecommendProblem p = problem_of(block(0.1, 0.5), {rectangle(0.3, 0.3), minus}, 0.05);
  p.required_fraction = 0.5;
  const Recommendation r = recommend(p, fast_options());
  ASSERT_FALSE(r.feasible());
  ASSERT_TRUE(r.best_mu_s.has_value());
  ASSERT_TRUE(r.clearance_needed_m.has_value());
  // Newmark at the low corner of best_mu_s: mu_k = 0.8 x 0.9 x best.
  const double A = 0.3 * kG, mu_k = 0.8 * 0.9 * *r.best_mu_s, td = 0.3;
  const double slide = (A - mu_k * kG) * A * td * td / (2 * mu_k * kG);
  EXPECT_NEAR(*r.clearance_needed_m, slide, 1e-6 + 1e-3 * slide);  // event location, 0.1 %
  // Per side: the motion allowed to fail is excluded whole, so one side needs nothing.
  EXPECT_EQ(std::min(*r.clearance_needed_left_m, *r.clearance_needed_right_m), 0.0);
  RecommendProblem wider = p;
  wider.clearance_left_m = wider.clearance_right_m = *r.clearance_needed_m * 1.05;
  EXPECT_TRUE(recommend(wider, fast_options()).feasible());
}

TEST(Recommend, RequiredFractionLetsTheWorstMotionFail) {
  // Two motions; the long pulse alone needs a high friction. With half of them required the
  // window extends down to the short pulse's own bound.
  RecommendProblem p = problem_of(block(0.4, 0.4), {rectangle(0.3, 0.3), rectangle(0.3, 0.6)}, 0.05);
  const Recommendation all = recommend(p, fast_options());
  p.required_fraction = 0.5;
  const Recommendation half = recommend(p, fast_options());
  ASSERT_TRUE(all.feasible());
  ASSERT_TRUE(half.feasible());
  EXPECT_EQ(all.lower.motion, 1);
  EXPECT_EQ(half.lower.motion, 0);
  EXPECT_LT(half.mu_lo, all.mu_lo);
  EXPECT_EQ(half.required_motions, 1);
}

TEST(Recommend, CataloguePadsInsideTheWindowAreListed) {
  RecommendProblem p = problem_of(block(0.2, 0.5), {harmonic(0.5, 2.0, 4.0)}, 0.1);
  p.catalogue = {{"inside", 0.30, 0.33, "test"}, {"straddles", 0.2, 0.5, "test"}, {"too_high", 0.6, 0.7, "test"}};
  const Recommendation r = recommend(p, fast_options());
  ASSERT_TRUE(r.feasible());
  ASSERT_LT(r.mu_lo, 0.30);
  ASSERT_EQ(r.pads.size(), 1u);
  EXPECT_EQ(r.pads[0].name, "inside");
}

TEST(Recommend, SensitivityMovesTheRockingBoundWithTheAspectRatio) {
  RecommendProblem p = problem_of(block(0.2, 0.5), {harmonic(0.5, 2.0, 4.0)}, 0.1);
  RecommendOptions o = fast_options();
  o.sensitivity = true;
  const Recommendation r = recommend(p, o);
  ASSERT_TRUE(r.feasible());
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
