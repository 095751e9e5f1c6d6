#pragma once
// Scene builders shared by the solver tests.
#include <cmath>
#include <vector>

#include "plinth/objects/body.hpp"
#include "plinth/objects/ground_motion.hpp"
#include "plinth/solver/simulate.hpp"

namespace plinth::testing {

inline constexpr double kG = kStandardGravity;

// Uniform block of full width 2b and height 2h (1 kg unless given).
inline RigidBody block(double b, double h, double mass = 1.0) { return make_body({2 * b, 2 * h, mass}); }

// The off-centre body of the peer-engine comparison (impacts with friction): b_l 0.1 m,
// b_r 0.2 m, h 0.5 m, 1 kg, I_G of a uniform 0.3 x 1 m slab.
inline RigidBody off_centre_body() {
  return RigidBody{0.10, 0.20, 0.5, 1.0, 0.0908333333333333, 1.0};
}

inline Surface surface(double mu_s, double mu_k, double e) { return Surface{mu_s, mu_k, e}; }
inline Surface surface(double mu_s, double mu_k) { return Surface{mu_s, mu_k, std::nullopt}; }

// Zero base motion for duration_s.
inline GroundMotion still(double duration_s) {
  return GroundMotion{"still", {0.0, duration_s}, {0.0, 0.0}, {}};
}

// Constant horizontal acceleration a from t = 0 for duration_s (a step at t = 0).
inline GroundMotion constant(double a_mps2, double duration_s) {
  return GroundMotion{"constant", {0.0, duration_s}, {a_mps2, a_mps2}, {}};
}

// A sampled function a(t) on [0, duration] at step dt.
template <class F>
GroundMotion sampled(F&& a, double duration_s, double dt_s, const char* name = "sampled") {
  GroundMotion m;
  m.name = name;
  const int n = static_cast<int>(std::ceil(duration_s / dt_s - 1e-9));
  for (int i = 0; i <= n; ++i) {
    const double t = std::min(duration_s, i * dt_s);
    m.time_s.push_back(t);
    m.accel_h_mps2.push_back(a(t));
  }
  return m;
}

inline GroundMotion mirrored(GroundMotion m) {
  for (double& a : m.accel_h_mps2) a = -a;
  return m;
}

}  // namespace plinth::testing
