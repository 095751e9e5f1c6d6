// The curator's sentences written from a hand-made diagnosis (plinth/report/recommend_text.hpp):
// each closure and remedy gives the expected sentence, numbers at the stated precision (3
// significant digits, friction values in the feasible sentence at 2), culprits named by the
// problem's motions (and in orientation runs by their case <motion>@<psi>deg_<axis>).

#include <gtest/gtest.h>

#include <cmath>

#include "plinth/report/recommend_text.hpp"

namespace plinth {
namespace {

RecommendProblem problem_of(std::vector<std::string> names) {
  RecommendProblem p;
  p.body = make_body(BlockGeometry{0.2, 0.6, 10.0});  // b = 0.1 m, h = 0.3 m
  for (auto& n : names) {
    GroundMotion m;
    m.name = n;
    p.motions.push_back(m);
  }
  p.clearance_left_m = p.clearance_right_m = 0.05;
  p.mu_s_min = 0.05;
  p.mu_s_max = 1.0;
  return p;
}

TEST(RecommendText, SafeguardNamesTheGoverningMotionItsDemandAndThePlate) {
  const RecommendProblem p = problem_of({"a", "b"});
  Recommendation r;
  RecommendDiagnosis& d = r.diagnosis;
  d.closure = Closure::Safeguard;
  d.upper = MotionRef{1};
  d.motions = 2;
  d.motions_above_safeguard = 2;
  d.demand_ratio = 0.41234;
  d.safeguard_limit_ratio = 0.25641;
  d.effective_half_width_m = 0.1;
  d.safety_factor = 1.3;
  d.cg_height_m = 0.3;
  d.rigid_window = std::pair{0.123456, 0.5};
  Remedy plate(RemedyKind::SafeguardPlate);
  plate.half_width_m = 0.177;
  plate.demand_margin = 1.4321;
  plate.motion = MotionRef{1};
  plate.safety_factor = 1.3;
  plate.sizing_step = 0.1;
  plate.mu_s = 0.2345;
  plate.mu_lo = 0.1;
  plate.mu_hi = 0.55;
  Remedy isolator(RemedyKind::Isolator);
  isolator.demand_ratio_limit = 0.25641;
  d.remedies = {plate, Remedy(RemedyKind::Restraint), isolator};
  const cli::RecommendationText t = report::recommendation_text(p, r);
  const std::string reason =
      "2 of 2 motions exceed the safeguard limit: motion b has demand ratio D = max |a_h| / (g + a_v) = 0.412, "
      "above b_eff / (FS h) = 0.256 (b_eff = 0.1 m, FS = 1.3, h = 0.3 m), so friction alone cannot keep the object "
      "from rocking (the rigid model's best case, a perfectly flat rigid contact, would allow mu_s 0.123 to 0.5)";
  EXPECT_EQ(t.reason, reason);
  ASSERT_EQ(t.remedies.size(), 3u);
  EXPECT_EQ(t.remedies[0],
            "a base plate of half-width at least 0.177 m (total width 0.354 m) under the object: on it the object "
            "lifts only at a demand ratio of 1.43 times motion b's (safety factor 1.3 with the +10 % intensity and "
            "size rows), and a pad with mu_s = 0.23 (acceptable 0.1 to 0.55) under the plate");
  EXPECT_EQ(t.remedies[1], "a restraint or mount that holds the object to its support");
  EXPECT_EQ(t.remedies[2], "a base isolator that keeps the demand ratio the object feels below 0.256");
  EXPECT_EQ(t.message, "No pad friction alone works: " + reason + ". What would: " + t.remedies[0] + "; or " +
                           t.remedies[1] + "; or " + t.remedies[2] + ".");
}

TEST(RecommendText, AnInfiniteDemandAndAPlateWithoutWindowSaySo) {
  RecommendProblem p = problem_of({"drop"});
  p.base_plate = BasePlate{0.1, 0.15, 0.0};
  Recommendation r;
  r.diagnosis.closure = Closure::Safeguard;
  r.diagnosis.upper = MotionRef{0};
  r.diagnosis.demand_ratio = INFINITY;
  EXPECT_NE(report::recommendation_text(p, r).reason.find("D = max |a_h| / (g + a_v) = inf (g + a_v <= 0: the base "
                                                          "falls away), above"),
            std::string::npos);
  Remedy plate(RemedyKind::SafeguardPlate);
  plate.half_width_m = 0.2;
  plate.beyond_max_half_width_m = 0.15;
  plate.motion = MotionRef{0};
  plate.demand_margin = 1.3;
  plate.safety_factor = 1.3;
  EXPECT_EQ(report::remedy_text(p, plate),
            "a base plate of half-width at least 0.2 m (total width 0.4 m, wider than base_plate.max_half_width "
            "0.15 m) under the object: on it the object lifts only at a demand ratio of 1.3 times motion drop's "
            "(safety factor 1.3); on it no friction in the search range keeps the slide within the clearance, so "
            "more clearance is needed as well");
}

TEST(RecommendText, AnUpperLimitBrokenAtTheBottomOfTheRange) {
  const RecommendProblem p = problem_of({"pulse"});
  Recommendation r;
  RecommendDiagnosis& d = r.diagnosis;
  d.closure = Closure::UpperAtMinimum;
  d.upper = MotionRef{0};
  d.upper_limit = Limit::Acceleration;
  d.mu_s = 0.05;
  Remedy none(RemedyKind::NoBasePlate);
  none.half_width_m = 0.5;
  d.remedies = {Remedy(RemedyKind::WiderBase), none};
  const cli::RecommendationText t = report::recommendation_text(p, r);
  EXPECT_EQ(t.message,
            "No pad friction works: no friction in [0.05, 1] keeps it from exceeding the acceleration limit: motion "
            "pulse breaks the limit \"acceleration\" even at mu_s = 0.05. What would: a wider base (base plate) or a "
            "restraint / base isolator: friction alone cannot prevent it; or no base plate up to half-width 0.5 m "
            "opens the window: restrain the object or put it on a base isolator.");
  d.upper_limit = Limit::Uplift;
  EXPECT_NE(report::recommendation_text(p, r).reason.find("keeps it from rocking: motion pulse breaks the limit "
                                                          "\"uplift\""),
            std::string::npos);
}

TEST(RecommendText, TheClearanceSideAndTheClearanceNeeded) {
  RecommendProblem p = problem_of({"a", "b"});
  p.clearance_left_m = 0.02;
  p.clearance_right_m = 0.04;
  Recommendation r;
  RecommendDiagnosis& d = r.diagnosis;
  d.closure = Closure::Clearance;
  d.mu_s = 0.31;
  d.upper = MotionRef{0};
  d.upper_limit = Limit::Uplift;
  d.lower = MotionRef{1};
  d.slide_m = 0.0456;
  d.clearance_m = 0.04;
  d.side = SlideSide::Right;
  Remedy room(RemedyKind::Clearance);
  room.mu_s = 0.31;
  room.clearance_m = 0.0456;
  room.clearance_left_m = 0.01;
  room.clearance_right_m = 0.0456;
  Remedy plate(RemedyKind::BasePlate);
  plate.half_width_m = 0.25;
  d.remedies = {room, plate};
  cli::RecommendationText t = report::recommendation_text(p, r);
  EXPECT_EQ(t.reason,
            "the window is empty: above mu_s = 0.31 motion a breaks \"uplift\", and at that friction motion b slides "
            "0.0456 m to the right, more than the clearance 0.04 m");
  ASSERT_EQ(t.remedies.size(), 2u);
  EXPECT_EQ(t.remedies[0], "clearances of at least 0.01 m to the left and 0.0456 m to the right at mu_s = 0.31");
  EXPECT_EQ(t.remedies[1], "a base plate of half-width 0.25 m (total width 0.5 m) under the object");
  // Equal clearances: one number, no side; nothing caps the friction: the search range ends.
  p.clearance_left_m = p.clearance_right_m;
  d.side = SlideSide::Both;
  d.upper = MotionRef{};
  t = report::recommendation_text(p, r);
  EXPECT_EQ(t.reason,
            "the window is empty: above mu_s = 0.31 the search range ends, and at that friction motion b slides "
            "0.0456 m, more than the clearance 0.04 m");
  EXPECT_EQ(t.remedies[0], "a clearance of at least 0.0456 m at mu_s = 0.31");
}

TEST(RecommendText, AFeasibleWindowWithItsPlateAndRows) {
  RecommendProblem p = problem_of({"a", "b", "c"});
  p.pad.mu_s_scatter = 0.2;
  Recommendation r;
  r.termination = RecommendTermination::Feasible;
  r.recommended_mu_s = 0.3333;
  r.mu_lo = 0.2111;
  r.mu_hi = 0.5222;
  PlateDesign plate;
  plate.half_width_m = 0.15;  // wider than the block's 0.1
  plate.margin = 0.3456;
  plate.cost = 0.0123;
  r.base_plate = plate;
  r.sensitivity.resize(2);
  r.robust = false;
  r.failing_rows = {"size+0.1", "intensity+0.1"};
  RecommendDiagnosis& d = r.diagnosis;
  d.closure = Closure::Window;
  d.upper = MotionRef{2};
  d.upper_limit = Limit::Uplift;
  d.lower = MotionRef{0};
  d.motions = 3;
  d.required_motions = 3;
  d.sensitivity_step = 0.1;
  cli::RecommendationText t = report::recommendation_text(p, r);
  EXPECT_EQ(t.message,
            "Mount it on a base plate of half-width 0.15 m (total width 0.3 m; margin 0.35 - plate cost 0.012) and "
            "use a pad with static friction mu_s = 0.33 (acceptable 0.21 to 0.52): above 0.52 motion c makes it "
            "rock, below 0.21 motion a slides past the clearance (3 of 3 motions required; pad scatter +-20 % "
            "included). Not robust: it lies outside the window of the sensitivity row(s) size+0.1, intensity+0.1.");
  EXPECT_TRUE(t.reason.empty());
  EXPECT_TRUE(t.remedies.empty());
  // Nothing caps it under the safeguard criterion; robust; no plate; two numerical failures.
  r.base_plate.reset();
  r.robust = true;
  d.upper = MotionRef{};
  d.safeguard_limit_ratio = 0.2564;
  d.numerical_failures = 2;
  t = report::recommendation_text(p, r);
  EXPECT_EQ(t.message,
            "Use a pad with static friction mu_s = 0.33 (acceptable 0.21 to 0.52): above 0.52 the search range ends; "
            "no motion reaches the safeguard limit D = 0.256, so nothing lifts it at any friction, below 0.21 motion "
            "a slides past the clearance (3 of 3 motions required; pad scatter +-20 % included). It lies inside the "
            "window of every sensitivity row (+-10 %). 2 simulations ended in a numerical failure and were counted "
            "as breaking the limit.");
}

TEST(RecommendText, OrientationCasesAreNamedByTheirPairAngleAndAxis) {
  const RecommendProblem p = problem_of({"gilroy", "loma"});
  Recommendation r;
  r.termination = RecommendTermination::Feasible;
  r.recommended_mu_s = 0.3;
  r.mu_lo = 0.2;
  r.mu_hi = 0.45;
  r.orientations = OrientationSummary{};
  RecommendDiagnosis& d = r.diagnosis;
  d.upper = MotionRef{1, 30.0, FootprintAxis::Depth};
  d.lower = MotionRef{0, 157.5, FootprintAxis::Width};
  d.motions = 6;
  d.required_motions = 6;
  d.depth_axis_carried = true;
  const cli::RecommendationText t = report::recommendation_text(p, r);
  EXPECT_EQ(t.message,
            "Use a pad with static friction mu_s = 0.3 (acceptable 0.2 to 0.45): above 0.45 motion loma@30deg_depth "
            "makes it rock, below 0.2 motion gilroy@157.5deg_width slides past the clearance (6 of 6 motions "
            "required; pad scatter +-20 % included). The depth axis needs no search of its own: at every orientation "
            "it feels a motion the width axis feels at psi +- 90 degrees, under which neither profile can lift, so "
            "both slide alike. (Each motion named above is one orientation case <motion>@<psi>deg_<axis> of the 2 "
            "motion(s); the worst orientation of each governs.)");
}

TEST(RecommendText, TwoProfilesCombinedAndApart) {
  const RecommendProblem p = problem_of({"pair"});
  Recommendation r;
  r.termination = RecommendTermination::Feasible;
  r.recommended_mu_s = 0.25;
  r.mu_lo = 0.2;
  r.mu_hi = 0.3;
  r.robust = false;
  r.orientations = OrientationSummary{};
  r.diagnosis.axis_windows = std::array{std::pair{0.2, 0.4}, std::pair{0.1, 0.3}};
  EXPECT_EQ(report::recommendation_text(p, r).message,
            "Use a pad with static friction mu_s = 0.25 (acceptable 0.2 to 0.3: the width axis allows mu_s 0.2 to 0.4 "
            "and the depth axis 0.1 to 0.3, over every orientation swept). Not robust over the sensitivity rows. (Each "
            "motion named above is one orientation case <motion>@<psi>deg_<axis> of the 1 motion(s); the worst "
            "orientation of each governs.)");
  r.termination = RecommendTermination::Infeasible;
  r.diagnosis.closure = Closure::AxesApart;
  r.diagnosis.axis_windows = std::array{std::pair{0.2, 0.25}, std::pair{0.3, 0.4}};
  r.diagnosis.remedies = {Remedy(RemedyKind::WiderAxis)};
  const cli::RecommendationText t = report::recommendation_text(p, r);
  EXPECT_EQ(t.reason, "the width axis allows mu_s 0.2 to 0.25 and the depth axis 0.3 to 0.4: no friction serves both axes");
  EXPECT_EQ(t.remedies, std::vector<std::string>{
                            "a wider footprint along the axis that rocks first (a base plate), a restraint or an isolator"});
  EXPECT_EQ(t.message, "No pad friction works: " + t.reason +
                           ". (Each motion named above is one orientation case <motion>@<psi>deg_<axis> of the 1 "
                           "motion(s); the worst orientation of each governs.)");
}

}  // namespace
}  // namespace plinth
