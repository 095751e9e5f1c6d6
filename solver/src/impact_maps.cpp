#include "impact_maps.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace plinth::detail {

namespace {

// The impulse that stops the point (K P = -v): both velocity components zero after.
Vec2 sticking_impulse(const ImpactMatrix& K, Vec2 v) {
  const double det = K.xx * K.yy - K.xy * K.yx;
  return {(-K.yy * v.x + K.xy * v.y) / det, (K.yx * v.x - K.xx * v.y) / det};
}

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
  if (sticks(mu_s, stick.y, stick.x)) return stick;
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
  if (sticks(model.mu_s, e * model.b[i_new] + model.b[i_old], (1.0 - e) * model.h)) return {e * w0, 0.0};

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

namespace plinth::detail {

void corner_impact(const Model& model, Corner c, double theta, Vec2& G_vel, double& theta_dot) {
  const Vec2 t = rotate_derivative(theta, model.corner_vector(c));
  const Vec2 P = plastic_impulse(impact_matrix(model, t, t), G_vel + theta_dot * t, model.mu_s, model.mu_k);
  G_vel = G_vel + model.inverse_mass * P;
  theta_dot += dot(t, P) / model.inertia_cg;
}

RockingImpact rocking_impact_from_slip(const Model& model, Corner old_pivot, Vec2 G_vel, double theta_dot_before) {
  const Corner c = other(old_pivot);
  double w = theta_dot_before;
  corner_impact(model, c, 0.0, G_vel, w);
  RockingImpact after{w, (G_vel + w * rotate_derivative(0.0, model.corner_vector(c))).x};
  if (side(c) * after.theta_dot < 0.0) {
    after.theta_dot = 0.0;
    after.slip_velocity = G_vel.x;
  }
  if (std::abs(after.slip_velocity) < 1e-12) after.slip_velocity = 0.0;
  return after;
}

ZenoDecision zeno_decision(const Model& model, Corner c, double omega, double slip_velocity, const Forcing& f,
                           double atol, double event_tol, double zeno_tail_s) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // The half-cycle of the next rocking lobe is T0 = 2 |omega / theta''(0)| while gravity pulls
  // back; the lobes shrink by e each impact, so the rest of the sequence lasts T0 / (1 - e).
  // Below a tail of 20 event_tol / (1 - e)^2 the impact sequence is no longer resolvable: the
  // velocity error of locating an impact to event_tol (theta'' event_tol) would exceed a tenth
  // of what the impact removes ((1 - e) omega), so the tail is summed analytically from there.
  // Impacts alternate between the corners, so the lobes shrink by the geometric mean of the two
  // ratios per impact (they differ on an off-centre body, where a given e is capped).
  const double e_mean = model.e_mean;
  ZenoDecision z;
  // theta'' of the coming lobe, about a slipping new pivot that of slide-rock.
  z.sticking = rock_dynamics(model, c, 0.0, omega, f);
  const double restoring_sticking = -side(c) * z.sticking.theta_ddot;
  double restoring = restoring_sticking, peak_rate = std::abs(omega);
  if (slip_velocity != 0.0) {
    PivotDynamics slipping;
    restoring = 0.0;
    if (slide_rock_dynamics(model, c, slip_velocity > 0 ? 1 : -1, 0.0, omega, f, slipping)) {
      restoring = -side(c) * slipping.theta_ddot;
      // While the pivot slips theta' may grow (friction tipping it), until the slip stops.
      const double slip_time = slip_velocity * slipping.pivot_acc_x < 0.0 ? -slip_velocity / slipping.pivot_acc_x : kInf;
      peak_rate += std::abs(slipping.theta_ddot) * slip_time;
    }
  }
  // A coming lobe whose amplitude theta'^2 / (2 theta''), with the pivot sticking, is below atol
  // cannot be resolved by any step: the sequence ends there (Zeno on alternating pivots, where a
  // slipping phase can feed the rotation what the impact takes, would otherwise go on forever).
  const bool lobe_unresolvable = omega != 0.0 && restoring_sticking > 0.0 &&
                                 peak_rate * peak_rate < 2.0 * restoring_sticking * atol;
  const bool geometric_tail = omega != 0.0 && restoring > 0.0 && e_mean < 1.0;
  z.tail_s = geometric_tail ? 2.0 * std::abs(omega) / restoring / (1.0 - e_mean) : 0.0;
  const double resolvable = geometric_tail ? 20.0 * event_tol / ((1.0 - e_mean) * (1.0 - e_mean)) : 0.0;
  z.ends = (geometric_tail && z.tail_s < std::max(zeno_tail_s, resolvable)) || lobe_unresolvable;
  return z;
}

LandingImpact landing_impact(const Model& model, Corner c, double theta, double X, double Y, Vec2 G_vel,
                             double theta_dot) {
  LandingImpact after;
  after.flat = std::abs(theta) < 1e-12 || side(c) * theta < 0.0;
  if (after.flat) {
    after.G_vel = {G_vel.x, 0.0};
    after.theta_dot = theta_dot;
    after.x = X;
    after.slip_velocity = G_vel.x;
    return after;
  }
  const Vec2 r = model.corner_vector(c);
  const Vec2 d = rotate(theta, r);  // corner from the CG
  corner_impact(model, c, theta, G_vel, theta_dot);
  const Vec2 v_after = G_vel + theta_dot * rotate_derivative(theta, r);
  const Vec2 corner = Vec2{X, model.h + Y} + d;
  after.G_vel = G_vel;
  after.theta_dot = theta_dot;
  after.x = corner.x - r.x;
  after.slip_velocity = std::abs(v_after.x) > 1e-12 ? v_after.x : 0.0;
  return after;
}

}  // namespace plinth::detail
