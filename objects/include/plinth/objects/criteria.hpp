#pragma once
// The closed-form criteria of a rigid body at rest on a shaking base, in the seed's notation:
// gamma = b/h (half-width over CG height; the narrower side lifts first), mu = mu_s, and A the
// base acceleration in g. With a vertical channel A is the demand ratio a_h / (g + a_v): every
// force at rest is linear and homogeneous in (a_h, g + a_v), so the mode a body at rest enters
// depends only on mu and that ratio (docs/recommend.md "With a vertical channel").
//
// Under a uniform push A with mu_k = mu_s (Shenton 1996; derived in docs/physics.md "Leaving
// rest", checked by tests/solver/test_shenton.cpp):
//   rest        A <= mu and A <= gamma
//   slide       otherwise, when mu < gamma
//   rock        otherwise, when A <= A_sr(gamma, mu)
//   slide-rock  otherwise
// The seed's eq. 3.2 (harmonic input) enlarges the slide-rock region to A > gamma and
// A > A_sr for any mu (docs/recommend.md "Criteria").
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "plinth/objects/body.hpp"
#include "plinth/objects/ground_motion.hpp"

namespace plinth {

// A corner unloads: A > gamma.
inline bool uplift_demanded(double gamma, double a_g) { return a_g > gamma; }
// Friction is overcome at rest: A > mu.
inline bool slip_demanded(double mu, double a_g) { return a_g > mu; }
// The body stays at rest: A <= mu and A <= gamma.
inline bool stays_at_rest(double gamma, double mu, double a_g) { return a_g <= mu && a_g <= gamma; }

// Shenton's rock / slide-rock boundary (the seed's eq. 3.1 in the corrected form, gamma = b/h
// throughout): A_sr = (mu (4 + gamma^2) - 3 gamma) / (1 + 4 gamma^2 - 3 gamma mu), in g; +inf when
// the denominator is not positive. At mu = gamma it equals gamma.
inline double shenton_slide_rock_boundary(double gamma, double mu) {
  const double den = 1 + 4 * gamma * gamma - 3 * gamma * mu;
  return den > 0 ? (mu * (4 + gamma * gamma) - 3 * gamma) / den : std::numeric_limits<double>::infinity();
}

// The seed's eq. 3.2: uplift (rock or slide-rock) is predicted when A > gamma and A > A_sr(gamma, mu).
// For mu < gamma, A_sr - gamma = 4 (1 + gamma^2) (mu - gamma) / den < 0, so this is A > gamma for
// every mu. A in g; with a vertical channel A is peak_demand_ratio().
inline bool enlarged_criterion_uplift(double gamma, double mu, double pga_g) {
  // mu >= gamma: Shenton's own rock or slide-rock regions (eq. 3.1), both need A > gamma.
  if (mu >= gamma) return pga_g > gamma;
  // mu < gamma: the second condition adds nothing (above).
  return pga_g > gamma && pga_g > shenton_slide_rock_boundary(gamma, mu);
}

// The lower edge of eq. 3.2's slide-rock region at mu: max(gamma, A_sr(gamma, mu)).
inline double seed_enlarged_slide_rock_edge(double gamma, double mu) {
  return std::max(gamma, shenton_slide_rock_boundary(gamma, mu));
}

// The demand ratio D = max_k |a_h(t_k)| / (g + a_v(t_k)) over the samples (exact for
// piecewise-linear input: the ratio of two linear functions is monotone on each segment); PGA / g
// without a vertical channel. +inf when g + a_v <= 0 at a sample.
inline double peak_demand_ratio(const GroundMotion& motion, double gravity_mps2 = kStandardGravity) {
  double d = 0.0;
  for (std::size_t k = 0; k < motion.accel_h_mps2.size(); ++k) {
    const double g_eff = gravity_mps2 + (motion.has_vertical() ? motion.accel_v_mps2[k] : 0.0);
    // The base falls faster than g: nothing holds the body down.
    if (!(g_eff > 0)) return std::numeric_limits<double>::infinity();
    d = std::max(d, std::abs(motion.accel_h_mps2[k]) / g_eff);
  }
  return d;
}

}  // namespace plinth
