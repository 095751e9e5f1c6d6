#pragma once
// Dormand-Prince 5(4) with its 4th-order dense output (Hairer, Norsett & Wanner, "Solving
// ODEs I", II.5; coefficients of DOPRI5). Written for this solver rather than taken from
// Boost.Odeint because every step must end exactly on the next ground-motion sample (the
// forcing has a kink there) and the events are located on the same interpolant; with a
// fixed-size state it allocates nothing. Error control: the scaled max norm of the 5(4)
// difference over the first `checked` components (see dopri5_step).

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace plinth::detail {

inline constexpr int kMaxState = 9;
using StateVec = std::array<double, kMaxState>;

// The dense output of one step: y(t0 + s h) = r1 + s (r2 + (1 - s) (r3 + s (r4 + (1 - s) r5))).
// dopri5_step leaves the step's ends and stages (`pending`); the coefficients are formed from them
// on first use, since most steps have no event or output inside them.
struct DenseStep {
  double t0 = 0.0, h = 0.0;
  int n = 0;
  StateVec y0{}, y1{}, k1{}, k3{}, k4{}, k5{}, k6{}, k7{};
  mutable bool pending = false;
  mutable StateVec r1{}, r2{}, r3{}, r4{}, r5{};

  void settle() const;
  double t1() const { return t0 + h; }
  void eval(double t, StateVec& y) const {
    settle();
    const double s = h > 0.0 ? (t - t0) / h : 0.0;
    const double s1 = 1.0 - s;
    for (int i = 0; i < n; ++i)
      y[i] = r1[i] + s * (r2[i] + s1 * (r3[i] + s * (r4[i] + s1 * r5[i])));
  }
  // An upper bound of |y_i| on the whole step: with s, 1 - s in [0, 1] and s (1 - s) <= 1/4.
  double bound(int i) const {
    settle();
    return std::abs(r1[i]) + std::abs(r2[i]) + 0.25 * (std::abs(r3[i]) + std::abs(r4[i]) + std::abs(r5[i]));
  }
  // sign * y_i as a polynomial in s = (t - t0) / h: coefficients of s^0 ... s^4.
  std::array<double, 5> component_polynomial(int i, double sign) const {
    settle();
    return {sign * r1[i], sign * (r2[i] + r3[i]), sign * (r4[i] + r5[i] - r3[i]), sign * (-r4[i] - 2.0 * r5[i]),
            sign * r5[i]};
  }
};

// p(s) and p'(s) of a quartic by Horner's rule.
inline double quartic(const std::array<double, 5>& c, double s, double& dp) {
  double p = c[4];
  dp = 0.0;
  for (int k = 3; k >= 0; --k) {
    dp = dp * s + p;
    p = p * s + c[static_cast<std::size_t>(k)];
  }
  return p;
}
inline double quartic(const std::array<double, 5>& c, double s) {
  double dp = 0.0;
  return quartic(c, s, dp);
}

// Shrinks [sa, sb], with p(sa) = pa > 0 >= p(sb) = pb, to width <= tol around a crossing of
// the quartic: Newton steps from the false-position point, kept inside the bracket (bisection
// where one would leave it). Once a step is below tol / 4 the iterate is far closer than tol
// (Newton converges quadratically), so the next evaluation goes tol / 4 beyond it to close the
// bracket from the other side. About 4 evaluations a root (4.3 on the throughput scenes)
// against 6 Illinois steps.
inline void bracket_crossing(const std::array<double, 5>& c, double& sa, double& sb, double pa, double pb,
                             double tol) {
  double x = sa + (sb - sa) * pa / (pa - pb);
  for (int it = 0; it < 100 && sb - sa > tol; ++it) {
    if (!(x > sa && x < sb)) x = 0.5 * (sa + sb);
    double dp = 0.0;
    const double p = quartic(c, x, dp);
    if (p > 0.0) sa = x;
    else sb = x;
    const double step = dp != 0.0 ? -p / dp : 0.0;
    x = std::abs(step) < 0.25 * tol ? x + step + std::copysign(0.25 * tol, p > 0.0 ? 1.0 : -1.0) : x + step;
  }
}

// x^(-1/5) for finite x > 0, to 1e-3 relative: the bits' exponent divided by -5 as the first
// guess (relative error below 0.07), then two Newton steps on y^-5 = x. Ample for a step-size
// factor, and a fraction of pow's cost (bench/README, "why the rocking hot path looks as it does").
inline double inverse_fifth_root(double x) {
  constexpr std::int64_t kOne = 0x3FF0000000000000;  // the bits of 1.0
  double y = std::bit_cast<double>(kOne - (std::bit_cast<std::int64_t>(x) - kOne) / 5);
  for (int k = 0; k < 2; ++k) {
    const double y2 = y * y;
    y *= 1.2 - 0.2 * x * y2 * y2 * y;
  }
  return y;
}

// The Dormand-Prince 5(4) tableau: nodes c, stages a, error weights e (5th minus 4th order)
// and the dense output's r5 weights d (Hairer's DOPRI5).
struct Dopri5 {
  static constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  static constexpr double a21 = 1.0 / 5;
  static constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
  static constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
  static constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
  static constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                          a65 = -5103.0 / 18656;
  static constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784,
                          a76 = 11.0 / 84;
  static constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                          e6 = 22.0 / 525, e7 = -1.0 / 40;
  static constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                          d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                          d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
};

// Elementary controller with safety 0.9 and factor limits [0.2, 5] (Hairer's defaults). Below
// (0.9 / 5)^5 the factor is clamped at 5 anyway (steps cut at the samples are often far more
// accurate than asked).
inline double step_factor(double err) {
  constexpr double kErrAtMaxGrowth = 0.18 * 0.18 * 0.18 * 0.18 * 0.18;
  return err <= kErrAtMaxGrowth ? 5.0 : std::clamp(0.9 * inverse_fifth_root(err), 0.2, 5.0);
}

// Below h_min a step no longer advances t reliably; only the last bit of an interval may be
// shorter (h_max itself).
inline double min_step(double t, double h_max) {
  return std::min(64.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(t)), h_max);
}

