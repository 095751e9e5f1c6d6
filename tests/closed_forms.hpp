#pragma once
// Closed forms that tests in more than one folder check the solver against.
#include <cmath>
#include <numbers>

#include "plinth/objects/body.hpp"

namespace plinth::testing {

// Linearised one-sine pulse a = A sin(w t) on [0, 2 pi / w]: uplift at sin(w t0) = g alpha / A,
// then phi = alpha - K sin(w t) + C1 cosh p(t - t0) + C2 sinh p(t - t0), K = p^2 A / (g (w^2 + p^2)).
// Overturning without an impact when phi' + p (phi - alpha) >= 0 at the end of the pulse.
// pulse_cycles = 1 for the one-sine pulse, 0.5 for Housner's half-sine pulse (the same
// sine, ending at T = pi / w).
inline double one_sine_no_impact_threshold(double alpha, double p, double w, double pulse_cycles = 1.0) {
  auto margin = [&](double A) {
    const double t0 = std::asin(kStandardGravity * alpha / A) / w;
    const double K = p * p * A / (kStandardGravity * (w * w + p * p));
    const double C1 = -alpha + K * std::sin(w * t0), C2 = K * w * std::cos(w * t0) / p;
    const double T = pulse_cycles * 2 * std::numbers::pi / w, u = T - t0;
    const double phi = alpha - K * std::sin(w * T) + C1 * std::cosh(p * u) + C2 * std::sinh(p * u);
    const double dphi = -K * w * std::cos(w * T) + p * (C1 * std::sinh(p * u) + C2 * std::cosh(p * u));
    return dphi + p * (phi - alpha);
  };
  double lo = kStandardGravity * alpha * 1.0000001, hi = 100 * kStandardGravity * alpha;
  while (hi - lo > 1e-12 * hi) (margin(0.5 * (lo + hi)) >= 0 ? hi : lo) = 0.5 * (lo + hi);
  return hi;
}

// Time for theta to go from 0 to theta_max (or back) in nonlinear free rocking of a block,
// theta'' = -p^2 sin(alpha - theta): the integral of dtheta / sqrt(2 p^2 (cos(alpha - theta) -
// cos(alpha - theta_max))), with theta = theta_max (1 - u^2) to remove the end singularity.
// The integrand is then smooth in u, so the midpoint rule's error is a series in 1/n^2 and one
// Richardson step (n = 4000, 8000) leaves ~1e-14 relative.
inline double quarter_time(double alpha, double p, double theta_max) {
  auto midpoint = [&](int n) {
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      const double u = (i + 0.5) / n;
      const double th = theta_max * (1 - u * u);
      // cos(alpha - theta_max) - cos(alpha - th) as a product, free of cancellation near u = 0.
      const double gap = 2 * std::sin(alpha - 0.5 * (theta_max + th)) * std::sin(0.5 * theta_max * u * u);
      sum += 2 * theta_max * u / std::sqrt(2 * p * p * gap);
    }
    return sum / n;
  };
  return (4.0 * midpoint(8000) - midpoint(4000)) / 3.0;
}

}  // namespace plinth::testing
