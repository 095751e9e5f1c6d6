#pragma once
// Two horizontal components of one motion (a pair) and the object's orientation relative to
// them (docs/spec.md "pair", docs/physics.md "Two horizontal components").
//
// Convention: component 1 (accel_h_mps2) along X, component 2 (accel_h2_mps2) along Y, a right
// angle apart. A direction at angle psi from X (towards Y) sees the projection
//   a_psi(t) = a_1(t) cos psi + a_2(t) sin psi,
// piecewise linear like both components. The object's width axis lies at psi, its depth axis at
// psi + 90 degrees.

#include <optional>
#include <vector>

#include "plinth/objects/body.hpp"
#include "plinth/objects/ground_motion.hpp"

namespace plinth {

// The pair of `first` and `second` (their horizontal channels) on first's time grid; where the
// grids differ, second is interpolated piecewise linearly onto it (zero outside its span). The
// vertical channel is first's; second must have none. With a correlation rho (|rho| <= 1) the
// second component becomes rho a_1 + sqrt(1 - rho^2) a_2: for two independent, equally strong
// components (two generated records of different seeds) the pair then has correlation rho.
// Throws std::invalid_argument for an invalid motion, a vertical channel on second, |rho| > 1.
GroundMotion make_motion_pair(GroundMotion first, const GroundMotion& second,
                              std::optional<double> correlation = std::nullopt);

// A pair's second component as a one-component motion (its horizontal channel becomes
// accel_h_mps2; the vertical channel is dropped). Throws std::invalid_argument for a motion
// that is not a pair.
GroundMotion second_component(const GroundMotion& pair);

// The planar motion along the direction psi (radians): a_1 cos psi + a_2 sin psi, with the
// vertical channel kept. A one-component motion is a pair with a zero second component.
GroundMotion project(const GroundMotion& motion, double psi_rad);

// Peak over all directions of the horizontal acceleration, RotD100 of the PGA:
// max_psi max_t |a_psi(t)| = max_t |(a_1, a_2)(t)|, attained at the samples (the norm of a
// linear vector function is convex on each segment). Exact; no angle grid.
double rotd100_pga(const GroundMotion& motion);
// Peak over all directions of the horizontal ground velocity, the PGV analogue of rotd100_pga:
// max_t |(v_1, v_2)(t)|, each v_i integrated exactly from rest at the first sample (as
// intensity_measures). With a_i linear on a sample interval, v_i is quadratic there, |v|^2
// quartic, and its interior stationary points are the roots of the cubic v . a, found on each
// interval by bisection between the cubic's own turning points (no sampling). One component, or
// an interval where the second is zero: the closed form of intensity_measures, to the bit.
double rotd100_pgv(const GroundMotion& motion);
// The direction-independent demand ratio max_t |(a_1, a_2)(t)| / (g + a_v(t)) (+inf when
// g + a_v <= 0 at a sample); one component: peak_demand_ratio of criteria.hpp.
double rotd100_demand_ratio(const GroundMotion& motion, double gravity_mps2 = kStandardGravity);

// The RotD100 pseudo-acceleration spectrum: at each period, w^2 max_t |(u_1, u_2)(t)| of the
// oscillator responses to both components (the response along psi is u_1 cos psi + u_2 sin psi
// by linearity, so the peak over psi is the peak of the vector norm). The norm is taken at the
// samples of the response (oscillator_response, steps of at most T/10 added), so it is exact to
// second order in the step. One component: its own spectrum at those samples.
std::vector<double> rotd100_spectrum(const GroundMotion& motion, const std::vector<double>& periods_s,
                                     double damping = 0.05);

// Arias-type energy of the direction psi, integral of a_psi^2 dt for piecewise-linear input
// (exact: the square of a linear function integrates in closed form). Ranks directions for
// sliding, which grows with the energy delivered along the axis.
double directional_energy(const GroundMotion& motion, double psi_rad);

// The demand ratio along the direction psi, peak_demand_ratio(project(motion, psi_rad)) to the
// bit, without building the projected motion (+inf when g + a_v <= 0 at a sample).
double directional_demand_ratio(const GroundMotion& motion, double psi_rad, double gravity_mps2 = kStandardGravity);

}  // namespace plinth
