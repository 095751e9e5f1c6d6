#include "plinth/objects/spectra.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace plinth {

namespace {

// One exact step of length h under the load -(a0 + s tau), 0 <= tau <= h, from (u, v).
// The per-step exponentials depend on h only and are recomputed when h changes.
struct Oscillator {
  double w, zeta, wd;
  double h = -1.0, decay = 0.0, c = 0.0, s = 0.0;

  Oscillator(double w_in, double zeta_in) : w(w_in), zeta(zeta_in), wd(w_in * std::sqrt(1.0 - zeta_in * zeta_in)) {}

  void step(double& u, double& v, double a0, double slope, double step_h) {
    if (step_h != h) {
      h = step_h;
      decay = std::exp(-zeta * w * h);
      c = std::cos(wd * h);
      s = std::sin(wd * h);
    }
    // Particular solution c0 + c1 tau of u'' + 2 zeta w u' + w^2 u = -(a0 + slope tau).
    const double c1 = -slope / (w * w);
    const double c0 = (-a0 - 2.0 * zeta * w * c1) / (w * w);
    const double C = u - c0;
    const double D = (v - c1 + zeta * w * C) / wd;
    const double hc = decay * (C * c + D * s);
    const double hs = decay * (-C * s + D * c);  // derivative of (C cos + D sin) / wd
    u = hc + c0 + c1 * h;
    v = -zeta * w * hc + wd * hs + c1;
  }
};

}  // namespace

double spectral_displacement(const GroundMotion& motion, double period_s, double damping) {
  if (!(period_s > 0.0) || !std::isfinite(period_s)) {
    throw std::invalid_argument("spectral period must be positive and finite, got " + std::to_string(period_s));
  }
  if (!(damping >= 0.0 && damping < 1.0)) {
    throw std::invalid_argument("spectral damping ratio must be in [0, 1), got " + std::to_string(damping));
  }
  validate(motion);
  const double w = 2.0 * std::numbers::pi / period_s;
  const double max_h = period_s / 200.0;
  Oscillator osc(w, damping);
  double u = 0.0, v = 0.0, peak = 0.0;
  const auto& t = motion.time_s;
  const auto& a = motion.accel_h_mps2;
  // Zero input before the first sample: a jump to a[0] there is a step load, which the
  // piecewise-linear reading of the solver also has (zero outside the record).
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    const double dt = t[i + 1] - t[i];
    const int n = static_cast<int>(std::ceil(dt / max_h));
    const double h = dt / n, slope = (a[i + 1] - a[i]) / dt;
    for (int k = 0; k < n; ++k) {
      osc.step(u, v, a[i] + slope * (k * h), slope, h);
      peak = std::max(peak, std::abs(u));
    }
  }
  // A jump back to zero at the end, then one period of free vibration.
  for (int k = 0; k < 200; ++k) {
    osc.step(u, v, 0.0, 0.0, max_h);
    peak = std::max(peak, std::abs(u));
  }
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

}  // namespace plinth
