#include "plinth/objects/intensity.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "plinth/objects/body.hpp"  // kStandardGravity

namespace plinth {
namespace {

// Largest |d(tau)| inside a segment where d is the cubic displacement under linear
// acceleration: extrema of d sit where the (quadratic) velocity vanishes.
double segment_peak_displacement(double d0, double v0, double a0, double a1, double h) {
  const double j = (a1 - a0) / h;  // jerk
  const auto d_at = [&](double tau) { return d0 + tau * (v0 + tau * (a0 / 2.0 + tau * j / 6.0)); };
  double peak = 0.0;
  // v(tau) = v0 + a0 tau + j tau^2 / 2 = 0
  const auto consider = [&](double tau) {
    if (tau > 0.0 && tau < h) peak = std::max(peak, std::abs(d_at(tau)));
  };
  if (j == 0.0) {
    if (a0 != 0.0) consider(-v0 / a0);
  } else {
    const double disc = a0 * a0 - 2.0 * j * v0;
    if (disc >= 0.0) {
      const double sq = std::sqrt(disc);
      // Stable quadratic roots (no cancellation between -a0 and sq).
      const double q = -(a0 + std::copysign(sq, a0));
      if (q != 0.0) {
        consider(q / j);
        consider(2.0 * v0 / q);
      }
    }
  }
  return peak;
}

}  // namespace

IntensityMeasures intensity_measures(const GroundMotion& motion) {
  validate(motion);
  IntensityMeasures im;
  const std::vector<double>& t = motion.time_s;
  const std::vector<double>& a = motion.accel_h_mps2;
  const std::size_t n = t.size();
  im.duration_s = t.back() - t.front();

  // Piecewise-linear a: extremes of |a| are at samples; the first one counts.
  for (std::size_t k = 0; k < n; ++k) {
    if (std::abs(a[k]) > im.pga_mps2) {
      im.pga_mps2 = std::abs(a[k]);
      im.pga_time_s = t[k];
    }
  }
  if (im.pga_mps2 == 0.0) im.pga_time_s = t.front();
  for (double av : motion.accel_v_mps2) im.pga_v_mps2 = std::max(im.pga_v_mps2, std::abs(av));

  // Exact integration of the linear segments, from rest at the first sample. Husid curve
  // H_k = integral of a^2 up to t_k (exact: h (a0^2 + a0 a1 + a1^2) / 3 per segment).
  std::vector<double> husid(n, 0.0);
  double v = 0.0, d = 0.0;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double h = t[k + 1] - t[k];
    const double a0 = a[k], a1 = a[k + 1];
    // |v| peaks inside a segment only where a changes sign: v(tau*) with a(tau*) = 0.
    if ((a0 < 0.0 && a1 > 0.0) || (a0 > 0.0 && a1 < 0.0)) {
      const double tau = h * a0 / (a0 - a1);
      im.pgv_mps = std::max(im.pgv_mps, std::abs(v + a0 * tau / 2.0));  // a linear -> mean a0/2 over [0, tau]
    }
    im.pgd_m = std::max(im.pgd_m, segment_peak_displacement(d, v, a0, a1, h));
    d += h * v + h * h * (2.0 * a0 + a1) / 6.0;
    v += h * (a0 + a1) / 2.0;
    im.pgv_mps = std::max(im.pgv_mps, std::abs(v));
    im.pgd_m = std::max(im.pgd_m, std::abs(d));
    husid[k + 1] = husid[k] + h * (a0 * a0 + a0 * a1 + a1 * a1) / 3.0;
  }
  const double total = husid.back();
  im.arias_intensity_mps = std::numbers::pi / (2.0 * kStandardGravity) * total;

  // D5-95 from the Husid curve, linearly interpolated between samples (Trifunac & Brady 1975).
  if (total > 0.0) {
    const auto crossing = [&](double fraction) {
      const double level = fraction * total;
      const auto it = std::lower_bound(husid.begin(), husid.end(), level);
      const std::size_t k = static_cast<std::size_t>(it - husid.begin());  // H_k >= level, k >= 1
      if (k == 0) return t.front();
      const double h0 = husid[k - 1], h1 = husid[k];
      return t[k - 1] + (t[k] - t[k - 1]) * (level - h0) / (h1 - h0);
    };
    im.significant_duration_s = crossing(0.95) - crossing(0.05);
  }
  return im;
}

}  // namespace plinth
