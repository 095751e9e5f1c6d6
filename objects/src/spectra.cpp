#include "plinth/objects/spectra.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace plinth {

namespace {

void check_oscillator(double period_s, double damping) {
  if (!(period_s > 0.0) || !std::isfinite(period_s)) {
    throw std::invalid_argument("oscillator period must be positive and finite, got " + std::to_string(period_s));
  }
  if (!(damping >= 0.0 && damping < 1.0)) {
    throw std::invalid_argument("oscillator damping ratio must be in [0, 1), got " + std::to_string(damping));
  }
}

// The exact solution over one linear piece of the load -(a0 + slope tau), 0 <= tau <= h, from
// (u, v): u(tau) = exp(-zeta w tau) (C cos wd tau + D sin wd tau) + c0 + c1 tau (Nigam & Jennings
// 1969). The exponentials of the step length are cached: uniform records recompute them once.
struct Oscillator {
  double w, zeta, wd;
  double h = -1.0, decay = 0.0, c = 0.0, s = 0.0;

  Oscillator(double w_in, double zeta_in) : w(w_in), zeta(zeta_in), wd(w_in * std::sqrt(1.0 - zeta_in * zeta_in)) {}

  struct Piece {
    double C, D, c0, c1;
  };
  Piece piece(double u, double v, double a0, double slope) const {
    // Particular solution c0 + c1 tau of u'' + 2 zeta w u' + w^2 u = -(a0 + slope tau).
    const double c1 = -slope / (w * w);
    const double c0 = (-a0 - 2.0 * zeta * w * c1) / (w * w);
    const double C = u - c0;
    return {C, (v - c1 + zeta * w * C) / wd, c0, c1};
  }
  // (u, v) at tau inside the piece, with the trigonometric values given.
  void at(const Piece& p, double tau, double ex, double co, double si, double& u, double& v) const {
    const double hc = ex * (p.C * co + p.D * si);
    const double hs = ex * (-p.C * si + p.D * co);
    u = hc + p.c0 + p.c1 * tau;
    v = -zeta * w * hc + wd * hs + p.c1;
  }
  void at(const Piece& p, double tau, double& u, double& v) const {
    at(p, tau, std::exp(-zeta * w * tau), std::cos(wd * tau), std::sin(wd * tau), u, v);
  }
  void step(double& u, double& v, double a0, double slope, double step_h) {
    if (step_h != h) {
      h = step_h;
      decay = std::exp(-zeta * w * h);
      c = std::cos(wd * h);
      s = std::sin(wd * h);
    }
    at(piece(u, v, a0, slope), h, decay, c, s, u, v);
  }
  // |u| at the root of v inside (0, h), where v(0) and v(h) have opposite signs: safeguarded
  // Newton (v' = u'' = -(a0 + slope tau) - 2 zeta w v - w^2 u), bisection when a step leaves
  // the bracket. 60 iterations cover the bracket to rounding even by bisection alone.
  double extremum(double u0, double v0, double a0, double slope, double step_h) const {
    const Piece p = piece(u0, v0, a0, slope);
    double lo = 0.0, hi = step_h, tau = 0.5 * step_h;
    const bool rising = v0 < 0.0;  // v goes from negative to positive
    double u = u0, v = v0;
    for (int it = 0; it < 60; ++it) {
      at(p, tau, u, v);
      if ((v < 0.0) == rising) lo = tau;
      else hi = tau;
      const double dv = -(a0 + slope * tau) - 2.0 * zeta * w * v - w * w * u;
      double next = dv != 0.0 ? tau - v / dv : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (std::abs(next - tau) <= 1e-15 * step_h) break;
      tau = next;
    }
    return std::abs(u);
  }
};

void check_samples(const std::vector<double>& t, const std::vector<double>& a) {
  if (t.size() < 2 || t.size() != a.size()) {
    throw std::invalid_argument("oscillator input needs at least 2 samples and as many times as values, got " +
                                std::to_string(t.size()) + " times and " + std::to_string(a.size()) + " values");
  }
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (!(t[i] > t[i - 1])) throw std::invalid_argument("oscillator input times must increase (sample " + std::to_string(i) + ")");
  }
}

}  // namespace

