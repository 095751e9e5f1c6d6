#include "plinth/objects/motion_pair.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "plinth/objects/spectra.hpp"

namespace plinth {
namespace {

const std::vector<double>& second_of(const GroundMotion& m, std::vector<double>& zeros) {
  if (m.is_pair()) return m.accel_h2_mps2;
  zeros.assign(m.size(), 0.0);
  return zeros;
}

// The largest |v(tau)| for tau inside one sample interval of length h, v = v0 + a0 tau + s tau^2/2
// per component (s the slope of the linear acceleration), endpoints excluded (the caller takes
// them). Interior maxima of |v|^2 are roots of g(tau) = v . a = c0 + c1 tau + c2 tau^2 + c3 tau^3.
double segment_peak_speed(const double v0[2], const double a0[2], const double a1[2], double h) {
  const double s[2] = {(a1[0] - a0[0]) / h, (a1[1] - a0[1]) / h};
  const auto speed = [&](double tau) {
    return std::hypot(v0[0] + tau * (a0[0] + tau * s[0] / 2.0), v0[1] + tau * (a0[1] + tau * s[1] / 2.0));
  };
  if (a0[1] == 0.0 && a1[1] == 0.0 && v0[1] == 0.0) {
    // One component here: g = v a, whose root with |v| > 0 is where the linear a changes sign,
    // and v there is v0 + a0 tau / 2 (intensity_measures' expression, so that the two agree).
    if ((a0[0] < 0.0 && a1[0] > 0.0) || (a0[0] > 0.0 && a1[0] < 0.0)) {
      const double tau = h * a0[0] / (a0[0] - a1[0]);
      return std::abs(v0[0] + a0[0] * tau / 2.0);
    }
    return 0.0;
  }
  double c0 = 0.0, c1 = 0.0, c2 = 0.0, c3 = 0.0;
  for (int i = 0; i < 2; ++i) {
    c0 += v0[i] * a0[i];
    c1 += v0[i] * s[i] + a0[i] * a0[i];
    c2 += 1.5 * a0[i] * s[i];
    c3 += 0.5 * s[i] * s[i];
  }
  const auto g = [&](double tau) { return c0 + tau * (c1 + tau * (c2 + tau * c3)); };
  // g is monotone between the roots of g' = c1 + 2 c2 tau + 3 c3 tau^2: at most one root of g
  // in each such piece, bracketed by a sign change.
  double cuts[4] = {0.0, h, h, h};
  int n = 1;
  const auto cut = [&](double tau) {
    if (tau > 0.0 && tau < h) cuts[n++] = tau;
  };
  if (c3 != 0.0) {
    const double disc = 4.0 * c2 * c2 - 12.0 * c1 * c3;
    if (disc >= 0.0) {
      const double q = -0.5 * (2.0 * c2 + std::copysign(std::sqrt(disc), c2));  // no cancellation
      if (q != 0.0) {
        cut(q / (3.0 * c3));
        cut(c1 / q);
      }
    }
  } else if (c2 != 0.0) {
    cut(-c1 / (2.0 * c2));
  }
  if (n == 3 && cuts[2] < cuts[1]) std::swap(cuts[1], cuts[2]);  // (std::sort: a false -Warray-bounds)
  cuts[n] = h;
  double peak = 0.0;
  for (int k = 0; k < n; ++k) {
    double lo = cuts[k], hi = cuts[k + 1];
    if (k > 0) peak = std::max(peak, speed(lo));
    double g_lo = g(lo);
    const double g_hi = g(hi);
    if (!((g_lo < 0.0 && g_hi > 0.0) || (g_lo > 0.0 && g_hi < 0.0))) continue;
    // Bisection to adjacent doubles: |v| is stationary at the root, so its value there is
    // accurate to round-off whatever the last bits of tau.
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (!(mid > lo && mid < hi)) break;
      const double g_mid = g(mid);
      if ((g_mid < 0.0) == (g_lo < 0.0)) {
        lo = mid;
        g_lo = g_mid;
      } else {
        hi = mid;
      }
    }
    peak = std::max({peak, speed(lo), speed(hi)});
  }
  return peak;
}

}  // namespace

