// The exact piecewise-linear oscillator (Nigam & Jennings 1969, objects/spectra.hpp) against
// closed forms: a linear ramp, a sampled harmonic (by superposition of closed-form ramp
// responses, and against the continuous harmonic's closed form as the sampling is refined),
// and a fine-step Runge-Kutta integration of a real record.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "plinth/objects/motion_readers.hpp"
#include "plinth/objects/spectra.hpp"
#include "test_support.hpp"

namespace plinth {
namespace {

constexpr double kPi = std::numbers::pi;

// Response to the unit ramp load p/m = -tau (a_g = tau), from rest (Chopra, Dynamics of
// Structures, 4.4 with damping): u = -(1/w^2) [tau - 2 zeta/w + exp(-zeta w tau)
// ((2 zeta / w) cos wd tau - ((1 - 2 zeta^2) / wd) sin wd tau)], zero for tau < 0.
double unit_ramp_response(double tau, double w, double zeta) {
  if (tau <= 0.0) return 0.0;
  const double wd = w * std::sqrt(1 - zeta * zeta);
  return -(tau - 2 * zeta / w +
           std::exp(-zeta * w * tau) * (2 * zeta / w * std::cos(wd * tau) - (1 - 2 * zeta * zeta) / wd * std::sin(wd * tau))) /
         (w * w);
}

double max_abs(const std::vector<double>& v) {
  double p = 0;
  for (double x : v) p = std::max(p, std::abs(x));
  return p;
}

// A ramp a_g = s t sampled at uneven times is one linear function: the states at the samples
// equal the closed form to rounding. 1e-10 of the peak leaves room for the ~1e3 steps' rounding.
TEST(Oscillator, LinearRampMatchesTheClosedForm) {
  for (double zeta : {0.0, 0.02, 0.05, 0.3}) {
    for (double T : {0.05, 0.4, 2.0}) {
      const double w = 2 * kPi / T, s = 1.7;
      std::vector<double> t{0.0}, a{0.0};
      for (int k = 1; k <= 1000; ++k) {
        t.push_back(t.back() + 0.003 * (1.0 + 0.5 * std::sin(0.37 * k)));  // uneven steps
        a.push_back(s * t.back());
      }
      const auto r = oscillator_response(t, a, T, zeta);
      std::vector<double> exact(t.size());
      for (std::size_t k = 0; k < t.size(); ++k) exact[k] = s * unit_ramp_response(t[k], w, zeta);
      const double scale = max_abs(exact);
      for (std::size_t k = 0; k < t.size(); ++k) {
        ASSERT_NEAR(r.displacement_m[k], exact[k], 1e-10 * scale) << "zeta " << zeta << " T " << T << " k " << k;
      }
      // Absolute acceleration u'' + a_g from the equation of motion; for the ramp u'' + a_g =
      // -2 zeta w u' - w^2 u, checked through the velocity by a central difference of the closed
      // form (step 1e-6 s: error ~ (w h)^2 / 6 < 1e-8 relative).
      const double h = 1e-6, tk = t[500];
      const double v_exact = s * (unit_ramp_response(tk + h, w, zeta) - unit_ramp_response(tk - h, w, zeta)) / (2 * h);
      EXPECT_NEAR(r.velocity_mps[500], v_exact, 1e-7 * max_abs(r.velocity_mps));
    }
  }
}

// A harmonic a_g = A sin(W t) sampled at N points per cycle is a piecewise-linear function
// a = sum_k c_k (t - t_k)_+ (c_k the slope changes), so its exact response is the superposition
// sum_k c_k R(t - t_k) of closed-form ramp responses: an independent evaluation. Cancellation in
// that sum costs ~(W t_end)^2 ~ 1e3 in rounding, hence 1e-10 of the peak.
TEST(Oscillator, SampledHarmonicEqualsSuperposedRampResponses) {
  const double A = 2.0, W = 2 * kPi * 1.5;
  for (double zeta : {0.0, 0.05}) {
    for (double T : {0.3, 0.667, 1.2}) {
      const double w = 2 * kPi / T;
      std::vector<double> t, a;
      const int n = 240;  // 2 cycles of the excitation, 120 samples a cycle
      for (int k = 0; k <= n; ++k) {
        t.push_back(k * (2.0 / 1.5) / n);
        a.push_back(A * std::sin(W * t.back()));
      }
      std::vector<double> slope_change(t.size(), 0.0);
      for (std::size_t k = 0; k + 1 < t.size(); ++k) {
        const double slope = (a[k + 1] - a[k]) / (t[k + 1] - t[k]);
        const double before = k == 0 ? 0.0 : (a[k] - a[k - 1]) / (t[k] - t[k - 1]);
        slope_change[k] = slope - before;
      }
      const auto r = oscillator_response(t, a, T, zeta);
      std::vector<double> exact(t.size(), 0.0);
      for (std::size_t i = 0; i < t.size(); ++i) {
        for (std::size_t k = 0; k < i; ++k) exact[i] += slope_change[k] * unit_ramp_response(t[i] - t[k], w, zeta);
      }
      const double scale = max_abs(exact);
      for (std::size_t i = 0; i < t.size(); ++i) ASSERT_NEAR(r.displacement_m[i], exact[i], 1e-10 * scale) << i;
    }
  }
}

// Against the continuous harmonic's closed form (Chopra 3.2: transient plus steady state from
// rest), the only error is the piecewise-linear reading of the sine, which is second order in
// the sample step: halving it quarters the error (ratio within [3.6, 4.4]), and at 400 samples a
// cycle it is below 1e-4 of the peak ((W dt)^2 / 12 = 2e-5 for the input itself).
TEST(Oscillator, ConvergesToTheContinuousHarmonicAtSecondOrder) {
  const double A = 1.0, W = 2 * kPi * 2.0, T = 0.6, zeta = 0.05;
  const double w = 2 * kPi / T, wd = w * std::sqrt(1 - zeta * zeta), r = W / w;
  const double den = (1 - r * r) * (1 - r * r) + (2 * zeta * r) * (2 * zeta * r);
  const double G1 = -A / (w * w) * (1 - r * r) / den, G2 = -A / (w * w) * (-2 * zeta * r) / den;
  const double C = -G2, D = (zeta * w * C - W * G1) / wd;
  auto exact = [&](double t) {
    return std::exp(-zeta * w * t) * (C * std::cos(wd * t) + D * std::sin(wd * t)) + G1 * std::sin(W * t) + G2 * std::cos(W * t);
  };
  std::vector<double> errors;
  for (int per_cycle : {50, 100, 200, 400}) {
    std::vector<double> t, a;
    const int n = per_cycle * 6;  // 3 s
    for (int k = 0; k <= n; ++k) {
      t.push_back(k * 3.0 / n);
      a.push_back(A * std::sin(W * t.back()));
    }
    const auto resp = oscillator_response(t, a, T, zeta);
    double err = 0, peak = 0;
    for (std::size_t k = 0; k < t.size(); ++k) {
      err = std::max(err, std::abs(resp.displacement_m[k] - exact(t[k])));
      peak = std::max(peak, std::abs(exact(t[k])));
    }
    errors.push_back(err / peak);
  }
  for (std::size_t i = 0; i + 1 < errors.size(); ++i) {
    EXPECT_GT(errors[i] / errors[i + 1], 3.6) << i;
    EXPECT_LT(errors[i] / errors[i + 1], 4.4) << i;
  }
  EXPECT_LT(errors.back(), 1e-4);
}

// A real record (Loma Prieta, Gilroy, 5 ms samples) against classical RK4 at 1/20 of the sample
// step on the same piecewise-linear input: RK4's error there is ~(w h)^4 per cycle, < 1e-9 of the
// peak for T >= 0.1 s, so 1e-7 bounds the states; the spectral peak of the exact integration
// may only exceed RK4's sampled peak, by at most the sampling bound (w h)^2 / 8 < 4e-5.
TEST(Oscillator, MatchesAFineStepIntegrationOfARealRecord) {
  const auto dir = testing::records_dir();
  if (!dir) GTEST_SKIP() << "no records folder";
  const GroundMotion m = read_peer_at2(*dir / "at2" / "RSN763_LOMAP_GIL067.AT2");
  for (double T : {0.1, 0.5, 2.0}) {
    const double zeta = 0.05, w = 2 * kPi / T;
    const auto r = oscillator_response(m.time_s, m.accel_h_mps2, T, zeta);
    auto f = [&](double ag, double u, double v, double& du, double& dv) {
      du = v;
      dv = -ag - 2 * zeta * w * v - w * w * u;
    };
    double u = 0, v = 0, peak = 0, max_err = 0;
    const int sub = 20;
    for (std::size_t i = 0; i + 1 < m.size(); ++i) {
      const double dt = m.time_s[i + 1] - m.time_s[i], h = dt / sub;
      const double a0 = m.accel_h_mps2[i], s = (m.accel_h_mps2[i + 1] - a0) / dt;
      for (int k = 0; k < sub; ++k) {
        const double tau = k * h;
        double k1u, k1v, k2u, k2v, k3u, k3v, k4u, k4v;
        f(a0 + s * tau, u, v, k1u, k1v);
        f(a0 + s * (tau + h / 2), u + h / 2 * k1u, v + h / 2 * k1v, k2u, k2v);
        f(a0 + s * (tau + h / 2), u + h / 2 * k2u, v + h / 2 * k2v, k3u, k3v);
        f(a0 + s * (tau + h), u + h * k3u, v + h * k3v, k4u, k4v);
        u += h / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
        v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
        peak = std::max(peak, std::abs(u));
      }
      max_err = std::max(max_err, std::abs(u - r.displacement_m[i + 1]));
    }
    EXPECT_LT(max_err, 1e-7 * peak) << "T " << T;
    const double sd = spectral_displacement(m, T, zeta);
    EXPECT_GE(sd, peak * (1 - 1e-7)) << T;
    const double h = 0.005 / sub;
    EXPECT_LE(sd, peak * (1 + (w * h) * (w * h) / 8 + 1e-7)) << T;
  }
}

// The peak is exact, not sampled: a step load held for 10.3 periods has its first peak
// A / w^2 (1 + exp(-zeta pi / sqrt(1 - zeta^2))) between output points (Chopra 4.3), found by
// the root of the velocity to rounding, so 1e-10 (the sampled peak at T/10 steps would be off
// by up to (2 pi / 10)^2 / 8 = 5 %).
TEST(Oscillator, SpectralPeakIsTheExactMaximum) {
  for (double zeta : {0.02, 0.05, 0.2}) {
    for (double T : {0.13, 0.7, 3.1}) {
      const double A = 2.0, w = 2 * kPi / T;
      const GroundMotion m{"step", {0.0, 10.3 * T}, {A, A}, {}};
      const double expected = A / (w * w) * (1 + std::exp(-zeta * kPi / std::sqrt(1 - zeta * zeta)));
      EXPECT_NEAR(spectral_displacement(m, T, zeta) / expected, 1.0, 1e-10) << zeta << " " << T;
    }
  }
}

TEST(Oscillator, RejectsBadInput) {
  EXPECT_THROW(oscillator_response({0.0, 1.0}, {0.0, 1.0}, 0.0, 0.05), std::invalid_argument);
  EXPECT_THROW(oscillator_response({0.0, 1.0}, {0.0, 1.0}, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(oscillator_response({0.0}, {0.0}, 1.0, 0.05), std::invalid_argument);
  EXPECT_THROW(oscillator_response({0.0, 0.0}, {0.0, 1.0}, 1.0, 0.05), std::invalid_argument);
  EXPECT_THROW(log_spaced_periods(1.0, 0.5, 10), std::invalid_argument);
  const auto p = log_spaced_periods(0.1, 10.0, 3);
  EXPECT_DOUBLE_EQ(p[1], 1.0);
}

}  // namespace
}  // namespace plinth
