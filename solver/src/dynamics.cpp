#include "dynamics.hpp"

#include <algorithm>
#include <cmath>

namespace plinth::detail {

Model make_model(const RigidBody& body, const Surface& surface, const SimulationOptions& options) {
  Model model;
  model.m = body.mass_kg;
  model.inverse_mass = 1.0 / model.m;
  model.inertia_cg = body.inertia_cg_kgm2;
  model.h = body.cg_height_m;
  model.g = options.gravity_mps2;
  model.mu_s = surface.mu_s;
  model.mu_k = kinetic_friction(surface);
  model.linearized = options.rocking == RockingModel::Linearized;
  for (Corner c : {Corner::Left, Corner::Right}) {
    const int i = index(c);
    model.b[i] = half_width(body, c);
    model.radius[i] = corner_radius(body, c);
    model.alpha[i] = corner_alpha(body, c);
    model.inertia_corner[i] = inertia_about_corner(body, c);
    model.m_over_inertia_corner[i] = model.m / model.inertia_corner[i];
  }
  model.corner = {Vec2{-model.b[0], -model.h}, Vec2{model.b[1], -model.h}};
  // A given e is an angular-velocity ratio; from the corner with the smaller I_O to the larger it
  // would multiply the kinetic energy by e^2 I_O,new / I_O,old, so it is capped at
  // sqrt(I_O,old / I_O,new), the energy-conserving value (Housner's e never exceeds it).
  for (Corner c : {Corner::Left, Corner::Right}) {
    const int i = index(c), j = index(other(c));
    model.e_from[i] = std::min(restitution(surface, body, c),
                               std::sqrt(model.inertia_corner[i] / model.inertia_corner[j]));
    model.e_housner[i] = housner_restitution(body, c);
  }
  model.e_mean = std::sqrt(model.e_from[0] * model.e_from[1]);
  return model;
}

FlatForces rest_forces(const Model& model, const Forcing& f) {
  // Moments about the CG with theta'' = 0: -h F_x - b_r N_R + b_l N_L = 0, N_L + N_R = m g_eff.
  const double N = model.m * f.g_eff(model);
  const double Fx = model.m * f.a_h;
  const double width = model.b[0] + model.b[1];
  return {(model.h * Fx + model.b[1] * N) / width, (model.b[0] * N - model.h * Fx) / width, Fx};
}

FlatForces slide_forces(const Model& model, const Forcing& f, int sigma) {
  const double N = model.m * f.g_eff(model);
  const double Fx = -sigma * model.mu_k * N;
  const double width = model.b[0] + model.b[1];
  return {(model.h * Fx + model.b[1] * N) / width, (model.b[0] * N - model.h * Fx) / width, Fx};
}

bool slide_rock_dynamics(const Model& model, Corner pivot, int sigma, const Angle& theta, double theta_dot,
                         const Forcing& f, PivotDynamics& out) {
  const Vec2 r = model.corner_vector(pivot);
  const Vec2 t = rotate_derivative(theta, r);
  const Vec2 kappa = -(theta_dot * theta_dot) * rotate(theta, r);
  const double g_eff = f.g_eff(model);
  // Unknowns theta'' and N with the pivot on the base (P_c,y'' = 0) and F_x = -sigma mu_k N:
  //   I_G theta'' = N (t_y - sigma mu_k t_x),  N = m (g_eff - theta'' t_y - kappa_y).
  const double lever = t.y - sigma * model.mu_k * t.x;
  const double effective_inertia = model.inertia_cg + model.m * t.y * lever;
  if (!(effective_inertia > 0.0)) return false;
  out.theta_ddot = model.m * (g_eff - kappa.y) * lever / effective_inertia;
  const double N = model.m * (g_eff - out.theta_ddot * t.y - kappa.y);
  out.contact_force = {-sigma * model.mu_k * N, N};
  const double G_acc_x = out.contact_force.x / model.m - f.a_h;
  out.pivot_acc_x = G_acc_x + out.theta_ddot * t.x + kappa.x;
  return true;
}

}  // namespace plinth::detail
