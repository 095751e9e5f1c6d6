#include "plinth/objects/motion_pair.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "plinth/objects/spectra.hpp"

namespace plinth {
namespace {

const std::vector<double>& second_of(const GroundMotion& m, std::vector<double>& zeros) {
  if (m.is_pair()) return m.accel_h2_mps2;
  zeros.assign(m.size(), 0.0);
  return zeros;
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
