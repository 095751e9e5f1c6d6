#pragma once
// The mode machine's decisions (docs/physics.md "Mode transitions"): from a contact state and
// the forcing at one instant, which mode the body is in next. Pure functions of (model,
// forcing, state) returning a Transition value; the Simulation commits it (state, bookkeeping,
// the event record). They run once per event, not per step.

#include "dynamics.hpp"

namespace plinth::detail {

// The body's contact state. Flat modes use x, x_dot; pivot modes theta, theta_dot, x (the
// pivot's slide) and x_dot (its slip velocity); flight uses X, Y, X_dot, Y_dot (the CG's
// displacement) and theta, theta_dot.
struct ContactState {
  Mode mode = Mode::Rest;
  Corner pivot = Corner::Right;
  int sigma = 0;  // slip direction in slide and slide-rock
  double x = 0.0, x_dot = 0.0, theta = 0.0, theta_dot = 0.0;
  double X = 0.0, Y = 0.0, X_dot = 0.0, Y_dot = 0.0;
};

// Constraints that are exactly at their threshold now and violated just after (found by the
// rest closed form), forced on choose_flat.
struct Flags {
  bool uplift_right = false;  // rotation about the right corner is demanded (N_L < 0)
  bool uplift_left = false;
  int slip = 0;  // slip demanded in this direction (+1: +x relative to the base), 0: none
};

struct Transition {
  ContactState state;  // after the transition
  // A mode change (or a new slip direction): booked and recorded as an event of this kind.
  // Without one, state.mode, pivot and sigma are those before.
  bool changes_mode = false;
  EventKind kind = EventKind::Stick;
  // Painleve's case: the pivot is held and the pivot-slip guard suspended (docs/physics.md).
  bool pivot_held = false;
  // K2's held lift-off: the pivot keeps contact with N taken as zero, and the lift guard watches
  // whether flight becomes consistent (docs/physics.md "Grazing lift-off").
  bool lift_held = false;
  // An impulse that stopped a slipping pivot (tangential impact): the kinetic energy it took.
  bool impact = false;
  double energy_before_j = 0.0, energy_after_j = 0.0;
};

// What the decisions need besides the model: atol, the smallest resolvable tilt.
struct TransitionContext {
  const Model& model;
  double atol = 0.0;
};

// Flat contact (theta = 0, theta' = 0) with the given slip velocity: rest, slide, or the
// start of rotation (docs/physics.md "Leaving rest").
Transition choose_flat(const TransitionContext& cx, ContactState s, const Forcing& f, double slip_velocity,
                       Flags flags);
// Contact at corner c only, with theta on c's side (or zero and turning towards it).
// `sticking`, when given, is rock_dynamics(c, theta, theta_dot, f), already computed.
Transition choose_pivot(const TransitionContext& cx, ContactState s, Corner c, double theta, double theta_dot,
                        double slip_velocity, const Forcing& f, const PivotDynamics* sticking = nullptr);
// The sticking pivot's friction limit is reached (the pivot-slip guard).
Transition pivot_starts_slipping(const TransitionContext& cx, ContactState s, const Forcing& f);
// The pivot corner leaves the base: flight from the pivot state.
Transition lift_off(const Model& model, ContactState s, Corner c);
// The pivot's normal force would pull (N < 0) in the state s (theta, theta', x' at pivot c): flight
// if the pivot corner would then move away from the base; else a slipping pivot with N >= 0; else,
// under K2, the pivot held with its lift-off suspended (recorded as `kind`); else flight.
Transition leave_pivot(const TransitionContext& cx, ContactState s, Corner c, const Forcing& f, EventKind kind);
// Both corners leave the base at once (apparent gravity <= 0), keeping the slip velocity.
Transition fly_from_flat(ContactState s, double slip_velocity);

// Slip direction at a pivot that cannot stick: against the friction it needed if the slipping
// solution then accelerates the pivot that way, else the other way; 0 when neither is consistent.
int consistent_slip_direction(const Model& model, Corner c, double theta, double theta_dot, double needed_friction,
                              const Forcing& f);

}  // namespace plinth::detail
