#pragma once
#include <vector>

#include "plinth/objects/body.hpp"  // kStandardGravity
#include "plinth/objects/ground_motion.hpp"

namespace plinth {

// The built-in seismic set (docs/motions.md): synthetic and deterministic, so that every
// command runs with no files. Eight motions: enveloped Kanai-Tajimi noise for firm and soft
// soil (seeds 1-4), a one-sine and a Ricker near-fault pulse, and two harmonic table motions.
// All horizontal, scaled to pga_g (default 0.3 g) in units of gravity_mps2 (the run's g).
std::vector<GroundMotion> default_seismic_set(double pga_g = 0.3, double gravity_mps2 = kStandardGravity);

}  // namespace plinth