GroundMotion make_motion_pair(GroundMotion first, const GroundMotion& second, std::optional<double> correlation) {
  validate(first);
  validate(second);
  if (first.is_pair() || second.is_pair()) throw std::invalid_argument("a component of a pair is itself a pair");
  if (second.has_vertical()) {
    throw std::invalid_argument("the second component has a vertical channel; give the vertical with the first");
  }
  std::vector<double> a2;
  if (second.time_s == first.time_s) {
    a2 = second.accel_h_mps2;
  } else {
    a2.resize(first.size());
    for (std::size_t k = 0; k < first.size(); ++k) a2[k] = accel_h_at(second, first.time_s[k]);
  }
  if (correlation) {
    const double rho = *correlation;
    if (!(std::abs(rho) <= 1.0)) throw std::invalid_argument("correlation must be in [-1, 1]");
    const double c = std::sqrt(1.0 - rho * rho);
    for (std::size_t k = 0; k < a2.size(); ++k) a2[k] = rho * first.accel_h_mps2[k] + c * a2[k];
  }
  first.accel_h2_mps2 = std::move(a2);
  validate(first);
  return first;
}

GroundMotion second_component(const GroundMotion& pair) {
  if (!pair.is_pair()) throw std::invalid_argument("motion \"" + pair.name + "\" is not a pair");
  GroundMotion m;
  m.name = pair.name;
  m.time_s = pair.time_s;
  m.accel_h_mps2 = pair.accel_h2_mps2;
  return m;
}

GroundMotion project(const GroundMotion& motion, double psi_rad) {
  GroundMotion out;
  out.name = motion.name;
  out.time_s = motion.time_s;
  out.accel_v_mps2 = motion.accel_v_mps2;
  const double c = std::cos(psi_rad), s = std::sin(psi_rad);
  out.accel_h_mps2.resize(motion.size());
  for (std::size_t k = 0; k < motion.size(); ++k) {
    out.accel_h_mps2[k] = c * motion.accel_h_mps2[k] + (motion.is_pair() ? s * motion.accel_h2_mps2[k] : 0.0);
  }
  return out;
}

double rotd100_pga(const GroundMotion& motion) {
  std::vector<double> zeros;
  const auto& a2 = second_of(motion, zeros);
  double peak = 0.0;
  for (std::size_t k = 0; k < motion.size(); ++k) peak = std::max(peak, std::hypot(motion.accel_h_mps2[k], a2[k]));
  return peak;
}

double rotd100_pgv(const GroundMotion& motion) {
  validate(motion);
  std::vector<double> zeros;
  const auto& a2 = second_of(motion, zeros);
  const std::vector<double>& t = motion.time_s;
  const std::vector<double>& a1 = motion.accel_h_mps2;
  double v[2] = {0.0, 0.0}, peak = 0.0;
  for (std::size_t k = 0; k + 1 < motion.size(); ++k) {
    const double h = t[k + 1] - t[k];
    const double a_start[2] = {a1[k], a2[k]}, a_end[2] = {a1[k + 1], a2[k + 1]};
    peak = std::max(peak, segment_peak_speed(v, a_start, a_end, h));
    // The trapezoid of linear a, as intensity_measures integrates it.
    v[0] += h * (a1[k] + a1[k + 1]) / 2.0;
    v[1] += h * (a2[k] + a2[k + 1]) / 2.0;
    peak = std::max(peak, std::hypot(v[0], v[1]));
  }
  return peak;
}

double rotd100_demand_ratio(const GroundMotion& motion, double gravity_mps2) {
  std::vector<double> zeros;
  const auto& a2 = second_of(motion, zeros);
  double d = 0.0;
  for (std::size_t k = 0; k < motion.size(); ++k) {
    const double g_eff = gravity_mps2 + (motion.has_vertical() ? motion.accel_v_mps2[k] : 0.0);
    if (!(g_eff > 0)) return std::numeric_limits<double>::infinity();
    // The ratio of the norm of a linear vector function to a linear positive one is
    // quasi-convex on a segment, so its maximum is at a sample.
    d = std::max(d, std::hypot(motion.accel_h_mps2[k], a2[k]) / g_eff);
  }
  return d;
}

