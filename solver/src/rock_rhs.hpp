#pragma once
// Rock's right-hand sides on one sample interval (the integrator's inner loop): the nonlinear
// model as precomputed coefficients, and the linearised one (K2). State layout
// [theta, theta', c, s | W], c and s the cosine and sine of theta (Angle), W the work input.

#include <cmath>

#include "dopri5.hpp"
#include "dynamics.hpp"
#include "forcing.hpp"

namespace plinth::detail {

// Nonlinear model. With t_c = dRot(theta) r_c, theta'' = (m / I_O) t_c . (a_h, g_eff) and the
// work rate m theta' t_c . (a_h, a_v) are
//   theta'' = A c + B s,   W' = theta' (C c + D s),   c, s = cos, sin theta,
// where A ... D are linear in t because the forcing is: set once per interval, they leave a
// stage two products and a sum for theta''.
struct RockRhs {
  double t0 = 0.0, A0 = 0.0, A1 = 0.0, B0 = 0.0, B1 = 0.0, C0 = 0.0, C1 = 0.0, D0 = 0.0, D1 = 0.0;
  RockRhs() = default;
  RockRhs(const Model& model, Corner pivot, const Segment& s) : t0(s.t0) {
    const Vec2 r = model.corner_vector(pivot);
    const double k = model.m_over_inertia_corner[index(pivot)], g0 = model.g + s.av0;
    A0 = k * (r.y * s.ah0 - r.x * g0);
    A1 = k * (r.y * s.sh - r.x * s.sv);
    B0 = -k * (r.x * s.ah0 + r.y * g0);
    B1 = -k * (r.x * s.sh + r.y * s.sv);
    C0 = model.m * (r.y * s.ah0 - r.x * s.av0);
    C1 = model.m * (r.y * s.sh - r.x * s.sv);
    D0 = -model.m * (r.x * s.ah0 + r.y * s.av0);
    D1 = -model.m * (r.x * s.sh + r.y * s.sv);
  }
  // Always true: a non-finite theta'' (an overflow) reaches dopri5_step's error norm, which
  // rejects the step.
  bool operator()(double t, const StateVec& y, StateVec& dy) const {
    const double tau = t - t0;
    dy[0] = y[1];
    dy[1] = (A0 + A1 * tau) * y[2] + (B0 + B1 * tau) * y[3];
    dy[2] = -y[3] * y[1];
    dy[3] = y[2] * y[1];
    dy[4] = y[1] * ((C0 + C1 * tau) * y[2] + (D0 + D1 * tau) * y[3]);
    return true;
  }
};

// Linearised model (K2) about `pivot`.
inline bool linear_rock_rhs(const Model& model, Corner pivot, const Segment& s, double t, const StateVec& y,
                            StateVec& dy) {
  const Forcing f = s.at(t);
  dy[0] = y[1];
  dy[1] = rock_theta_ddot(model, pivot, Angle{y[0], y[2], y[3]}, Vec2{}, f);  // K2 reads no t_c
  dy[2] = -y[3] * y[1];
  dy[3] = y[2] * y[1];
  // The work rate of K2's own forcing, theta' Q with Q = -m R_c (a_h + s_c a_v (alpha_c - s_c
  // theta)): with K2's potential (linear_potential) the energy then balances exactly.
  const int i = index(pivot), sd = side(pivot);
  dy[4] = -y[1] * model.m * model.radius[i] * (f.a_h + sd * f.a_v * (model.alpha[i] - sd * y[0]));
  return std::isfinite(dy[1]);
}

}  // namespace plinth::detail
