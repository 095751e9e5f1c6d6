#include "impact_maps.hpp"

#include <cmath>

namespace plinth::detail {

namespace {

// The impulse that stops the point (K P = -v): both velocity components zero after.
Vec2 sticking_impulse(const ImpactMatrix& K, Vec2 v) {
  const double det = K.xx * K.yy - K.xy * K.yx;
  return {(-K.yy * v.x + K.xy * v.y) / det, (K.yx * v.x - K.xx * v.y) / det};
}

bool in_cone(Vec2 P, double mu) { return std::abs(P.x) <= mu * P.y; }

double kinetic_energy(const Model& model, Vec2 G_vel, double theta_dot) {
  return 0.5 * model.m * dot(G_vel, G_vel) + 0.5 * model.inertia_cg * theta_dot * theta_dot;
}

}  // namespace

ImpactMatrix impact_matrix(const Model& model, Vec2 t_contact, Vec2 t_normal) {
  const double k = 1.0 / model.inertia_cg;
  return {model.inverse_mass + k * t_contact.x * t_contact.x, k * t_contact.x * t_normal.y,
          k * t_contact.y * t_contact.x, model.inverse_mass + k * t_contact.y * t_normal.y};
}

Vec2 plastic_impulse(const ImpactMatrix& K, Vec2 v, double mu_s, double mu_k) {
  if (!(v.y < 0.0)) return {};
  const Vec2 stick = sticking_impulse(K, v);
  if (in_cone(stick, mu_s)) return stick;
  // Slip: P = P_n (-sigma mu_k, 1), P_n from the normal velocity vanishing, and sigma the sign
  // of the slip velocity after (Moreau's law). The first guess is the arriving slip's direction,
  // or, from zero slip, the reverse of the sticking impulse's tangential part.
  const double preferred = v.x != 0.0 ? (v.x > 0.0 ? 1.0 : -1.0) : (stick.x > 0.0 ? -1.0 : 1.0);
  for (double sigma : {preferred, -preferred}) {
    const Vec2 direction{-sigma * mu_k, 1.0};
    const Vec2 rate = K * direction;  // dv / dP_n while slipping
    if (!(rate.y > 0.0)) continue;
    const double P_n = -v.y / rate.y;
    if (sigma * (v.x + rate.x * P_n) >= 0.0) return P_n * direction;
  }
  return stick;  // no consistent slip (not met with a body point's K): the point is held
}

RockingImpact rocking_impact(const Model& model, Corner old_pivot, double theta_dot_before) {
  const Corner c = other(old_pivot);
  const int i_old = index(old_pivot), i_new = index(c);
  const double e = model.e_from[i_old];
  const double w0 = theta_dot_before;
  // The sticking rule's impulse has |P_x| / P_y = (1 - e) h / (e b_new + b_old).
  if ((1.0 - e) * model.h <= model.mu_s * (e * model.b[i_new] + model.b[i_old])) return {e * w0, 0.0};

  const Vec2 t_old = rotate_derivative(Angle{}, model.corner_vector(old_pivot));
  const Vec2 t_new = rotate_derivative(Angle{}, model.corner_vector(c));
  const Vec2 G0 = -w0 * t_old;         // CG velocity about the sticking old pivot
  const Vec2 v_new = G0 + w0 * t_new;  // the new corner: (0, v_y < 0)
  const Vec2 P_stick = model.m * (-(e * w0) * t_new - G0);
  const double e_H = model.e_housner[i_old];
  const double inv_I = 1.0 / model.inertia_cg;
  auto rigid_corner_impact = [&](Vec2& G, double& w) {  // a point impulse at the corner (Routh)
    const Vec2 P = plastic_impulse(impact_matrix(model, t_new, t_new), v_new, model.mu_s, model.mu_k);
    G = G0 + model.inverse_mass * P;
    w = w0 + dot(t_new, P) * inv_I;
  };
  Vec2 G;
  double w = 0.0;
  if (e_H > 0.0 && e < e_H) {
    double w1 = 0.0;
    rigid_corner_impact(G, w1);
    w = e / e_H * w1;
    const double P_y = model.m * (-w * t_new.y - G0.y);  // the new corner's normal velocity zero
    const double sigma = P_stick.x > 0.0 ? -1.0 : 1.0;
    G = {G0.x - sigma * model.mu_k * P_y * model.inverse_mass, -w * t_new.y};
  } else {
    // The normal impulse's lever t_Q.y that makes the sticking impulse give e.
    const Vec2 t_normal{t_new.x, ((e - 1.0) * w0 * model.inertia_cg - t_new.x * P_stick.x) / P_stick.y};
    const Vec2 P = plastic_impulse(impact_matrix(model, t_new, t_normal), v_new, model.mu_s, model.mu_k);
    G = G0 + model.inverse_mass * P;
    w = w0 + (t_new.x * P.x + t_normal.y * P.y) * inv_I;
  }
  // Both laws were checked not to add energy over random bodies, e and mu; should round-off or
  // an extreme body make one do so, the rigid corner impact (which never does) is taken.
  if (!(kinetic_energy(model, G, w) <= kinetic_energy(model, G0, w0))) rigid_corner_impact(G, w);
  if (side(c) * w < 0.0) w = 0.0;  // it cannot turn back into the old corner: it lands flat
  return {w, (G + w * t_new).x};
}

}  // namespace plinth::detail
