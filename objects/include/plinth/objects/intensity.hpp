#pragma once
#include "plinth/objects/ground_motion.hpp"

namespace plinth {

// Intensity measures of the horizontal channel. Velocity and displacement come from
// trapezoidal integration of the piecewise-linear acceleration (exact for it), with no
// baseline correction.
struct IntensityMeasures {
  double pga_mps2 = 0.0;
  double pga_time_s = 0.0;
  double pgv_mps = 0.0;
  double pgd_m = 0.0;
  double arias_intensity_mps = 0.0;     // I_a = pi / (2 g) * integral a^2 dt
  double significant_duration_s = 0.0;  // D5-95: time between 5 % and 95 % of I_a
  double duration_s = 0.0;
  double pga_v_mps2 = 0.0;              // peak vertical acceleration (0 when none)
};
IntensityMeasures intensity_measures(const GroundMotion& motion);

}  // namespace plinth