std::vector<double> rotd100_spectrum(const GroundMotion& motion, const std::vector<double>& periods_s, double damping) {
  validate(motion);
  std::vector<double> zeros;
  const auto& a2 = second_of(motion, zeros);
  std::vector<double> out;
  out.reserve(periods_s.size());
  for (double period : periods_s) {
    if (!(period > 0)) throw std::invalid_argument("periods must be > 0 s, got " + std::to_string(period));
    // Steps of at most T/100 (the peak of |u| is then at a sample to within 1/2 (w dt)^2 ~ 2e-3
    // relative), and one period of free vibration after the record, where a pulse's peak may come.
    const double h = period / 100.0;
    std::vector<double> t, x, y;
    auto push = [&](double tk, double xk, double yk) {
      t.push_back(tk);
      x.push_back(xk);
      y.push_back(yk);
    };
    push(motion.time_s[0], motion.accel_h_mps2[0], a2[0]);
    for (std::size_t k = 1; k < motion.size(); ++k) {
      const double t0 = motion.time_s[k - 1], dt = motion.time_s[k] - t0;
      const int n = std::max(1, static_cast<int>(std::ceil(dt / h)));
      for (int j = 1; j <= n; ++j) {
        const double w = double(j) / n;  // linear input: the sub-samples lie on the same segment
        push(t0 + w * dt, motion.accel_h_mps2[k - 1] + w * (motion.accel_h_mps2[k] - motion.accel_h_mps2[k - 1]),
             a2[k - 1] + w * (a2[k] - a2[k - 1]));
      }
    }
    // Zero after the record: a ramp to zero over one short step, then free vibration.
    const double te = t.back();
    for (int j = 1; j <= 100; ++j) push(te + j * h, 0.0, 0.0);
    const OscillatorResponse r1 = oscillator_response(t, x, period, damping);
    const OscillatorResponse r2 = oscillator_response(t, y, period, damping);
    double peak = 0.0;
    for (std::size_t k = 0; k < t.size(); ++k) peak = std::max(peak, std::hypot(r1.displacement_m[k], r2.displacement_m[k]));
    const double w = 2.0 * std::numbers::pi / period;
    out.push_back(w * w * peak);
  }
  return out;
}

double directional_energy(const GroundMotion& motion, double psi_rad) {
  // The projection of project(), sample by sample, without building the projected motion.
  const double c = std::cos(psi_rad), s = std::sin(psi_rad);
  const bool pair = motion.is_pair();
  auto along = [&](std::size_t k) { return c * motion.accel_h_mps2[k] + (pair ? s * motion.accel_h2_mps2[k] : 0.0); };
  double e = 0.0;
  for (std::size_t k = 1; k < motion.size(); ++k) {
    const double p = along(k - 1), q = along(k);
    e += (motion.time_s[k] - motion.time_s[k - 1]) * (p * p + p * q + q * q) / 3.0;
  }
  return e;
}

double directional_demand_ratio(const GroundMotion& motion, double psi_rad, double gravity_mps2) {
  const double c = std::cos(psi_rad), s = std::sin(psi_rad);
  const bool pair = motion.is_pair();
  double d = 0.0;
  for (std::size_t k = 0; k < motion.size(); ++k) {
    const double g_eff = gravity_mps2 + (motion.has_vertical() ? motion.accel_v_mps2[k] : 0.0);
    if (!(g_eff > 0)) return std::numeric_limits<double>::infinity();
    const double a = c * motion.accel_h_mps2[k] + (pair ? s * motion.accel_h2_mps2[k] : 0.0);
    d = std::max(d, std::abs(a) / g_eff);
  }
  return d;
}

}  // namespace plinth
