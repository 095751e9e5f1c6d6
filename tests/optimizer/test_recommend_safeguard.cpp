// The safeguard criterion of plinth::recommend (docs/recommend.md "Criteria"): a motion of demand
// ratio D = max |a_h| / (g + a_v) above b_eff / (FS h) lifts the object at any friction; the
// plate that passes it is (FS D h + loss) / (1 - fraction); the recommendation does not move with
// the search range; the sensitivity rows it fails are named; every warning code has a spec that
// produces it and one that does not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "plinth/objects/generators.hpp"
#include "plinth/objects/motion_readers.hpp"
#include "plinth/optimizer/recommend.hpp"
#include "recommend_cases.hpp"
#include "plinth/solver/simulate.hpp"
#include "test_support.hpp"

namespace plinth {
namespace {

constexpr double kG = kStandardGravity;

// b/h = 0.4 (b = 0.1 m, h = 0.25 m): the safeguard limit with FS 1.3 is 0.4 / 1.3 = 0.3077.
RigidBody block() { return make_body({0.2, 0.5, 10.0}); }
constexpr double kLimit = 0.4 / 1.3;

GroundMotion harmonic(double accel_g, double duration_s = 3.0) { return testing::harmonic_g(accel_g, 2.0, duration_s); }

// Scaled so that its demand ratio is exactly d (no vertical channel: D = PGA / g).
GroundMotion with_demand(GroundMotion m, double d) {
  const double d0 = peak_demand_ratio(m);
  return scaled(std::move(m), d / d0);
}

RecommendProblem problem_of(std::vector<GroundMotion> motions, double clearance_m = 0.5) {
  RecommendProblem p;
  p.body = block();
  p.motions = std::move(motions);
  p.clearance_left_m = p.clearance_right_m = clearance_m;
  p.pad.mu_s_scatter = 0.1;
  return p;  // criterion: the default, safeguard with FS 1.3
}

RecommendOptions fast_options() {
  RecommendOptions o;
  o.sensitivity = false;
  o.simulation.after_motion_s = 2.0;
  return o;
}

bool has_warning(const Recommendation& r, const std::string& code) {
  return std::any_of(r.warnings.begin(), r.warnings.end(), [&](const RecommendWarning& w) { return w.code == code; });
}

TEST(SafeguardCriterion, IsTheDefaultAndItsLimitIsBeffOverFsH) {
  EXPECT_EQ(RecommendProblem{}.criterion, UpliftCriterion::Safeguard);
  EXPECT_DOUBLE_EQ(RecommendProblem{}.safeguard.safety_factor, 1.3);
  SafeguardCriterion sg;
  EXPECT_NEAR(safeguard_limit_ratio(block(), sg), kLimit, 1e-12);
  // Footprint loss: 1 cm off b = 0.1 m, or 10 %: b_eff = 0.09 m either way.
  sg.footprint_loss_m = 0.01;
  EXPECT_NEAR(effective_half_width(block(), sg), 0.09, 1e-12);
  EXPECT_NEAR(safeguard_limit_ratio(block(), sg), 0.09 / (1.3 * 0.25), 1e-12);
  sg = SafeguardCriterion{};
  sg.footprint_loss_fraction = 0.1;
  EXPECT_NEAR(effective_half_width(block(), sg), 0.09, 1e-12);
}

TEST(SafeguardCriterion, HarmonicsBelowTheLimitPassAndAboveItCloseEveryFriction) {
  // D = 0.30 < 0.3077: nothing lifts in either model (D < b/h), so the window is open up to the
  // search bound and the motion passes at the recommendation.
  {
    const Recommendation r = recommend(problem_of({harmonic(0.30)}), fast_options());
    ASSERT_TRUE(r.feasible());
    EXPECT_EQ(r.criterion, "safeguard");
    EXPECT_FALSE(r.per_motion[0].above_safeguard_limit);
    EXPECT_EQ(r.per_motion[0].rock_bound, INFINITY);
    EXPECT_EQ(r.upper.limit, Limit::SearchBound);
    EXPECT_TRUE(r.per_motion[0].at_reference.passes);
    EXPECT_FALSE(has_warning(r, "above_safeguard_limit"));
  }
  // D = 0.40 > 0.3077: closed at every mu_s of the search range (rock bound -inf, limit
  // "safeguard"), although the rigid model allows mu_s below (b/h) / (1 + s) = 0.364.
  {
    const Recommendation r = recommend(problem_of({harmonic(0.40)}), fast_options());
    EXPECT_FALSE(r.feasible());
    EXPECT_TRUE(r.per_motion[0].above_safeguard_limit);
    EXPECT_EQ(r.per_motion[0].rock_bound, -INFINITY);
    EXPECT_EQ(r.per_motion[0].rock_limit, Limit::Safeguard);
    EXPECT_EQ(r.upper.limit, Limit::Safeguard);
    EXPECT_FALSE(r.per_motion[0].at_reference.passes);
    // The rigid window is the best case and is still reported: below mu_s (1 + s) = b/h the rigid
    // block cannot lift (Shenton), and the slide of a 3 s, 0.4 g harmonic fits in 0.5 m.
    EXPECT_TRUE(r.rigid_window.feasible);
    EXPECT_GE(r.rigid_window.mu_hi, 0.4 / 1.1 - 1e-3);
    EXPECT_TRUE(has_warning(r, "above_safeguard_limit"));
    ASSERT_TRUE(r.safeguard_plate.has_value());
    ASSERT_EQ(r.diagnosis.remedies.size(), 3u);
    EXPECT_EQ(r.diagnosis.remedies[0].kind, RemedyKind::SafeguardPlate);
    EXPECT_EQ(r.diagnosis.remedies[0].half_width_m, r.safeguard_plate->half_width_m);
    EXPECT_EQ(r.diagnosis.remedies[1].kind, RemedyKind::Restraint);
    EXPECT_EQ(r.diagnosis.remedies[2].kind, RemedyKind::Isolator);
    EXPECT_EQ(r.diagnosis.remedies[2].demand_ratio_limit, r.safeguard_limit_ratio);
  }
}

TEST(SafeguardCriterion, PlateIsFsDhPlusTheLossToBasePlateTol) {
  // D = 0.52 g = FS b/h: the plate is FS D h = 1.3 x 0.52 x 0.25 = 0.169 m; with a 5 mm loss
  // 0.174 m. It is rounded up to base_plate_tol (1 mm), so it lies in [need, need + tol].
  for (const double loss : {0.0, 0.005}) {
    RecommendProblem p = problem_of({harmonic(0.52)}, 0.03);  // 3 cm: a clearance bound to check
    p.safeguard.footprint_loss_m = loss;
    const RecommendOptions o = fast_options();
    const Recommendation r = recommend(p, o);
    ASSERT_FALSE(r.feasible());
    ASSERT_TRUE(r.safeguard_plate.has_value());
    const double d = r.per_motion[0].demand_ratio;
    EXPECT_NEAR(d, 0.52, 0.52e-3);  // the sampled sine's peak, to 0.1 %
    const double need = 1.3 * d * 0.25 + loss;
    EXPECT_NEAR(r.safeguard_plate->nominal_half_width_m, need, 1e-12);
    EXPECT_GE(r.safeguard_plate->half_width_m, need - 1e-12) << loss;
    EXPECT_LE(r.safeguard_plate->half_width_m, need + o.base_plate_tol_m) << loss;
    EXPECT_DOUBLE_EQ(*r.base_plate_half_width_m, r.safeguard_plate->half_width_m);
    EXPECT_GE(r.safeguard_plate->demand_margin, 1.3 - 1e-12);
    // On the plate the motion passes and a friction window opens above the clearance bound.
    EXPECT_TRUE(r.safeguard_plate->window.feasible);
    EXPECT_TRUE(std::isfinite(r.safeguard_plate->recommended_mu_s));
    // The plate's window reuses the object's clearance bound (pure sliding in both); solving the
    // object on that plate from scratch gives the same window to mu_tol (both are brackets).
    RecommendProblem on_plate = p;
    on_plate.body = on_base_plate(p.body, r.safeguard_plate->half_width_m);
    const Recommendation direct = recommend(on_plate, o);
    ASSERT_TRUE(direct.feasible());
    EXPECT_NEAR(direct.mu_lo, r.safeguard_plate->window.mu_lo, o.mu_tol);
    EXPECT_EQ(direct.lower.limit, Limit::Clearance);
    EXPECT_DOUBLE_EQ(direct.mu_hi, r.safeguard_plate->window.mu_hi);
  }
  // With the sensitivity table, the plate takes the same +10 % on D h (intensity and size rows).
  RecommendProblem p = problem_of({harmonic(0.52)});
  RecommendOptions o = fast_options();
  o.sensitivity = true;
  const Recommendation r = recommend(p, o);
  ASSERT_TRUE(r.safeguard_plate.has_value());
  const double need = 1.3 * r.per_motion[0].demand_ratio * 1.1 * 0.25;
  EXPECT_GE(r.safeguard_plate->half_width_m, need - 1e-12);
  EXPECT_LE(r.safeguard_plate->half_width_m, need + o.base_plate_tol_m);
}

TEST(SafeguardCriterion, ChosenBasePlateTakesTheSameMarginAsTheRows) {
  // With base_plate as a design variable and a cost on width, the narrowest plate that passes
  // is chosen; under the safeguard criterion with the table on it must also pass the +10 %
  // intensity and size rows: b_p >= 1.3 x 1.1 D h = 0.186 m for D = 0.52 (bisection to
  // base_plate_tol, so within [need, need + tol]), and then every row contains the answer.
  RecommendProblem p = problem_of({harmonic(0.52)});
  p.base_plate = BasePlate{0.1, 0.3, 1.0};
  RecommendOptions o = fast_options();
  o.sensitivity = true;
  const Recommendation r = recommend(p, o);
  ASSERT_TRUE(r.feasible());
  ASSERT_TRUE(r.base_plate.has_value());
  const double need = 1.3 * 1.1 * r.per_motion[0].demand_ratio * 0.25;
  EXPECT_GE(r.base_plate->half_width_m, need - 1e-12);
  EXPECT_LE(r.base_plate->half_width_m, need + o.base_plate_tol_m);
  EXPECT_TRUE(r.robust);
}

TEST(SafeguardCriterion, NoiseJustAboveAndJustBelowTheLimitSwitchesTheAnswer) {
  KanaiTajimiSpec k;
  k.duration_s = 8.0;
  k.plateau_end_s = 5.0;
  k.seed = 7;
  k.target_pga_mps2 = 0.3 * kG;
  const GroundMotion noise = make_kanai_tajimi(k);
  for (const double f : {0.99, 1.01}) {
    const Recommendation r = recommend(problem_of({with_demand(noise, f * kLimit)}), fast_options());
    EXPECT_EQ(r.feasible(), f < 1) << f << ": ";
    EXPECT_EQ(r.per_motion[0].above_safeguard_limit, f > 1) << f;
  }
}

TEST(SafeguardCriterion, RecordJustAboveAndJustBelowTheLimitSwitchesTheAnswer) {
  const auto dir = testing::records_dir();
  if (!dir) GTEST_SKIP() << "no records folder";
  RecordReadOptions ro;
  const GroundMotion at2 = read_peer_at2(*dir / "at2/RSN763_LOMAP_GIL067.AT2", ro);
  for (const double f : {0.99, 1.01}) {
    const Recommendation r = recommend(problem_of({with_demand(at2, f * kLimit)}), fast_options());
    EXPECT_EQ(r.feasible(), f < 1) << f << ": ";
    EXPECT_EQ(r.per_motion[0].above_safeguard_limit, f > 1) << f;
  }
}

TEST(SafeguardCriterion, VerticalChannelLowersTheThresholdAsGPlusAvPredicts) {
  // A steady downward base acceleration a_v = -0.2 g: D = A / (0.8 g), so the threshold on the
  // horizontal amplitude is 0.8 x 0.3077 = 0.246 g. Amplitudes 2 % either side of it switch the
  // answer; without the channel both pass (D = A < 0.3077).
  const double threshold = 0.8 * kLimit;
  for (const double f : {0.98, 1.02}) {
    GroundMotion flat = harmonic(1.0);
    flat = with_demand(flat, f * threshold);
    GroundMotion down = flat;
    down.accel_v_mps2.assign(down.accel_h_mps2.size(), -0.2 * kG);
    EXPECT_NEAR(peak_demand_ratio(down), f * threshold / 0.8, 1e-12);
    const Recommendation r = recommend(problem_of({flat, down}), fast_options());
    EXPECT_FALSE(r.per_motion[0].above_safeguard_limit) << f;
    EXPECT_EQ(r.per_motion[1].above_safeguard_limit, f > 1) << f;
    EXPECT_EQ(r.feasible(), f < 1) << f << ": ";
  }
}

TEST(SafeguardCriterion, BaseFallingFasterThanGLeavesOnlyRestraintOrIsolator) {
  // g + a_v <= 0 at a sample: D = inf, nothing holds the object down and no plate helps.
  GroundMotion m = harmonic(0.1);
  m.accel_v_mps2.assign(m.accel_h_mps2.size(), 0.0);
  m.accel_v_mps2[m.size() / 2] = -1.2 * kG;
  EXPECT_EQ(peak_demand_ratio(m), INFINITY);
  const Recommendation r = recommend(problem_of({m}), fast_options());
  EXPECT_FALSE(r.feasible());
  EXPECT_EQ(r.upper.limit, Limit::Safeguard);
  EXPECT_FALSE(r.safeguard_plate.has_value());
  EXPECT_FALSE(r.base_plate_half_width_m.has_value());
  EXPECT_EQ(r.diagnosis.demand_ratio, INFINITY);
  ASSERT_EQ(r.diagnosis.remedies.size(), 2u);
  EXPECT_EQ(r.diagnosis.remedies[0].kind, RemedyKind::Restraint);
  EXPECT_EQ(r.diagnosis.remedies[1].kind, RemedyKind::Isolator);
}

TEST(SafeguardCriterion, NoUpliftBelowBOverHIsProvedAndTheSimulatorAgrees) {
  // The recommender skips the rocking scan when D < b_min / h (no rigid body lifts then, at any
  // friction: docs/recommend.md). The general path must agree: full simulations at sticking
  // (mu_s = 2) and sliding (mu_s = 0.15) friction, for a symmetric block and for an off-centre
  // body (b_l = 0.08, b_r = 0.12, h = 0.25: b_min / h = 0.32), under a harmonic and a noise record
  // at 0.99 b_min / h, never lift off.
  RigidBody off = block();
  off.half_width_left_m = 0.08;
  off.half_width_right_m = 0.12;
  KanaiTajimiSpec k;
  k.duration_s = 8.0;
  k.plateau_end_s = 5.0;
  k.target_pga_mps2 = 0.3 * kG;
  for (const RigidBody& body : {block(), off}) {
    const double gamma = std::min(body.half_width_left_m, body.half_width_right_m) / body.cg_height_m;
    for (const GroundMotion& m0 : {harmonic(1.0), make_kanai_tajimi(k)}) {
      const GroundMotion m = with_demand(m0, 0.99 * gamma);
      for (const double mu : {2.0, 0.15}) {
        SimulationOptions so;
        so.after_motion_s = 2.0;
        const SimulationResult r = simulate(body, Surface{mu, 0.9 * mu, {}}, m, so);
        EXPECT_TRUE(std::isnan(r.first_uplift_time_s)) << gamma << " " << mu << " " << m.name;
        EXPECT_EQ(r.max_theta_over_alpha, 0.0);
      }
      // And for the symmetric block the threshold is sharp: 2 % above it a sticking block lifts.
      // (The off-centre body's peak may push towards its wider side, which needs more: b_min is
      // the conservative bound.)
      if (body.half_width_left_m == body.half_width_right_m) {
        SimulationOptions so;
        so.after_motion_s = 2.0;
        so.stop_at_first_uplift = true;
        const GroundMotion above = with_demand(m0, 1.02 * gamma);
        EXPECT_FALSE(std::isnan(simulate(body, Surface{2.0, 1.8, {}}, above, so).first_uplift_time_s)) << m.name;
      }
      RecommendProblem p = problem_of({m});
      p.body = body;
      p.criterion = UpliftCriterion::Rigid;
      const Recommendation r = recommend(p, fast_options());
      EXPECT_EQ(r.per_motion[0].rock_bound, INFINITY) << m.name;
    }
  }
}

TEST(SafeguardCriterion, RigidCriterionIsAvailableAndWarns) {
  RecommendProblem p = problem_of({harmonic(0.40)});
  p.criterion = UpliftCriterion::Rigid;
  const Recommendation r = recommend(p, fast_options());
  EXPECT_TRUE(r.feasible());  // D = 0.40 <= b/h: the rigid model never lifts it
  EXPECT_EQ(r.criterion, "rigid");
  EXPECT_TRUE(has_warning(r, "rigid_criterion"));
  EXPECT_TRUE(has_warning(r, "above_safeguard_limit"));  // the two criteria disagree
  const Recommendation s = recommend(problem_of({harmonic(0.30)}), fast_options());
  EXPECT_FALSE(has_warning(s, "rigid_criterion"));
}

TEST(RecommendPlacement, UncappedWindowGivesAnAnswerIndependentOfTheSearchRange) {
  // D = 0.25 g < the limit: nothing lifts the block, the window's top is mu_s_max, and the
  // answer is mu_lo / (1 - 0.2) whatever mu_s_max. mu_lo is bracketed to mu_tol on scan grids
  // that differ with the range, so the answers agree to mu_tol / 0.8 (and to the rule's margin).
  std::vector<double> answers;
  for (const double top : {1.0, 2.0, 5.0}) {
    RecommendProblem p = problem_of({harmonic(0.25)}, 0.03);
    p.mu_s_max = top;
    const RecommendOptions o = fast_options();
    const Recommendation r = recommend(p, o);
    ASSERT_TRUE(r.feasible());
    EXPECT_EQ(r.upper.limit, Limit::SearchBound);
    EXPECT_EQ(r.placement, "lowest_with_margin");
    EXPECT_NEAR(r.recommended_mu_s, r.mu_lo / 0.8, 1e-12);
    answers.push_back(r.recommended_mu_s);
  }
  for (double a : answers) EXPECT_NEAR(a, answers[0], 1e-3 / 0.8) << a;
  // When the rule's point lies beyond mu_s_max, the result says the search range set it.
  RecommendProblem p = problem_of({harmonic(0.25)}, 0.03);
  p.mu_s_max = 1.1 * answers[0] * 0.8;  // above mu_lo, below mu_lo / 0.8
  const Recommendation r = recommend(p, fast_options());
  ASSERT_TRUE(r.feasible());
  EXPECT_EQ(r.placement, "search_bound_mean");
  EXPECT_TRUE(has_warning(r, "recommendation_set_by_search_bound"));
  EXPECT_FALSE(has_warning(recommend(problem_of({harmonic(0.25)}, 0.03), fast_options()),
                           "recommendation_set_by_search_bound"));
}

TEST(RecommendRobustness, RowsThatMoveDAcrossTheLimitAreNamedExactly) {
  // D = 0.29 against 0.4 / 1.3 = 0.3077: +10 % intensity gives D = 0.319 and -10 % aspect ratio
  // b/h = 0.36, limit 0.277; both close the motion, so exactly these two rows have no window.
  // Size (b/h unchanged, no footprint loss), clearance (0.5 m is ample) and mu_k keep theirs.
  RecommendProblem p = problem_of({harmonic(0.29)});
  RecommendOptions o = fast_options();
  o.sensitivity = true;
  const Recommendation r = recommend(p, o);
  ASSERT_TRUE(r.feasible());
  EXPECT_FALSE(r.robust);
  std::vector<std::string> failing = r.failing_rows;
  std::sort(failing.begin(), failing.end());
  EXPECT_EQ(failing, (std::vector<std::string>{"aspect_ratio-0.1", "intensity+0.1"}));
  int outside = 0;
  for (const auto& w : r.warnings) outside += w.code == "outside_sensitivity_window" ? 1 : 0;
  EXPECT_EQ(outside, 2);
  for (const auto& row : r.sensitivity) {
    const bool fails = (row.input == "intensity" && row.change > 0) || (row.input == "aspect_ratio" && row.change < 0);
    EXPECT_EQ(row.feasible, !fails) << row.input << row.change;
    EXPECT_EQ(row.contains_recommendation, !fails) << row.input << row.change;
  }
}

TEST(RecommendRobustness, TheRecommendationIsPlacedInsideEveryRowsWindow) {
  // D = 0.25: every row keeps D under its limit (0.275 < 0.3077; 0.25 < 0.277). With 3 cm of
  // clearance the rows move mu_lo; the point is the rule applied to the worst row's mu_lo.
  RecommendProblem p = problem_of({harmonic(0.25)}, 0.03);
  RecommendOptions o = fast_options();
  o.sensitivity = true;
  const Recommendation r = recommend(p, o);
  ASSERT_TRUE(r.feasible());
  EXPECT_TRUE(r.robust);
  EXPECT_TRUE(r.failing_rows.empty());
  EXPECT_FALSE(has_warning(r, "outside_sensitivity_window"));
  double worst_lo = r.mu_lo;
  for (const auto& row : r.sensitivity) {
    ASSERT_TRUE(row.feasible) << row.input << row.change;
    EXPECT_TRUE(row.contains_recommendation) << row.input << row.change;
    EXPECT_LE(row.mu_lo, r.recommended_mu_s);
    worst_lo = std::max(worst_lo, row.mu_lo);
  }
  EXPECT_GT(worst_lo, r.mu_lo);  // some row (less clearance, more intensity) needs more friction
  EXPECT_NEAR(r.recommended_mu_s, worst_lo / 0.8, 1e-12);
  EXPECT_EQ(r.placement, "robust_lowest_with_margin");
}

TEST(RecommendWarnings, EachCodeHasASpecThatGivesItAndOneThatDoesNot) {
  const RecommendOptions o = fast_options();
  const Recommendation plain = recommend(problem_of({harmonic(0.25)}, 0.03), o);
  EXPECT_TRUE(plain.warnings.empty()) << plain.warnings.front().code;

  // Centimetres typed as metres: a 36 x 170 "m" statue.
  RecommendProblem cm = problem_of({harmonic(0.25)}, 0.03);
  cm.body = make_body({36.0, 170.0, 400.0});
  EXPECT_TRUE(has_warning(recommend(cm, o), "dimensions_look_like_cm"));
  EXPECT_FALSE(has_warning(plain, "dimensions_look_like_cm"));

  // A PGA above 2 g (a record in m/s2 read as g would be ~10 g).
  RecommendProblem strong = problem_of({harmonic(0.25), harmonic(2.5)}, 0.03);
  const Recommendation rs = recommend(strong, o);
  ASSERT_TRUE(has_warning(rs, "pga_above_2g"));
  for (const auto& w : rs.warnings) {
    if (w.code == "pga_above_2g") {
      EXPECT_EQ(w.motion, 1);
    }
  }
  EXPECT_FALSE(has_warning(plain, "pga_above_2g"));

  // A clearance larger than the object (1 m beside a 0.5 m block).
  EXPECT_TRUE(has_warning(recommend(problem_of({harmonic(0.25)}, 1.0), o), "clearance_exceeds_height"));
  EXPECT_FALSE(has_warning(plain, "clearance_exceeds_height"));

  // A window narrower than twice the scatter: an acceleration limit of 0.2 g caps mu_s near 0.18
  // and 2 cm of clearance puts mu_lo at 0.17 (width 0.011 < 2 x 0.1 x 0.176); with 3 cm mu_lo is
  // 0.14 (width 0.04 > 0.032).
  for (const double c : {0.02, 0.03}) {
    RecommendProblem p = problem_of({harmonic(0.25)}, c);
    p.limits.max_abs_acceleration_mps2 = 0.2 * kG;
    const Recommendation r = recommend(p, o);
    ASSERT_TRUE(r.feasible());
    EXPECT_EQ(r.upper.limit, Limit::Acceleration);
    const bool narrow = r.mu_hi - r.mu_lo < 2 * 0.1 * r.recommended_mu_s;
    EXPECT_EQ(narrow, c < 0.025) << c;
    EXPECT_EQ(has_warning(r, "narrow_window"), narrow) << c;
  }

  // Numerical failures counted as breaking a limit: an event cap of 2 stops every run that
  // changes mode more often (a 3 s, 0.25 g harmonic on mu_s ~ 0.1 slides and sticks twice a cycle).
  RecommendOptions capped = o;
  capped.simulation.max_events = 2;
  const Recommendation rf = recommend(problem_of({harmonic(0.25)}, 0.03), capped);
  EXPECT_GT(rf.numerical_failures, 0);
  EXPECT_TRUE(has_warning(rf, "numerical_failures"));
  EXPECT_FALSE(has_warning(plain, "numerical_failures"));
  // (above_safeguard_limit, rigid_criterion: SafeguardCriterion tests; outside_sensitivity_window:
  // RecommendRobustness.)
}

}  // namespace
}  // namespace plinth
