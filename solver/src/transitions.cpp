#include "transitions.hpp"

#include <cmath>

#include "impact_maps.hpp"

namespace plinth::detail {

namespace {

int sign_of(double v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }

// Into mode m about `pivot`, slipping in direction sigma: an event of this kind.
Transition enter(ContactState s, Mode m, Corner pivot, int sigma, EventKind kind) {
  s.mode = m;
  s.pivot = pivot;
  s.sigma = sigma;
  Transition t;
  t.state = s;
  t.changes_mode = true;
  t.kind = kind;
  return t;
}

Transition unchanged(const ContactState& s) {
  Transition t;
  t.state = s;
  return t;
}

// Painleve's case: the pivot can neither stick (friction limit exceeded) nor slip consistently
// in either direction. The pivot is held (the limit of a tangential impact) and the friction
// check is suspended until the demand is back within mu_s N (docs/physics.md).
Transition hold_pivot(const ContactState& s, Corner c, EventKind kind) {
  Transition t = enter(s, Mode::Rock, c, 0, kind);
  t.pivot_held = true;
  return t;
}

// The pivot corner c slips (x_dot) where no slipping solution exists: an impulse at c stops it
// (P = -K^-1 v, v = (x', 0)), dissipating -v.K^-1 v / 2; lift-off if that impulse would pull.
Transition tangential_impact(const TransitionContext& cx, const ContactState& s, Corner c, const Forcing& f) {
  const Model& model = cx.model;
  const Angle a = Angle::of(s.theta);
  const Vec2 t = rotate_derivative(a, model.corner_vector(c));
  const Vec2 G_vel = Vec2{s.x_dot, 0.0} - s.theta_dot * t;
  const double E_before = mechanical_energy(model, {}, G_vel, s.theta_dot);
  const ImpactMatrix K = impact_matrix(model, t, t);
  const double det = K.xx * K.yy - K.xy * K.yx;
  const Vec2 P{-K.yy * s.x_dot / det, K.yx * s.x_dot / det};
  if (!(P.y >= 0.0)) return lift_off(model, s, c);
  const Vec2 G_after = G_vel + model.inverse_mass * P;
  const double w = s.theta_dot + dot(t, P) / model.inertia_cg;
  // Flat, with a lobe below atol to come (as at a rocking impact): it rests.
  const double restoring = -side(c) * rock_dynamics(model, c, a, w, f).theta_ddot;
  Transition next;
  double E_after = 0.0;
  if (s.theta == 0.0 && restoring > 0.0 && w * w < 2.0 * restoring * cx.atol) {
    next = choose_flat(cx, s, f, 0.0, {});
  } else {
    E_after = mechanical_energy(model, {}, G_after, w);
    next = choose_pivot(cx, s, c, s.theta, w, 0.0, f);
  }
  next.impact = true;  // the pivot then sticks: no second tangential impact follows
  next.energy_before_j = E_before;
  next.energy_after_j = E_after;
  return next;
}

}  // namespace

int consistent_slip_direction(const Model& model, Corner c, double theta, double theta_dot, double needed_friction,
                              const Forcing& f) {
  // At the stick limit with mu_k = mu_s the slipping solution starts with zero pivot acceleration
  // (it equals the sticking one), so "that way" allows a round-off margin of 1e-9 g.
  const int preferred = needed_friction > 0.0 ? -1 : 1;
  const double margin = 1e-9 * model.g;
  for (int sigma : {preferred, -preferred}) {
    PivotDynamics d;
    if (slide_rock_dynamics(model, c, sigma, theta, theta_dot, f, d) && sigma * d.pivot_acc_x > -margin) return sigma;
  }
  return 0;
}

Transition fly_from_flat(ContactState s, double slip_velocity) {
  s.theta = 0.0;
  s.theta_dot = 0.0;
  s.X = s.x;
  s.Y = 0.0;
  s.X_dot = slip_velocity;
  s.Y_dot = 0.0;
  return enter(s, Mode::Flight, s.pivot, 0, EventKind::Liftoff);
}

Transition lift_off(const Model& model, ContactState s, Corner c) {
  const Vec2 r = model.corner_vector(c);
  const Vec2 G = Vec2{s.x + r.x, 0.0} - rotate(s.theta, r);
  const Vec2 Gv = Vec2{s.x_dot, 0.0} - s.theta_dot * rotate_derivative(s.theta, r);
  s.X = G.x;
  s.Y = G.y - model.h;
  s.X_dot = Gv.x;
  s.Y_dot = Gv.y;
  return enter(s, Mode::Flight, c, 0, EventKind::Liftoff);
}

// `flags` force constraints that are exactly at their threshold now and violated just after.
Transition choose_flat(const TransitionContext& cx, ContactState s, const Forcing& f, double slip_velocity,
                       Flags flags) {
  const Model& model = cx.model;
  s.theta = 0.0;
  s.theta_dot = 0.0;
  s.x_dot = slip_velocity;
  if (!(f.g_eff(model) > 0.0)) return fly_from_flat(s, slip_velocity);
  if (slip_velocity != 0.0) {
    const int sigma = sign_of(slip_velocity);
    const FlatForces ff = slide_forces(model, f, sigma);
    if (ff.normal_left >= 0.0 && ff.normal_right >= 0.0) {
      if (s.mode != Mode::Slide || sigma != s.sigma) return enter(s, Mode::Slide, s.pivot, sigma, EventKind::Slip);
      return unchanged(s);
    }
    // Kinetic friction tips it (mu_k > b/h). Unless the tilt it would reach before the slip
    // stops is below atol, which no step can resolve: then it slides flat (the end of the
    // slide / slide-rock / rock / impact cascades that follow a flat landing at speed).
    const Corner c = ff.normal_left < 0.0 ? Corner::Right : Corner::Left;
    PivotDynamics d;
    if (slide_rock_dynamics(model, c, sigma, 0.0, 0.0, f, d) && sigma * d.pivot_acc_x < 0.0) {
      const double t_stop = slip_velocity / d.pivot_acc_x;
      if (0.5 * std::abs(d.theta_ddot) * t_stop * t_stop < cx.atol) {
        if (s.mode != Mode::Slide || sigma != s.sigma) return enter(s, Mode::Slide, s.pivot, sigma, EventKind::Slip);
        return unchanged(s);
      }
    }
    return choose_pivot(cx, s, c, 0.0, 0.0, slip_velocity, f);
  }
  const FlatForces ff = rest_forces(model, f);
  const double N = ff.normal_left + ff.normal_right;
  flags.uplift_right |= ff.normal_left < 0.0;
  flags.uplift_left |= ff.normal_right < 0.0;
  if (flags.slip == 0 && !sticks(model.mu_s, N, ff.friction)) flags.slip = ff.friction > 0.0 ? -1 : 1;
  if (flags.uplift_right || flags.uplift_left) {
    // Rotation is demanded. It starts with the pivot sticking if friction allows, else with it
    // slipping, provided the slipping solution still turns the body that way; otherwise the
    // friction cannot hold the moment and the body slides flat (Shenton's slide region).
    const Corner c = flags.uplift_right ? Corner::Right : Corner::Left;
    // At the double threshold (mu_s = b/h: slip due at the same instant, flags.slip) the pivot
    // would stick only at equality, and just after it could not: the sticking start is taken
    // only with the friction strictly inside the cone there.
    const PivotDynamics d = rock_dynamics(model, c, 0.0, 0.0, f);
    if (d.contact_force.y >= 0.0 &&
        sticks(model.mu_s, d.contact_force.y, d.contact_force.x, flags.slip != 0 ? 1.0 - 1e-12 : 1.0)) {
      return enter(s, Mode::Rock, c, 0, EventKind::Uplift);
    }
    const int sigma = d.contact_force.x > 0.0 ? -1 : 1;
    PivotDynamics ds;
    if (slide_rock_dynamics(model, c, sigma, 0.0, 0.0, f, ds) && side(c) * ds.theta_ddot > 0.0) {
      if (ds.contact_force.y < 0.0) return lift_off(model, s, c);
      return enter(s, Mode::SlideRock, c, sigma, EventKind::Uplift);
    }
    if (flags.slip == 0) flags.slip = ff.friction > 0.0 ? -1 : 1;
  }
  if (flags.slip != 0) {
    const int sigma = flags.slip;  // against the friction it needed
    const FlatForces fs = slide_forces(model, f, sigma);
    if (fs.normal_left >= 0.0 && fs.normal_right >= 0.0) {
      s.x_dot = 0.0;
      return enter(s, Mode::Slide, s.pivot, sigma, s.mode == Mode::Slide ? EventKind::Reverse : EventKind::Slip);
    }
    // Kinetic friction alone tips it (mu_k > b/h): slide-rock from the start.
    const Corner c = fs.normal_left < 0.0 ? Corner::Right : Corner::Left;
    return enter(s, Mode::SlideRock, c, sigma, EventKind::Slip);
  }
  if (s.mode != Mode::Rest) return enter(s, Mode::Rest, s.pivot, 0, EventKind::Stick);
  return unchanged(s);
}

Transition choose_pivot(const TransitionContext& cx, ContactState s, Corner c, double theta, double theta_dot,
                        double slip_velocity, const Forcing& f, const PivotDynamics* sticking) {
  const Model& model = cx.model;
  s.theta = theta;
  s.theta_dot = theta_dot;
  s.x_dot = slip_velocity;
  const Mode before = s.mode;
  const EventKind kind = before == Mode::Rest || before == Mode::Slide ? EventKind::Uplift : EventKind::PivotStick;
  auto to_flight = [&] { return leave_pivot(cx, s, c, f, kind); };
  if (!(f.g_eff(model) > 0.0)) return lift_off(model, s, c);
  if (slip_velocity != 0.0) {
    const int sigma = sign_of(slip_velocity);
    PivotDynamics d;
    // No slipping solution (Painleve: mu_k too large for this posture): the slip is stopped
    // impulsively, the limit of a tangential impact, and the pivot starts from rest.
    if (!slide_rock_dynamics(model, c, sigma, theta, theta_dot, f, d)) return tangential_impact(cx, s, c, f);
    if (d.contact_force.y < 0.0) return to_flight();
    return enter(s, Mode::SlideRock, c, sigma,
                 before == Mode::Rest || before == Mode::Slide ? EventKind::Uplift : EventKind::PivotSlip);
  }
  const PivotDynamics d = sticking ? *sticking : rock_dynamics(model, c, theta, theta_dot, f);
  if (d.contact_force.y < 0.0) return to_flight();
  if (sticks(model.mu_s, d.contact_force.y, d.contact_force.x)) return enter(s, Mode::Rock, c, 0, kind);
  // The pivot slips, in the direction in which the slipping solution accelerates it.
  const int sigma = consistent_slip_direction(model, c, theta, theta_dot, d.contact_force.x, f);
  if (sigma == 0) return hold_pivot(s, c, kind);
  PivotDynamics ds;
  slide_rock_dynamics(model, c, sigma, theta, theta_dot, f, ds);
  if (ds.contact_force.y < 0.0) return to_flight();
  return enter(s, Mode::SlideRock, c, sigma, before == Mode::Rock ? EventKind::PivotSlip : kind);
}

Transition leave_pivot(const TransitionContext& cx, ContactState s, Corner c, const Forcing& f, EventKind kind) {
  const Model& model = cx.model;
  // Leaving the base is consistent only if the free corner would then move away from it
  // (P_c,y'' >= 0 in flight). When it would not, a pivot that cannot stick must slip: a slipping
  // pivot with N >= 0 in either direction is taken.
  if (flight_corner_acc_y(model, c, Angle::of(s.theta), s.theta_dot, f) < 0.0 && s.x_dot == 0.0) {
    for (int sigma : {1, -1}) {
      PivotDynamics d;
      if (slide_rock_dynamics(model, c, sigma, s.theta, s.theta_dot, f, d) && d.contact_force.y >= 0.0 &&
          sigma * d.pivot_acc_x > -1e-9 * model.g) {
        return enter(s, Mode::SlideRock, c, sigma, EventKind::PivotSlip);
      }
    }
    // K2's N < 0 comes from its small-angle kinematics, and flight (exact kinematics) would land
    // at once: neither mode is consistent. The pivot is held, as in Painleve's case.
    if (model.linearized) {
      Transition t = hold_pivot(s, c, kind);
      t.lift_held = true;
      return t;
    }
  }
  return lift_off(model, s, c);
}

Transition pivot_starts_slipping(const TransitionContext& cx, ContactState s, const Forcing& f) {
  const Model& model = cx.model;
  const Corner c = s.pivot;
  const PivotDynamics d = rock_dynamics(model, c, s.theta, s.theta_dot, f);
  s.x_dot = 0.0;
  const int sigma = consistent_slip_direction(model, c, s.theta, s.theta_dot, d.contact_force.x, f);
  if (sigma == 0) return hold_pivot(s, c, EventKind::PivotStick);
  // Still flat (the slip is due at the instant of uplift): if slipping would turn the body back
  // into the base rather than lift it, it slides flat.
  PivotDynamics ds;
  if (s.theta == 0.0 && s.theta_dot == 0.0 && slide_rock_dynamics(model, c, sigma, 0.0, 0.0, f, ds) &&
      !(side(c) * ds.theta_ddot > 0.0))
    return choose_flat(cx, s, f, 0.0, {false, false, sigma});
  return enter(s, Mode::SlideRock, c, sigma, EventKind::PivotSlip);
}

}  // namespace plinth::detail
