#pragma once
// Impact maps: the velocity jumps at a rocking impact (theta -> 0 onto the other corner) and at
// a corner landing, with Coulomb friction on the impulse (docs/physics.md "Impacts with
// friction"). Plain functions of the constant Model; run once per impact, not per step.

#include "dynamics.hpp"

namespace plinth::detail {

// Velocity change of a contact point per unit impulse, dv = K P. The tangential impulse acts at
// the base (height -h from the CG, lever t_C.x about the CG); the normal one at a base point
// whose lever is t_Q (t_Q = t_C for a point impulse at the contact corner).
struct ImpactMatrix {
  double xx = 0.0, xy = 0.0, yx = 0.0, yy = 0.0;
  Vec2 operator*(Vec2 p) const { return {xx * p.x + xy * p.y, yx * p.x + yy * p.y}; }
};
ImpactMatrix impact_matrix(const Model& model, Vec2 t_contact, Vec2 t_normal);

// Plastic impact at a base point arriving with velocity v (v.y < 0): the impulse that brings
// its normal velocity to zero under Coulomb's law at the velocity level (Moreau's impact law,
// as in Moreau-Jean time stepping): it sticks when the impulse that stops it lies in the cone
// |P_x| <= mu_s P_y; otherwise it slips with P_x = -sigma mu_k P_y, sigma the sign of its slip
// velocity after the impact. From zero slip velocity that is the reverse of the sticking
// impulse's P_x; from a nonzero one it is that slip's direction unless friction reverses it
// within the impulse, in which case the reversed direction is the consistent one. Zero when
// v.y >= 0. Never raises the kinetic energy (tested over random K, v and mu).
Vec2 plastic_impulse(const ImpactMatrix& K, Vec2 v, double mu_s, double mu_k);

// The velocities just after a rocking impact from a sticking pivot.
struct RockingImpact {
  double theta_dot = 0.0;      // about the new pivot (0: the body lands flat)
  double slip_velocity = 0.0;  // of the new pivot along the base (0: it sticks)
};

// Rotation about `old_pivot` at theta = 0 with theta' = theta_dot_before onto the other corner.
// When the impulse that gives theta'+ = e theta'- about a sticking new pivot lies inside the
// friction cone ((1 - e) h <= mu_s (e b_new + b_old)), that is the answer, as in Housner's
// model. Otherwise the new pivot slips, with the total impulse on the cone:
//  - e >= Housner's e_H: the normal impulse acts at the base point that gives e when it sticks
//    (a distributed contact; e_H is the point impulse at the corner itself);
//  - e < e_H (no contact point within the base gives it): the corner impulse's rotation
//    theta'_1 (Routh, as above) reduced by e / e_H, the normal velocity of the new corner zero,
//    and the tangential impulse mu_k times the normal one.
// Both reduce to the sticking rule at the cone's edge and to the rigid corner impact at e = e_H.
RockingImpact rocking_impact(const Model& model, Corner old_pivot, double theta_dot_before);

}  // namespace plinth::detail

namespace plinth::detail {

// Plastic impact at corner c at angle theta (its normal velocity vanishes, no rebound) with
// Coulomb friction on the impulse (plastic_impulse). Updates the CG velocity and theta'; no
// impulse when the corner does not approach the base.
void corner_impact(const Model& model, Corner c, double theta, Vec2& G_vel, double& theta_dot);

// A rocking impact from a slipping pivot (CG velocity G_vel, theta' = theta_dot_before at
// theta = 0): the new corner's impact is the plastic, friction-limited one of a landing (the e
// rule, derived for a sticking pivot, could add energy here). Turning back towards the old
// corner would drive that corner into the base: it is stopped as well, and the body lands flat,
// moving with its CG (theta_dot 0, slip_velocity the CG's).
RockingImpact rocking_impact_from_slip(const Model& model, Corner old_pivot, Vec2 G_vel, double theta_dot_before);

// The end of a rocking impact sequence (docs/physics.md "Zeno"), decided just after an impact
// onto corner c that leaves theta' = omega and the corner slipping at slip_velocity.
struct ZenoDecision {
  bool ends = false;     // the sequence ends here, at its accumulation time
  double tail_s = 0.0;   // the rest of the sequence's duration (the geometric series)
  PivotDynamics sticking;  // rock_dynamics about c at theta = 0 with theta' = omega
};
ZenoDecision zeno_decision(const Model& model, Corner c, double omega, double slip_velocity, const Forcing& f,
                           double atol, double event_tol, double zeno_tail_s);

// Landing from flight on corner c (CG displaced by (X, Y), velocity G_vel, rotation theta,
// theta_dot): a plastic impact there with Coulomb friction on the impulse (docs/physics.md
// "Landing"). Landing flat (both corners at once) loses the vertical velocity and keeps the
// horizontal one.
struct LandingImpact {
  bool flat = false;
  Vec2 G_vel;                  // the CG's velocity after
  double theta_dot = 0.0;      // after (flat: unchanged, the flat mode sets it to 0)
  double x = 0.0;              // the slide of the corner it stands on
  double slip_velocity = 0.0;  // of that corner (flat: the CG's horizontal velocity)
};
LandingImpact landing_impact(const Model& model, Corner c, double theta, double X, double Y, Vec2 G_vel,
                             double theta_dot);

}  // namespace plinth::detail
