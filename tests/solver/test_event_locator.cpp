// find_earliest_crossing (solver/src/event_locator.hpp) on its own, with guards whose roots are
// known in closed form: it must return the earliest root of the guards that end the step at or
// below zero, to event_tol, by either path (a guard evaluated at t, or a quartic of the dense
// output), and handle a guard that starts at zero (the return after an impact) and one that
// never enters its mode (an immediate event).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "event_locator.hpp"

namespace plinth::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Guards g_i(t) on a step, evaluated at t; none is a polynomial of the dense output.
template <class G>
Crossing locate(const G& g, StepSpan span, double event_tol) {
  GuardValues start{}, end{};
  for (int i = 0; i < kGuards; ++i) {
    start[static_cast<std::size_t>(i)] = g(i, span.t_start);
    end[static_cast<std::size_t>(i)] = g(i, span.t_end);
  }
  auto eligible = [](int, double, double) { return true; };
  auto no_polynomial = [](int, std::array<double, 5>&) { return false; };
  return find_earliest_crossing(start, end, span, event_tol, eligible, no_polynomial, g);
}

TEST(EventLocator, EarliestOfSeveralLinearGuards) {
  // Roots at 0.7, 0.4 (guard 2) and 0.9; the others stay positive. Illinois false position on a
  // linear guard is exact after one iteration, so the bracket's end is within event_tol of 0.4.
  auto g = [](int i, double t) {
    if (i == 0) return 0.7 - t;
    if (i == 2) return 0.4 - t;
    if (i == 5) return 0.9 - t;
    return 1.0;
  };
  const double tol = 1e-12;
  const Crossing c = locate(g, {0.0, 1.0, 0.0, 1.0}, tol);
  EXPECT_EQ(c.guard, 2);
  EXPECT_LE(c.t, 0.4 + tol);  // b is where the guard is first <= 0: at or just past the root
  EXPECT_GE(c.t, 0.4 - tol);
}

TEST(EventLocator, NonlinearGuardToEventTol) {
  // cos(t) - 0.5 crosses at pi/3 inside (1, 1.2]: the result is within event_tol of it, at
  // several tolerances (the locator stops once the bracket is below event_tol).
  auto g = [](int i, double t) { return i == 3 ? std::cos(t) - 0.5 : 1.0; };
  for (double tol : {1e-4, 1e-8, 1e-12}) {
    const Crossing c = locate(g, {1.0, 1.2, 1.0, 0.2}, tol);
    EXPECT_EQ(c.guard, 3);
    EXPECT_NEAR(c.t, std::acos(0.5), tol) << "event_tol " << tol;
    EXPECT_LE(std::cos(c.t) - 0.5, 0.0);  // the returned time is on the far side of the root
  }
}

TEST(EventLocator, QuarticOfTheDenseOutput) {
  // p(s) = (0.3 - s)(1 + s^3) = 0.3 - s + 0.3 s^3 - s^4 on t = 1 + 2 s: the root s = 0.3 is at
  // t = 1.6. The guard is never evaluated at t (guard_at would return +inf and miss it).
  const std::array<double, 5> p{0.3, -1.0, 0.0, 0.3, -1.0};
  GuardValues start{}, end{};
  start.fill(1.0);
  end.fill(1.0);
  start[0] = quartic(p, 0.0);
  end[0] = quartic(p, 1.0);
  auto eligible = [](int, double, double) { return true; };
  auto polynomial = [&](int i, std::array<double, 5>& poly) {
    if (i != 0) return false;
    poly = p;
    return true;
  };
  auto guard_at = [](int, double) { return kInf; };
  const double tol = 1e-10;
  const Crossing c = find_earliest_crossing(start, end, {1.0, 3.0, 1.0, 2.0}, tol, eligible, polynomial, guard_at);
  EXPECT_EQ(c.guard, 0);
  EXPECT_NEAR(c.t, 1.6, 2 * tol);
}

TEST(EventLocator, GuardStartingAtZeroIsFoundOnItsReturn) {
  // t (0.5 - t) starts at zero (theta = 0 just after an impact), is positive on (0, 0.5) and
  // returns at 0.5: the 16-point scan brackets the return, not the start.
  auto g = [](int i, double t) { return i == 0 ? t * (0.5 - t) : 1.0; };
  const Crossing c = locate(g, {0.0, 1.0, 0.0, 1.0}, 1e-12);
  EXPECT_EQ(c.guard, 0);
  EXPECT_NEAR(c.t, 0.5, 1e-12);
}

TEST(EventLocator, GuardThatNeverEntersItsModeIsImmediate) {
  // -t: zero at the start and negative at every scan point: the event is at the step's start.
  auto g = [](int i, double t) { return i == 4 ? -t : 1.0; };
  const Crossing c = locate(g, {2.0, 3.0, 2.0, 1.0}, 1e-12);
  EXPECT_EQ(c.guard, 4);
  EXPECT_EQ(c.t, 2.0);
}

TEST(EventLocator, NoCrossingAndIneligibleGuards) {
  auto g = [](int i, double t) { return i == 1 ? 0.5 - t : 1.0; };
  GuardValues start{}, end{};
  for (int i = 0; i < kGuards; ++i) {
    start[static_cast<std::size_t>(i)] = g(i, 0.0);
    end[static_cast<std::size_t>(i)] = g(i, 1.0);
  }
  auto no_polynomial = [](int, std::array<double, 5>&) { return false; };
  // The mode excludes guard 1 (as a held pivot excludes the pivot-slip guard): no event.
  auto exclude_1 = [](int i, double, double) { return i != 1; };
  const Crossing none = find_earliest_crossing(start, end, {0.0, 1.0, 0.0, 1.0}, 1e-12, exclude_1, no_polynomial, g);
  EXPECT_EQ(none.guard, -1);
  EXPECT_EQ(none.t, kInf);
  // A step that ends before the root: no event either.
  const Crossing early = locate(g, {0.0, 0.25, 0.0, 0.25}, 1e-12);
  EXPECT_EQ(early.guard, -1);
}

TEST(EventLocator, BracketNeverNarrowerThanTheSpacingOfDoubles) {
  // At t ~ 1e9 s the spacing of doubles is 1.2e-7 s: an event_tol of 1e-15 cannot be met, and
  // the locator stops at 8 ulp instead of iterating to its hang guard.
  const double t0 = 1e9;
  auto g = [&](int i, double t) { return i == 0 ? (t0 + 0.3) - t : 1.0; };
  const Crossing c = locate(g, {t0, t0 + 1.0, t0, 1.0}, 1e-15);
  EXPECT_EQ(c.guard, 0);
  EXPECT_NEAR(c.t, t0 + 0.3, 8 * (std::nextafter(t0 + 1.0, kInf) - (t0 + 1.0)));
}

}  // namespace
}  // namespace plinth::detail
