#include "rk4_baseline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace plinth::bench {
namespace {

struct Corners {  // per-corner constants, [0] = left, [1] = right
  double alpha[2], tan_alpha[2], mr_over_io[2], p[2], e_from[2];
};

// Rocking about the corner on side s (+1 right, theta > 0): Housner's equation with g -> g + a_v.
double rock_acceleration(const Corners& k, int s, double theta, double a_h, double g_eff) {
  const int i = s > 0 ? 1 : 0;
  const double phi = k.alpha[i] - s * theta;
  return -k.mr_over_io[i] * (s * g_eff * std::sin(phi) + a_h * std::cos(phi));
}

}  // namespace

Rk4Result simulate_rk4(const RigidBody& body, const Surface& surface, const GroundMotion& motion,
                       const Rk4Options& o) {
  validate(body);
  validate(surface);
  validate(motion);
  if (o.substeps < 1) throw std::invalid_argument("substeps must be >= 1");
  const double g = kStandardGravity;
  const double mu_s = surface.mu_s, mu_k = kinetic_friction(surface);
  Corners k{};
  for (const Corner c : {Corner::Left, Corner::Right}) {
    const int i = c == Corner::Right ? 1 : 0;
    k.alpha[i] = corner_alpha(body, c);
    k.tan_alpha[i] = std::tan(k.alpha[i]);
    k.mr_over_io[i] = body.mass_kg * corner_radius(body, c) / inertia_about_corner(body, c);
    k.p[i] = frequency_parameter(body, c, g);
    k.e_from[i] = restitution(surface, body, c);
  }

  Rk4Result r;
  auto event = [&](double t, Rk4Event kind) {
    if (o.record_events) r.events.push_back({t, kind});
  };
  Rk4Mode mode = Rk4Mode::Rest;
  double x = 0.0, v = 0.0, theta = o.initial_theta, omega = 0.0;
  int sigma = 0;  // slide direction
  int s = theta > 0 ? 1 : -1;  // pivot side while rocking
  long last_impact_step = -2;
  if (theta != 0.0) mode = Rk4Mode::Rock;
  r.max_abs_theta = std::abs(theta);

  const auto& ts = motion.time_s;
  const auto& ah = motion.accel_h_mps2;
  const auto& av = motion.accel_v_mps2;
  const bool vertical = motion.has_vertical();
  const std::size_t n = ts.size();
  const double tail_dt = (ts[n - 1] - ts[n - 2]) / o.substeps;
  const long tail_steps = static_cast<long>(std::ceil(o.after_motion_s / tail_dt));

  // One step of length h from t; forcing linear in t across it (a0 + slope * tau).
  auto step = [&](double t, double h, double a0, double a_slope, double v0, double v_slope) -> bool {
    ++r.steps;
    const double t1 = t + h;
    const double a_mid = a0 + a_slope * 0.5 * h, a_end = a0 + a_slope * h;
    const double g0 = g + v0, g_mid = g + v0 + v_slope * 0.5 * h, g_end = g + v0 + v_slope * h;
    if (mode == Rk4Mode::Rest) {
      // Onset, checked at the start of the step: rocking when the overturning moment about the
      // far corner beats gravity and friction can hold that pivot; sliding when friction cannot
      // hold the body.
      const int side = a0 > 0 ? -1 : 1;  // a_h > 0 throws the body to the left: theta < 0
      const int i = side > 0 ? 1 : 0;
      if (std::abs(a0) > g0 * k.tan_alpha[i] && mu_s >= k.tan_alpha[i]) {
        mode = Rk4Mode::Rock, s = side, theta = 0.0, omega = 0.0;
        event(t, Rk4Event::Uplift);
      } else if (std::abs(a0) > mu_s * g0) {
        mode = Rk4Mode::Slide, sigma = a0 > 0 ? -1 : 1, v = 0.0;
        event(t, Rk4Event::Slip);
      } else {
        return true;
      }
    }
    if (mode == Rk4Mode::Slide) {
      // x'' depends on t only: RK4 is exact here, the error is the event timing alone.
      const double f0 = -a0 - sigma * mu_k * g0, f1 = -a_mid - sigma * mu_k * g_mid,
                   f2 = -a_end - sigma * mu_k * g_end;
      x += h * v + h * h / 6 * (f0 + 2 * f1);
      v += h / 6 * (f0 + 4 * f1 + f2);
      r.max_abs_slide = std::max(r.max_abs_slide, std::abs(x));
      if (sigma * v <= 0.0) {  // the slip velocity changed sign within the step
        v = 0.0;
        if (std::abs(a_end) <= mu_s * g_end) {
          mode = Rk4Mode::Rest;
          event(t1, Rk4Event::Stick);
        } else {
          sigma = -sigma;
          event(t1, Rk4Event::Reverse);
        }
      }
      return true;
    }
    // Rock: classical RK4 on (theta, omega) about the current pivot.
    const double k1t = omega, k1w = rock_acceleration(k, s, theta, a0, g0);
    const double k2t = omega + 0.5 * h * k1w, k2w = rock_acceleration(k, s, theta + 0.5 * h * k1t, a_mid, g_mid);
    const double k3t = omega + 0.5 * h * k2w, k3w = rock_acceleration(k, s, theta + 0.5 * h * k2t, a_mid, g_mid);
    const double k4t = omega + h * k3w, k4w = rock_acceleration(k, s, theta + h * k3t, a_end, g_end);
    theta += h / 6 * (k1t + 2 * k2t + 2 * k3t + k4t);
    omega += h / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
    r.max_abs_theta = std::max(r.max_abs_theta, std::abs(theta));
    if (std::abs(theta) >= o.overturn_angle_rad) {
      r.overturned = true;
      r.overturn_time_s = t1;
      event(t1, Rk4Event::Overturn);
      return false;
    }
    if (theta * s < 0.0) {  // crossed theta = 0 within the step: impact on the other corner
      const int i = s > 0 ? 1 : 0, j = 1 - i;
      const double omega_after = omega * k.e_from[i];
      // Zeno guard: rest when the rebound is negligible or the step can no longer resolve the
      // lobes (an impact on the step after the previous one), unless the base still lifts it.
      const bool unresolved = r.steps - last_impact_step <= 1;
      last_impact_step = r.steps;
      if ((unresolved || std::abs(omega_after) < o.rest_omega_factor * k.p[j] * k.alpha[j]) &&
          std::abs(a_end) <= g_end * k.tan_alpha[j]) {
        mode = Rk4Mode::Rest, theta = 0.0, omega = 0.0;
        event(t1, Rk4Event::Rest);
      } else {
        // The body lands at the end of the step: theta back on the contact, theta' scaled by e.
        theta = 0.0;
        omega = omega_after;
        s = -s;
        ++r.impacts;
        event(t1, Rk4Event::Impact);
      }
    }
    return true;
  };

  bool running = true;
  for (std::size_t i = 0; running && i + 1 < n; ++i) {
    const double dt = ts[i + 1] - ts[i], h = dt / o.substeps;
    const double slope = (ah[i + 1] - ah[i]) / dt;
    const double vslope = vertical ? (av[i + 1] - av[i]) / dt : 0.0;
    for (int j = 0; running && j < o.substeps; ++j) {
      const double tau = j * h;
      running = step(ts[i] + tau, h, ah[i] + slope * tau, slope, vertical ? av[i] + vslope * tau : 0.0, vslope);
    }
  }
  double t = ts[n - 1];
  for (long j = 0; running && mode != Rk4Mode::Rest && j < tail_steps; ++j, t += tail_dt)
    running = step(t, tail_dt, 0.0, 0.0, 0.0, 0.0);
  r.end_time_s = r.overturned ? r.overturn_time_s : t;
  r.residual_slide = x;
  r.final_mode = mode;
  return r;
}

}  // namespace plinth::bench
