#pragma once
// The approach many rocking/sliding codes use, as a baseline for the work-precision benchmark:
// classical fixed-step RK4 on the mode's ODE, with events found by a sign check between steps
// and applied at the end of the step where the sign changed (no root finding, no dense output):
// at an impact theta is reset to 0 and theta' multiplied by e.
//
// Modes: rest, slide (Coulomb, x'' = -a_h - sigma mu_k g_eff) and pure rocking about a sticking
// corner (Housner 1963, theta'' = -(m R / I_O) [s g_eff sin(alpha - s theta) + a_h cos(alpha - s theta)],
// s = +1 about the right corner). Not modelled, as in most such codes: slide-rock, free flight,
// pivot slip while rocking. Same conventions as plinth::simulate (docs/physics.md).

#include <numbers>
#include <vector>

#include "plinth/objects/body.hpp"
#include "plinth/objects/ground_motion.hpp"

namespace plinth::bench {

struct Rk4Options {
  // Steps per record sample interval: the step is dt / substeps (dt/1, dt/10, dt/100).
  int substeps = 1;
  double initial_theta = 0.0;  // rad, free rocking from a tilt
  double overturn_angle_rad = std::numbers::pi / 2;
  double after_motion_s = 10.0;  // zero base motion after the record, until rest, at most this long
  // After the record the step is that of the last sample interval. A rocking body returns to
  // rest when |theta'| after an impact falls below rest_omega_factor p alpha (its next lobe would
  // be ~1e-6 alpha high) or when two impacts come on consecutive steps: fixed-step codes need
  // such a guard to leave the Zeno tail, where the impacts come faster than the step.
  double rest_omega_factor = 1e-3;
  bool record_events = true;
};

enum class Rk4Event { Slip, Stick, Reverse, Uplift, Impact, Rest, Overturn };
enum class Rk4Mode { Rest, Slide, Rock };

struct Rk4EventRecord {
  double time_s = 0.0;
  Rk4Event kind = Rk4Event::Impact;
};

struct Rk4Result {
  double max_abs_theta = 0.0;
  double max_abs_slide = 0.0;
  double residual_slide = 0.0;
  bool overturned = false;
  double overturn_time_s = 0.0;
  int impacts = 0;
  long steps = 0;
  double end_time_s = 0.0;
  Rk4Mode final_mode = Rk4Mode::Rest;
  std::vector<Rk4EventRecord> events;
};

// Simulates body on surface under motion (horizontal and vertical channels, piecewise linear).
Rk4Result simulate_rk4(const RigidBody& body, const Surface& surface, const GroundMotion& motion,
                       const Rk4Options& options);

}  // namespace plinth::bench
