// The friction window as a pure function of the motions' bounds (optimizer/src/recommend_window.*):
// nothing is simulated, so every expected value follows from the definitions in
// docs/recommend.md ("The window") by hand. Comparisons are exact: window() only picks
// breakpoints and takes square roots and logs of them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "recommend_window.hpp"

namespace plinth::detail {
namespace {

MotionBounds bounds(double slide_ok, double rock_ok, Limit rock_limit = Limit::ThetaOverAlpha) {
  MotionBounds b;
  b.slide_ok = slide_ok;
  b.rock_ok = rock_ok;
  b.rock_limit = rock_limit;
  return b;
}

WindowRule rule(int allowed = 0, double mu_tol = 0.005) { return WindowRule{0.05, 1.0, allowed, mu_tol}; }

TEST(Window, EveryMotionMustPassIsTheIntersectionOfTheMotionsRanges) {
  const std::vector<MotionBounds> bs{bounds(0.10, 0.60), bounds(0.20, 0.45, Limit::Uplift), bounds(0.15, 0.80)};
  const Window w = window(bs, rule());
  EXPECT_TRUE(w.feasible);
  EXPECT_EQ(w.lo, 0.20);
  EXPECT_EQ(w.hi, 0.45);
  EXPECT_EQ(w.lo_motion, 1);
  EXPECT_EQ(w.lo_limit, Limit::Clearance);
  EXPECT_EQ(w.hi_motion, 1);
  EXPECT_EQ(w.hi_limit, Limit::Uplift);
  // Upper limits alone hold up to the lowest rock bound.
  EXPECT_EQ(w.upper_only_hi, 0.45);
  EXPECT_EQ(w.upper_only_motion, 1);
}

TEST(Window, TheOrderOfTheMotionsMovesOnlyWhichIndexIsNamed) {
  std::vector<MotionBounds> bs{bounds(0.10, 0.60), bounds(0.20, 0.45), bounds(0.15, 0.80), bounds(0.12, 0.50)};
  const Window ref = window(bs, rule(1));
  std::sort(bs.begin(), bs.end(), [](const MotionBounds& a, const MotionBounds& b) { return a.rock_ok > b.rock_ok; });
  do {
    const Window w = window(bs, rule(1));
    EXPECT_EQ(w.lo, ref.lo);
    EXPECT_EQ(w.hi, ref.hi);
    EXPECT_EQ(w.feasible, ref.feasible);
    EXPECT_EQ(bs[w.hi_motion].rock_ok, w.hi);
    EXPECT_EQ(bs[w.lo_motion].slide_ok, w.lo);
  } while (std::next_permutation(bs.begin(), bs.end(), [](const MotionBounds& a, const MotionBounds& b) {
    return a.rock_ok > b.rock_ok;
  }));
}

TEST(Window, AllowedFailuresLetTheWidestRangeInLogMuWin) {
  // Two motions with disjoint ranges: [0.1, 0.2] (log width ln 2) and [0.3, 0.9] (ln 3).
  const std::vector<MotionBounds> bs{bounds(0.1, 0.2), bounds(0.3, 0.9)};
  const Window none = window(bs, rule(0));
  EXPECT_FALSE(none.feasible);
  EXPECT_TRUE(std::isnan(none.lo));
  const Window one = window(bs, rule(1));
  EXPECT_TRUE(one.feasible);
  // With one failure allowed, each motion's own range is a run (the other motion fails there);
  // between them both fail. The wider in log mu wins: ln 3 against ln 2.
  EXPECT_EQ(one.lo, 0.3);
  EXPECT_EQ(one.hi, 0.9);
  EXPECT_EQ(one.lo_motion, 1);
  EXPECT_EQ(one.hi_motion, 1);
}

TEST(Window, TheWiderOfTwoSeparatedRunsWinsInLogMuNotInMu) {
  // One failure allowed. A passes on [0.06, 0.07], B on [0.7, 0.8], C on [0.06, 0.8]: between 0.07
  // and 0.7 both A and B fail, so two runs remain, [0.06, 0.07] and [0.7, 0.8]. The first is
  // wider in log mu (ln 7/6 = 0.154 against ln 8/7 = 0.134) although ten times narrower in mu.
  const std::vector<MotionBounds> bs{bounds(0.06, 0.07), bounds(0.7, 0.8), bounds(0.06, 0.8)};
  const Window w = window(bs, rule(1, 0.001));
  EXPECT_TRUE(w.feasible);
  EXPECT_EQ(w.lo, 0.06);
  EXPECT_EQ(w.hi, 0.07);
  EXPECT_EQ(w.hi_motion, 0);
  EXPECT_EQ(bs[w.lo_motion].slide_ok, 0.06);
  // Two failures allowed: the gap (two failing) joins the runs; below 0.06 and above 0.8 all three fail.
  const Window two = window(bs, rule(2, 0.001));
  EXPECT_EQ(two.lo, 0.06);
  EXPECT_EQ(two.hi, 0.8);
  EXPECT_EQ(two.lo_limit, Limit::Clearance);
}

TEST(Window, ANarrowerWindowThanMuTolIsNotFeasibleButIsStillReported) {
  const std::vector<MotionBounds> bs{bounds(0.300, 0.303)};
  const Window w = window(bs, rule(0, 0.005));
  EXPECT_FALSE(w.feasible);
  EXPECT_EQ(w.lo, 0.300);
  EXPECT_EQ(w.hi, 0.303);
  EXPECT_TRUE(window(bs, rule(0, 0.002)).feasible);
}

TEST(Window, NoBoundInsideTheRangeLeavesTheSearchBounds) {
  const std::vector<MotionBounds> bs{bounds(-kInf, kInf, Limit::None), bounds(0.01, 2.0)};
  const Window w = window(bs, rule());
  EXPECT_TRUE(w.feasible);
  EXPECT_EQ(w.lo, 0.05);
  EXPECT_EQ(w.hi, 1.0);
  EXPECT_EQ(w.lo_motion, -1);
  EXPECT_EQ(w.hi_motion, -1);
  EXPECT_EQ(w.lo_limit, Limit::SearchBound);
  EXPECT_EQ(w.hi_limit, Limit::SearchBound);
  EXPECT_EQ(w.upper_only_hi, 1.0);
}

TEST(Window, FailingAtTheBottomNamesTheMotionWithTheLowestBound) {
  // rock_ok = -inf: fails at mu_s_min already.
  const std::vector<MotionBounds> bs{bounds(0.1, 0.5), bounds(-kInf, -kInf), bounds(-kInf, 0.3)};
  const Window w = window(bs, rule());
  EXPECT_FALSE(w.feasible);
  EXPECT_TRUE(std::isnan(w.upper_only_hi));
  EXPECT_EQ(w.upper_only_motion, 1);
}

TEST(Window, AllowedFailuresFollowTheRequiredFraction) {
  RecommendProblem p;
  p.motions.resize(7);
  p.required_fraction = 1.0;
  EXPECT_EQ(allowed_failures(p), 0);
  p.required_fraction = 0.9;  // ceil(6.3) = 7 must pass
  EXPECT_EQ(allowed_failures(p), 0);
  p.required_fraction = 0.85;  // ceil(5.95) = 6
  EXPECT_EQ(allowed_failures(p), 1);
  p.required_fraction = 6.0 / 7.0;  // exactly 6: the 1e-9 guard keeps round-off from asking for 7
  EXPECT_EQ(allowed_failures(p), 1);
  p.required_fraction = 0.01;  // at least one motion must pass
  EXPECT_EQ(allowed_failures(p), 6);
}

// Three pairs, each swept over orientations and both axes (cases 0-1: pair 0, 2-4: pair 1, 5:
// pair 2). Pair 0 passes on [0.30, 0.60] along one axis and [0.10, 0.45] along the other, so it
// passes on their intersection [0.30, 0.45]; pair 1 has one case that closes it above at 0.20 (it
// fails on both axes beyond, but counts once); pair 2 passes on [0.15, 0.80].
TEST(Window, AMotionFailingOnSeveralCasesCountsOnce) {
  const std::vector<MotionBounds> cases{bounds(0.30, 0.60), bounds(0.10, 0.45, Limit::Uplift),  // pair 0
                                        bounds(0.12, 0.20, Limit::Safeguard), bounds(0.05, 0.25),
                                        bounds(-kInf, 0.9),                                      // pair 1
                                        bounds(0.15, 0.80)};                                     // pair 2
  const MotionGroups groups{{0, 0, 1, 1, 1, 2}, 3};
  std::vector<int> rock_case, slide_case;
  const std::vector<MotionBounds> folded = fold_by_motion(cases, groups, &rock_case, &slide_case);
  ASSERT_EQ(folded.size(), 3u);
  EXPECT_EQ(folded[0].slide_ok, 0.30);
  EXPECT_EQ(folded[0].rock_ok, 0.45);
  EXPECT_EQ(folded[0].rock_limit, Limit::Uplift);
  EXPECT_EQ(folded[1].slide_ok, 0.12);
  EXPECT_EQ(folded[1].rock_ok, 0.20);
  EXPECT_EQ(folded[1].rock_limit, Limit::Safeguard);
  EXPECT_EQ(rock_case, (std::vector<int>{1, 2, 5}));
  EXPECT_EQ(slide_case, (std::vector<int>{0, 2, 5}));
  // Every pair required: the intersection is empty (pair 1 closes at 0.20, pair 0 opens at 0.30).
  EXPECT_FALSE(window(folded, rule(0)).feasible);
  // One pair may fail: pair 1 is that one, and pairs 0 and 2 leave [0.30, 0.45] (on [0.15, 0.20],
  // log-narrower, pair 0 fails instead).
  const Window w = window(folded, rule(1));
  EXPECT_TRUE(w.feasible);
  EXPECT_EQ(w.lo, 0.30);
  EXPECT_EQ(w.hi, 0.45);
  EXPECT_EQ(rock_case[static_cast<std::size_t>(w.hi_motion)], 1);
  EXPECT_EQ(slide_case[static_cast<std::size_t>(w.lo_motion)], 0);
  // Counting cases instead: one failure allowed leaves only [0.15, 0.20] (above 0.25 cases 2 and 3
  // of pair 1 both fail), and two give [0.12, 0.25], where two pairs fail (0 and 2 below 0.15, 0
  // and 1 above 0.20).
  const Window one_case = window(cases, rule(1));
  EXPECT_EQ(one_case.lo, 0.15);
  EXPECT_EQ(one_case.hi, 0.20);
  const Window two_cases = window(cases, rule(2));
  EXPECT_EQ(two_cases.lo, 0.12);
  EXPECT_EQ(two_cases.hi, 0.25);
  // One case per motion: the fold is the identity.
  const std::vector<MotionBounds> one{bounds(0.1, 0.5), bounds(0.2, 0.4)};
  const std::vector<MotionBounds> same = fold_by_motion(one, MotionGroups{{0, 1}, 2});
  EXPECT_EQ(window(same, rule(0)).lo, window(one, rule(0)).lo);
  EXPECT_EQ(window(same, rule(0)).hi, window(one, rule(0)).hi);
}

// Which motions one more failing case could let close a window: the pairs of the test above in
// their window [0.30, 0.45] with one failure allowed. Pair 1 fails throughout it (it passes on
// [0.12, 0.20] only), so it uses up the one failure everywhere: pairs 0 and 2, passing throughout,
// would close the window with any further failing case, pair 1 never.
TEST(Window, OnlyMotionsThatPassWhereTheFailuresAllowedAreUsedUpMayCloseTheWindow) {
  const std::vector<MotionBounds> pairs{bounds(0.30, 0.45), bounds(0.12, 0.20), bounds(0.15, 0.80)};
  EXPECT_EQ(may_close(pairs, 0.30, 0.45, 1), (std::vector<bool>{true, false, true}));
  // Two failures allowed: nowhere in [0.30, 0.45] do two others fail, so no motion may close it.
  EXPECT_EQ(may_close(pairs, 0.30, 0.45, 2), (std::vector<bool>{false, false, false}));
  // A pair 3 passing on [0.25, 0.35] only: on (0.35, 0.45] it and pair 1 fail (the two allowed),
  // and pairs 0 and 2 pass there, so they may close the window; where pair 3 passes, on
  // [0.30, 0.35], only pair 1 fails, so a further case of pair 3 would still be allowed there.
  const std::vector<MotionBounds> four{bounds(0.30, 0.45), bounds(0.12, 0.20), bounds(0.15, 0.80), bounds(0.25, 0.35)};
  EXPECT_EQ(may_close(four, 0.30, 0.45, 2), (std::vector<bool>{true, false, true, false}));
}

TEST(Window, AllowedFailuresCountMotionsNotCases) {
  EXPECT_EQ(allowed_failures(3, 0.66), 1);  // ceil(1.98) = 2 of 3 pairs
  EXPECT_EQ(allowed_failures(6, 0.66), 2);  // the same fraction over 6 cases would allow 2
  EXPECT_EQ(allowed_failures(3, 1.0), 0);
  EXPECT_EQ(allowed_failures(1, 0.5), 0);   // at least one motion must pass
}

TEST(Window, PlacementIsTheGeometricMeanWhenCappedAndAMarginAboveTheBottomOtherwise) {
  const auto [capped, how_capped] = place_in(0.2, 0.8, true, 0.25);
  EXPECT_DOUBLE_EQ(capped, 0.4);  // sqrt(0.16), to round-off of the square root
  EXPECT_EQ(how_capped, "geometric_mean");
  const auto [open, how_open] = place_in(0.3, 1.0, false, 0.25);
  EXPECT_DOUBLE_EQ(open, 0.4);  // 0.3 / (1 - 0.25): 25 % of the pad's friction above the bound
  EXPECT_EQ(how_open, "lowest_with_margin");
  const auto [beyond, how_beyond] = place_in(0.9, 1.0, false, 0.25);
  EXPECT_DOUBLE_EQ(beyond, std::sqrt(0.9));
  EXPECT_EQ(how_beyond, "search_bound_mean");
}

}  // namespace
}  // namespace plinth::detail
