#pragma once
// Motions shared by the recommender's tests.
#include "plinth/objects/generators.hpp"

namespace plinth::testing {

// A harmonic ground acceleration of amplitude accel_g (standard g), f_hz, duration_s, no ramp.
inline GroundMotion harmonic_g(double accel_g, double f_hz, double duration_s) {
  HarmonicSpec h;
  h.frequency_hz = f_hz;
  h.acceleration_amplitude_mps2 = accel_g * kStandardGravity;
  h.duration_s = duration_s;
  GroundMotion m = make_harmonic(h);
  m.name = "harmonic";
  return m;
}

}  // namespace plinth::testing
