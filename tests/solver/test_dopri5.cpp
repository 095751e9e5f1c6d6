// The integrator's internals that event location and step control rest on (solver/src/dopri5.hpp,
// header-only): the dense output as a quartic, the Newton crossing of an angle guard, the
// controller's x^(-1/5), a step's order on an ODE with a known solution, and which components its
// error norm covers.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <type_traits>

#include "dopri5.hpp"

namespace plinth::detail {
namespace {

DenseStep random_step(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  DenseStep d;  // t0 = 0, h = 1: t is s, so only the expansion's round-off is compared
  d.t0 = 0.0;
  d.h = 1.0;
  d.n = 5;
  for (int i = 0; i < d.n; ++i) {
    d.r1[i] = u(rng);
    d.r2[i] = u(rng);
    d.r3[i] = u(rng);
    d.r4[i] = u(rng);
    d.r5[i] = u(rng);
  }
  return d;
}

TEST(DenseOutput, QuarticCoefficientsGiveTheInterpolant) {
  // Expanding the nested Hermite form into powers of s changes only round-off: coefficients are
  // O(1) here, so 1e-14 absolute is a few ulps of the largest term.
  std::mt19937 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const DenseStep d = random_step(rng);
    for (int i = 0; i < d.n; ++i) {
      for (double sign : {1.0, -1.0}) {
        const auto c = d.component_polynomial(i, sign);
        for (int k = 0; k <= 20; ++k) {
          const double s = k / 20.0;
          StateVec y{};
          d.eval(d.t0 + s * d.h, y);
          EXPECT_NEAR(quartic(c, s), sign * y[i], 1e-14) << "trial " << trial << " component " << i << " s " << s;
        }
      }
    }
  }
}

TEST(DenseOutput, QuarticDerivativeIsExact) {
  // p'(s) of p(s) = s^4 - 2 s^3 + 0.5 s - 0.25 is 4 s^3 - 6 s^2 + 0.5.
  const std::array<double, 5> c{-0.25, 0.5, 0.0, -2.0, 1.0};
  for (double s : {0.0, 0.3, 0.5, 0.9, 1.0}) {
    double dp = 0.0;
    const double p = quartic(c, s, dp);
    EXPECT_NEAR(p, s * s * s * s - 2 * s * s * s + 0.5 * s - 0.25, 1e-15);
    EXPECT_NEAR(dp, 4 * s * s * s - 6 * s * s + 0.5, 1e-15);
  }
}

TEST(BracketCrossing, ShrinksToTheToleranceAroundAKnownRoot) {
  // p(s) = A (r - s)(s^2 + b s + q) with the quadratic factor positive: one crossing at r.
  // The result must keep the sign change (p(sa) > 0 >= p(sb)), contain r to round-off (4 ulp
  // of s) and be no wider than tol, for tolerances from 1e-3 down to 1e-12 of the step.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> root(0.01, 0.99), coef(-1.0, 1.0), scale(1e-6, 1.0);
  for (int trial = 0; trial < 400; ++trial) {
    const double r = root(rng), b = coef(rng), q = 0.3 + b * b / 4 + std::abs(coef(rng)), A = scale(rng);
    // (r - s)(s^2 + b s + q) = r q + (r b - q) s + (r - b) s^2 - s^3
    const std::array<double, 5> c{A * r * q, A * (r * b - q), A * (r - b), -A, 0.0};
    for (double tol : {1e-3, 1e-6, 1e-9, 1e-12}) {
      double sa = 0.0, sb = 1.0;
      bracket_crossing(c, sa, sb, quartic(c, 0.0), quartic(c, 1.0), tol);
      EXPECT_LE(sb - sa, tol) << "trial " << trial;
      EXPECT_GT(quartic(c, sa), 0.0) << "trial " << trial;
      EXPECT_LE(quartic(c, sb), 0.0) << "trial " << trial;
      EXPECT_LE(sa, r + 1e-15) << "trial " << trial;
      EXPECT_GE(sb, r - 1e-15) << "trial " << trial;
    }
  }
}

TEST(BracketCrossing, KeepsABracketThatHoldsSeveralCrossings) {
  // Three crossings in (0, 1): any one is a valid answer, but the bracket must stay one.
  // p(s) = (0.2 - s)(0.5 - s)(0.8 - s), positive at 0 and negative at 1.
  const std::array<double, 5> c{0.08, -0.66, 1.5, -1.0, 0.0};
  double sa = 0.0, sb = 1.0;
  bracket_crossing(c, sa, sb, quartic(c, 0.0), quartic(c, 1.0), 1e-10);
  EXPECT_LE(sb - sa, 1e-10);
  EXPECT_GT(quartic(c, sa), 0.0);
  EXPECT_LE(quartic(c, sb), 0.0);
  const double nearest = std::min({std::abs(sa - 0.2), std::abs(sa - 0.5), std::abs(sa - 0.8)});
  EXPECT_LT(nearest, 1e-9);
}

TEST(InverseFifthRoot, IsWithinATenthOfAPercentOverTheControllersRange) {
  // The controller needs err^(-1/5) for err from (0.9/5)^5 ~ 2e-4 up (and up to 1e10 for a
  // non-finite error); 1e-3 relative moves a step size by 0.1 %.
  double worst = 0.0;
  for (double lx = -12.0; lx <= 10.0; lx += 1e-3) {
    const double x = std::pow(10.0, lx);
    worst = std::max(worst, std::abs(inverse_fifth_root(x) / std::pow(x, -0.2) - 1.0));
  }
  EXPECT_LT(worst, 1e-3);
}

TEST(Dopri5Step, LocalErrorIsFifthOrder) {
  // y'' = -y from (1, 0): one step of h has local error C h^6 in y (order 5), so halving h
  // divides it by 2^6 = 64; the measured ratio must be within 20 % of that. A loose rtol makes
  // the controller accept the first attempt at every h.
  auto rhs = [](double, const StateVec& y, StateVec& d) {
    d[0] = y[1];
    d[1] = -y[0];
    return true;
  };
  double previous = 0.0;
  for (double h : {0.4, 0.2, 0.1, 0.05}) {
    double t = 0.0, step = h;
    StateVec y{1.0, 0.0}, dy{0.0, -1.0};
    DenseStep out;
    StepperStats stats;
    ASSERT_TRUE((dopri5_step<2, 2>(rhs, 1.0, 1.0, t, y, dy, step, h, out, stats)));
    ASSERT_EQ(stats.rejected, 0);
    ASSERT_DOUBLE_EQ(t, h);
    const double err = std::abs(y[0] - std::cos(h));
    if (previous > 0.0) {
      EXPECT_NEAR(previous / err, 64.0, 0.2 * 64.0) << "h " << h;
    }
    previous = err;
    // The dense output at the step's midpoint is 4th order: well inside the step's own error
    // scale h^5 for these h.
    StateVec mid{};
    out.eval(0.5 * h, mid);
    EXPECT_NEAR(mid[0], std::cos(0.5 * h), std::pow(h, 5)) << "h " << h;
  }
}


TEST(Dopri5Step, NeverAcceptsANonFiniteStage) {
  // A right-hand side may leave finiteness to the error norm (rock's does): a stage that turns
  // NaN must make the step fail, not be accepted with a NaN state. std::max in the norm used to
  // drop the NaN and accept it.
  auto rhs = [](double, const StateVec&, StateVec& d) {
    d[0] = std::nan("");
    return true;
  };
  StateVec y{}, dy{};
  y[0] = 1.0;
  dy[0] = 1.0;
  double t = 0.0, h = 0.1;
  DenseStep out;
  StepperStats stats;
  EXPECT_FALSE((dopri5_step<1, 1>(rhs, 1e-8, 1e-10, t, y, dy, h, 0.1, out, stats)));
  EXPECT_EQ(t, 0.0);
  EXPECT_EQ(stats.accepted, 0);
  EXPECT_EQ(y[0], 1.0);
}

TEST(Dopri5Step, ErrorNormCoversTheCheckedComponentsOnly) {
  // y0' = 1 is integrated exactly; y1' = 7 t^6 is not (the 5(4) error estimate vanishes only
  // for a polynomial y' of degree <= 3), so with rtol 1e-10 a step of 1 is far too long for y1.
  // Left out of the norm (checked = 1, as rock leaves out cos and sin), y1 cannot shorten the
  // step; in it, it must.
  auto rhs = [](double t, const StateVec&, StateVec& d) {
    d[0] = 1.0;
    d[1] = 7.0 * std::pow(t, 6);
    return true;
  };
  auto rejections = [&](auto checked) {
    StateVec y{}, dy{1.0, 0.0};
    double t = 0.0, h = 1.0;
    DenseStep out;
    StepperStats stats;
    EXPECT_TRUE((dopri5_step<2, 2, decltype(checked)::value>(rhs, 1e-10, 1e-12, t, y, dy, h, 1.0, out, stats)));
    return stats.rejected;
  };
  EXPECT_EQ(rejections(std::integral_constant<int, 1>{}), 0);
  EXPECT_GT(rejections(std::integral_constant<int, 2>{}), 0);
}

}  // namespace
}  // namespace plinth::detail