inline void DenseStep::settle() const {
  if (!pending) return;
  pending = false;
  using T = Dopri5;
  for (int i = 0; i < n; ++i) {
    r1[i] = y0[i];
    r2[i] = y1[i] - y0[i];
    r3[i] = h * k1[i] - r2[i];
    r4[i] = r2[i] - h * k7[i] - r3[i];
    r5[i] = h * (T::d1 * k1[i] + T::d3 * k3[i] + T::d4 * k4[i] + T::d5 * k5[i] + T::d6 * k6[i] + T::d7 * k7[i]);
  }
}

struct StepperStats {
  int accepted = 0, rejected = 0, rhs = 0;
};

// One adaptive step attempt loop from (t, y, dydt) with proposed size h (<= h_max), for a
// state of n components of which the first `controlled` are the motion's (compile-time sizes,
// so that the stage loops unroll). The rest are quadratures: the right-hand side must not read
// them, so the inner stages leave them out. The error norm is over the first `checked` of the
// motion's components: those after them must be functions of these that the ODE carries (rock's
// cos and sin theta, whose local error is theta's).
// On return: `out` holds the dense step, y/dydt the new state (FSAL), h the proposed next size.
// Returns false when the step size underflows or the RHS fails.
template <int n, int controlled, int checked = controlled, class Rhs>
bool dopri5_step(Rhs& rhs, double rtol, double atol, double& t, StateVec& y, StateVec& dydt, double& h,
                 double h_max, DenseStep& out, StepperStats& stats) {
  static_assert(0 < checked && checked <= controlled && controlled <= n && n <= kMaxState);
  using T = Dopri5;
  // The stages the dense output needs are kept in it.
  StateVec k2, ys;
  StateVec &k3 = out.k3, &k4 = out.k4, &k5 = out.k5, &k6 = out.k6, &k7 = out.k7, &y1 = out.y1;
  const StateVec& k1 = dydt;
  if (!(h_max > 0.0)) return false;
  const double h_min = min_step(t, h_max);
  h = std::clamp(h, h_min, h_max);
  for (int attempt = 0; attempt < 80; ++attempt) {
    if (h < h_min) return false;
    // The stages are a chain: each state waits for the previous stage's derivative. With h
    // folded into the coefficients and the newest derivative added last, a state is a multiply
    // and an add away from it (h (a1 k1 + ...) put four operations there); the older terms are
    // summed while the previous stage still computes (its figure: bench/README).
    const double h21 = h * T::a21, h31 = h * T::a31, h32 = h * T::a32, h41 = h * T::a41, h42 = h * T::a42,
                 h43 = h * T::a43, h51 = h * T::a51, h52 = h * T::a52, h53 = h * T::a53, h54 = h * T::a54,
                 h61 = h * T::a61, h62 = h * T::a62, h63 = h * T::a63, h64 = h * T::a64, h65 = h * T::a65,
                 h71 = h * T::a71, h73 = h * T::a73, h74 = h * T::a74, h75 = h * T::a75, h76 = h * T::a76;
    for (int i = 0; i < controlled; ++i) ys[i] = y[i] + h21 * k1[i];
    if (!rhs(t + T::c2 * h, ys, k2)) return false;
    for (int i = 0; i < controlled; ++i) ys[i] = (y[i] + h31 * k1[i]) + h32 * k2[i];
    if (!rhs(t + T::c3 * h, ys, k3)) return false;
    for (int i = 0; i < controlled; ++i) ys[i] = ((y[i] + h41 * k1[i]) + h42 * k2[i]) + h43 * k3[i];
    if (!rhs(t + T::c4 * h, ys, k4)) return false;
    for (int i = 0; i < controlled; ++i) ys[i] = (((y[i] + h51 * k1[i]) + h52 * k2[i]) + h53 * k3[i]) + h54 * k4[i];
    if (!rhs(t + T::c5 * h, ys, k5)) return false;
    for (int i = 0; i < controlled; ++i)
      ys[i] = ((((y[i] + h61 * k1[i]) + h62 * k2[i]) + h63 * k3[i]) + h64 * k4[i]) + h65 * k5[i];
    if (!rhs(t + h, ys, k6)) return false;
    for (int i = 0; i < n; ++i) y1[i] = ((((y[i] + h71 * k1[i]) + h73 * k3[i]) + h74 * k4[i]) + h75 * k5[i]) + h76 * k6[i];
    if (!rhs(t + h, y1, k7)) return false;
    stats.rhs += 6;

    double err = 0.0;
    for (int i = 0; i < checked; ++i) {
      const double e =
          h * (T::e1 * k1[i] + T::e3 * k3[i] + T::e4 * k4[i] + T::e5 * k5[i] + T::e6 * k6[i] + T::e7 * k7[i]);
      const double scale = atol + rtol * std::max(std::abs(y[i]), std::abs(y1[i]));
      const double x = std::abs(e) / scale;
      err = err > x ? err : x;  // not std::max, which would drop a NaN x
    }
    if (!std::isfinite(err)) err = 1e10;  // a non-finite stage (a right-hand side may leave it to this)
    const double factor = step_factor(err);
    if (err <= 1.0) {
      out.t0 = t;
      out.h = h;
      out.n = n;
      for (int i = 0; i < n; ++i) {
        out.y0[i] = y[i];
        out.k1[i] = k1[i];
        y[i] = y1[i];  // the n components only
        dydt[i] = k7[i];
      }
      out.pending = true;
      t += h;
      ++stats.accepted;
      h *= factor;
      return true;
    }
    ++stats.rejected;
    h *= std::min(1.0, factor);
  }
  return false;
}

}  // namespace plinth::detail
