#pragma once
// What an object on a floor feels: the ground motion filtered by a linear modal building and,
// optionally, by a flexible support (a showcase, an anchored pedestal) under the object.
//
//   a_floor(t) = a_g(t) + sum_i Gamma_i phi_i(z) u_i''(t),
//   u_i'' + 2 zeta_i w_i u_i' + w_i^2 u_i = -a_g(t)      (modal relative response),
//
// each mode integrated exactly for the piecewise-linear ground (Nigam & Jennings 1969,
// objects/spectra.hpp). The default modes are those of a uniform shear building of height H:
// phi_n(z) = sin((2n - 1) pi z / (2H)), T_n = T_1 / (2n - 1), Gamma_n = 4 / ((2n - 1) pi)
// (a continuous uniform shear beam fixed at the base, free at the top), so Gamma_1 phi_1(H) = 4/pi.
// The support is one more oscillator driven by a_floor; its absolute acceleration is what the
// object stands on. docs/motions.md ("Floor motion") has the details and the code check.
#include <optional>
#include <string>
#include <vector>

#include "plinth/objects/ground_motion.hpp"

namespace plinth {

struct BuildingMode {
  double period_s = 0.0;
  double damping = 0.05;
  // Gamma_i phi_i(z) at the floor; nullopt = the uniform shear building's value for this mode
  // number (1-based position in FloorSpec::modes) at FloorSpec::z_over_h.
  std::optional<double> participation_times_shape;
  bool operator==(const BuildingMode&) const = default;
};

struct FlexibleSupport {
  double period_s = 0.0;
  double damping = 0.05;
  bool operator==(const FlexibleSupport&) const = default;
};

struct FloorSpec {
  double z_over_h = 0.0;               // floor height above the base over the building height, [0, 1]
  std::vector<BuildingMode> modes;     // at least one; modes[0] is the fundamental one (T_1)
  std::optional<FlexibleSupport> support;
  // Free vibration kept after the record (s): the building rings on after the ground stops.
  // nullopt = until the slowest oscillator's envelope exp(-zeta w t) is below 1 %, at most 60 s.
  std::optional<double> tail_s;
  bool operator==(const FloorSpec&) const = default;
};

// The first n modes of a uniform shear building of fundamental period T_1 and damping zeta.
std::vector<BuildingMode> shear_building_modes(double t1_s, double damping, int n);
// Gamma_n phi_n(z/H) of mode n (1-based) of the uniform shear building.
double shear_building_participation(int mode_number, double z_over_h);

// Throws std::invalid_argument naming the field when the spec is not physical.
void validate(const FloorSpec& floor);

// The absolute acceleration under the object. The output keeps the ground's samples where they
// are at most min(T)/40 apart (T over the modes and the support) and refines them linearly
// otherwise (exact for the piecewise-linear ground), so that reading the floor motion piecewise
// linearly is accurate to (2 pi / 40)^2 / 8 = 0.3 % of its peak; then appends tail_s of
// free vibration at the last step. A vertical channel is carried through unfiltered (zero in
// the tail). The name gets "@floor" appended.
GroundMotion floor_motion(const GroundMotion& ground, const FloorSpec& floor);

// The code check beside the time history: peak accelerations in m/s^2 and the code factors
// (design_spectrum.hpp) for the same floor, each applied to the ground motion's own PGA.
struct FloorCheck {
  std::string motion;
  double z_over_h = 0.0;
  double building_period_s = 0.0;
  double component_period_s = 0.0;         // the support's period, 0 when the object stands on the floor
  double ground_pga_mps2 = 0.0;
  double floor_pfa_mps2 = 0.0;             // peak of floor_motion (the object's base)
  double amplification = 0.0;              // floor_pfa / ground_pga
  double asce7_16_factor = 0.0;            // 1 + 2 z/h
  double asce7_22_factor = 0.0;            // H_f with T_a = T_1
  double ec8_factor = 0.0;                 // S_a / (alpha S) of EN 1998-1 (4.24)
  // The demand ratios max|a_h| / g (the uplift check against b/h) of the time history and of each
  // code formula.
  double demand_ratio = 0.0, asce7_16_demand_ratio = 0.0, asce7_22_demand_ratio = 0.0, ec8_demand_ratio = 0.0;
};
FloorCheck floor_check(const GroundMotion& ground, const GroundMotion& floor_motion, const FloorSpec& floor);

}  // namespace plinth
