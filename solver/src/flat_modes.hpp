#pragma once
// Rest and slide in closed form (docs/physics.md "Rest", "Slide"): on a sample interval the
// forcing is linear in t, so rest's constraints are linear and slide's x' quadratic, and every
// mode change is a root found exactly. No integration. Pure functions of (model, forcing,
// state); the Simulation books what they return.

#include <array>
#include <cstddef>

#include "dynamics.hpp"
#include "forcing.hpp"
#include "transitions.hpp"

namespace plinth::detail {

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
RestPiece rest_piece(const Model& model, const Segment& s, double t);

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
// Call only with g_eff(t) > 0 (else the body flies at once).
SlidePiece slide_piece(const Model& model, const Segment& s, double t, double x, double v, int sigma,
                       bool vertical);

}  // namespace plinth::detail
