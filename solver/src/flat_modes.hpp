#pragma once
// Rest and slide in closed form (docs/physics.md "Rest", "Slide"): on a sample interval the
// forcing is linear in t, so rest's constraints are linear and slide's x' quadratic, and every
// mode change is a root found exactly. No integration. Pure functions of (model, forcing,
// state); the Simulation books what they return.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "dynamics.hpp"
#include "forcing.hpp"
#include "transitions.hpp"

namespace plinth::detail {

inline constexpr double kNoCrossing = std::numeric_limits<double>::infinity();

// Whether the body can rest under base acceleration (a_h, g_eff): both normal forces and the
// friction demand within the static bound (docs/physics.md eq. R1-R3).
bool rest_holds(const Model& model, double a_h, double g_eff);

// The rest fast path: from sample k, where it rests, the last sample `last` up to which it rests
// at every sample (then it rests in between: the constraints are linear in t), and the peak
// |a_h| over them. last <= k + 0 means not even the current interval passed.
struct RestingRun {
  std::size_t last = 0;
  double peak_abs_accel_mps2 = 0.0;
};
RestingRun resting_samples(const Model& model, const GroundMotion& motion, std::size_t k);

// Rest from t on the interval s: the first time a constraint (N_L, N_R, mu_s N -+ F) reaches
// zero (inf if none does on it), and which did (the flags choose_flat is given there).
struct RestPiece {
  double t_cross = 0.0;
  Flags violated;
};

// Slide in direction sigma from (t, x, v) on s: x'' = c0 + c1 tau, so x' is quadratic and x
// cubic in tau = t' - t. The piece ends at the stick (sigma x' = 0), at apparent gravity zero
// (flight) or at the interval's end.
struct SlidePiece {
  double c0 = 0.0, c1 = 0.0, x0 = 0.0, v0 = 0.0;
  double tau = 0.0;            // its length
  bool sticks = false, flies = false;
  double friction_j = 0.0;     // energy dissipated by friction over it
  double x_at(double u) const { return x0 + u * (v0 + u * (0.5 * c0 + u * c1 / 6.0)); }
  double v_at(double u) const { return v0 + u * (c0 + 0.5 * c1 * u); }
};

// rest_piece and slide_piece run at every sample interval of their modes: inline, so that they
// compile into the Simulation's per-sample loop (out of line they cost the slide scene
// instructions, bench/README).
inline RestPiece rest_piece(const Model& model, const Segment& s, double t) {
  const double width = model.b[0] + model.b[1];
  // Constraint values per unit mass: N_L, N_R, mu_s N - F, mu_s N + F.
  auto constraints = [&](const Forcing& f, std::array<double, 4>& c) {
    const double g_eff = f.g_eff(model);
    c[0] = (model.h * f.a_h + model.b[1] * g_eff) / width;
    c[1] = (model.b[0] * g_eff - model.h * f.a_h) / width;
    c[2] = model.mu_s * g_eff - f.a_h;
    c[3] = model.mu_s * g_eff + f.a_h;
  };
  const Forcing f0 = s.at(t);
  const Forcing f1 = s.at(s.t1);
  std::array<double, 4> c0{}, c1{};
  constraints(f0, c0);
  constraints(f1, c1);
  // A constraint within round-off of zero at the start counts as zero: it is violated now only
  // if it is decreasing (otherwise rest -> slip -> stick would repeat at one instant).
  const double round_off = 1e-12 * (model.g + std::abs(f0.a_h) + std::abs(f0.a_v));
  double t_cross = kNoCrossing;
  std::array<bool, 4> hit{};
  for (int i = 0; i < 4; ++i) {
    double tc = kNoCrossing;
    if (c0[i] < -round_off) {
      tc = t;
    } else if (c1[i] < 0.0) {
      tc = t + (s.t1 - t) * std::max(0.0, c0[i]) / (std::max(0.0, c0[i]) - c1[i]);
    }
    if (tc < t_cross - 1e-15) {
      t_cross = tc;
      hit = {};
    }
    if (tc != kNoCrossing && std::abs(tc - t_cross) <= 1e-15) hit[static_cast<std::size_t>(i)] = true;
  }
  // At the crossing the violated constraint is exactly zero: which one it was.
  return {t_cross, {hit[0], hit[1], hit[2] ? -1 : (hit[3] ? 1 : 0)}};
}

// First tau in (0, tau_max] where q(tau) = A tau^2 + B tau + C (C >= 0) reaches zero from above.
inline double first_root(double A, double B, double C, double tau_max) {
  if (C <= 0.0) {
    if (B < 0.0 || (B == 0.0 && A < 0.0)) return 0.0;
    if (A < 0.0) {
      const double r = -B / A;
      return r <= tau_max ? r : kNoCrossing;
    }
    return kNoCrossing;
  }
  if (A == 0.0) {
    if (B >= 0.0) return kNoCrossing;
    const double r = -C / B;
    return r <= tau_max ? r : kNoCrossing;
  }
  const double disc = B * B - 4.0 * A * C;
  if (disc < 0.0) return kNoCrossing;
  const double sq = std::sqrt(disc);
  const double q = -0.5 * (B + (B >= 0 ? sq : -sq));  // stable pair of roots q/A and C/q
  double best = kNoCrossing;
  for (double r : {q / A, q != 0.0 ? C / q : kNoCrossing})
    if (r > 0.0 && r <= tau_max) best = std::min(best, r);
  return best;
}

// Call only with g_eff(t) > 0 (else the body flies at once).
inline SlidePiece slide_piece(const Model& model, const Segment& s, double t, double x, double v, int sigma,
                       bool vertical) {
  SlidePiece p;
  const Forcing f0 = s.at(t);
  const double mu = model.mu_k;
  const double sg = static_cast<double>(sigma);
  p.c0 = slide_acceleration(model, f0, sigma);
  p.c1 = -(s.sh + sg * mu * s.sv);
  p.x0 = x;
  p.v0 = v;
  const double tau_max = s.t1 - t;
  // sigma x'(tau) = sigma v0 + sigma c0 tau + sigma c1 tau^2 / 2. Starting from zero slip
  // velocity at the friction limit (mu_k = mu_s), sigma c0 is zero up to round-off and the
  // trend c1 decides.
  double b = sg * p.c0;
  if (v == 0.0 && std::abs(b) <= 1e-12 * (model.g + std::abs(f0.a_h) + std::abs(f0.a_v))) b = 0.0;
  const double tau_stick = first_root(0.5 * sg * p.c1, b, std::max(0.0, sg * v), tau_max);
  // Apparent gravity reaching zero: liftoff into flight.
  const double g0 = f0.g_eff(model);
  double tau_fly = kNoCrossing;
  if (s.sv < 0.0) tau_fly = g0 / -s.sv;
  if (tau_fly > tau_max) tau_fly = kNoCrossing;
  p.tau = std::min({tau_stick, tau_fly, tau_max});
  p.sticks = p.tau == tau_stick;
  p.flies = p.tau == tau_fly;
  // Friction dissipation mu_k m ∫ g_eff |x'| dt: v keeps its sign on the piece, so without
  // vertical motion it is mu_k m g |dx|; with it the integrand is cubic and 2-point
  // Gauss-Legendre is exact.
  const double x1 = p.x_at(p.tau);
  p.friction_j = mu * model.m * model.g * std::abs(x1 - x);
  if (vertical) {
    const double gx = 0.5 / std::sqrt(3.0);
    p.friction_j = 0.0;
    for (double node : {0.5 - gx, 0.5 + gx}) {
      const double u = node * p.tau;
      p.friction_j += 0.5 * p.tau * mu * model.m * s.at(t + u).g_eff(model) * std::abs(p.v_at(u));
    }
  }
  return p;
}

}  // namespace plinth::detail