OscillatorResponse oscillator_response(const std::vector<double>& t, const std::vector<double>& a, double period_s,
                                       double damping) {
  check_oscillator(period_s, damping);
  check_samples(t, a);
  const double w = 2.0 * std::numbers::pi / period_s;
  Oscillator osc(w, damping);
  OscillatorResponse r;
  r.displacement_m.resize(t.size());
  r.velocity_mps.resize(t.size());
  r.absolute_accel_mps2.resize(t.size());
  double u = 0.0, v = 0.0;
  // At t_0 the state is still at rest (a jump from zero to a[0] is a step load starting there).
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i > 0) {
      const double dt = t[i] - t[i - 1];
      osc.step(u, v, a[i - 1], (a[i] - a[i - 1]) / dt, dt);
    }
    r.displacement_m[i] = u;
    r.velocity_mps[i] = v;
    r.absolute_accel_mps2[i] = -2.0 * damping * w * v - w * w * u;  // u'' + a_g from the equation of motion
  }
  return r;
}

double spectral_displacement(const GroundMotion& motion, double period_s, double damping) {
  check_oscillator(period_s, damping);
  validate(motion);
  const double w = 2.0 * std::numbers::pi / period_s;
  const double max_h = period_s / 10.0;
  Oscillator osc(w, damping);
  double u = 0.0, v = 0.0, peak = 0.0;
  // One step (or sub-step) with the peak of |u| inside it.
  auto advance = [&](double a0, double slope, double h) {
    const double u0 = u, v0 = v;
    osc.step(u, v, a0, slope, h);
    peak = std::max(peak, std::abs(u));
    if ((v0 < 0.0 && v > 0.0) || (v0 > 0.0 && v < 0.0)) peak = std::max(peak, osc.extremum(u0, v0, a0, slope, h));
  };
  const auto& t = motion.time_s;
  const auto& a = motion.accel_h_mps2;
  // Zero input before the first sample: a jump to a[0] there is a step load, which the
  // piecewise-linear reading of the solver also has (zero outside the record).
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    const double dt = t[i + 1] - t[i];
    const int n = static_cast<int>(std::ceil(dt / max_h));
    const double h = dt / n, slope = (a[i + 1] - a[i]) / dt;
    for (int k = 0; k < n; ++k) advance(a[i] + slope * (k * h), slope, h);
  }
  // A jump back to zero at the end, then one period of free vibration.
  for (int k = 0; k < 10; ++k) advance(0.0, 0.0, max_h);
  return peak;
}

double spectral_acceleration(const GroundMotion& motion, double period_s, double damping) {
  if (period_s == 0.0) {
    validate(motion);
    double pga = 0.0;
    for (double x : motion.accel_h_mps2) pga = std::max(pga, std::abs(x));
    return pga;
  }
  const double w = 2.0 * std::numbers::pi / period_s;
  return w * w * spectral_displacement(motion, period_s, damping);
}

std::vector<double> response_spectrum(const GroundMotion& motion, const std::vector<double>& periods_s, double damping) {
  std::vector<double> out;
  out.reserve(periods_s.size());
  for (double T : periods_s) out.push_back(spectral_acceleration(motion, T, damping));
  return out;
}

std::vector<double> log_spaced_periods(double t_min_s, double t_max_s, int n) {
  if (!(t_min_s > 0.0 && t_max_s > t_min_s && std::isfinite(t_max_s)) || n < 2) {
    throw std::invalid_argument("log-spaced periods need 0 < t_min < t_max and at least 2 points");
  }
  std::vector<double> out(static_cast<std::size_t>(n));
  const double r = std::log(t_max_s / t_min_s);
  for (int i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = t_min_s * std::exp(r * i / (n - 1));
  out.front() = t_min_s;
  out.back() = t_max_s;
  return out;
}

}  // namespace plinth
