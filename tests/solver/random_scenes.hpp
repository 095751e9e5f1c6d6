#pragma once
// Random scenes for the property tests: blocks and off-centre bodies, surfaces with
// mu_k <= mu_s and e in [0, 1], motions from the generators (harmonic, pulses, Kanai-Tajimi)
// with random scaling and sometimes a vertical channel. Reproducible from a seed with every
// standard library: only std::mt19937_64 (fully specified) and hand-made draws are used.
// The motion builders are shared with the tests that pin single scenes, so that a scene's
// description (all numbers printed to 17 digits) rebuilds it exactly.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <future>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>

#include "plinth/objects/body.hpp"
#include "plinth/objects/generators.hpp"
#include "plinth/objects/ground_motion.hpp"
#include "plinth/objects/intensity.hpp"
#include "plinth/solver/simulate.hpp"

namespace plinth::testing {

// std::uniform_real_distribution is implementation-defined; these draws are not.
class Dice {
 public:
  explicit Dice(std::uint64_t seed) : rng_(seed) {}
  double unit() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  double log_uniform(double lo, double hi) { return lo * std::pow(hi / lo, unit()); }
  bool chance(double p) { return unit() < p; }
  int pick(int n) { return static_cast<int>(unit() * n); }  // 0 .. n-1
  std::uint64_t bits() { return rng_(); }

 private:
  std::mt19937_64 rng_;
};

struct Scene {
  RigidBody body;
  Surface surface;
  GroundMotion motion;
  bool symmetric = false;   // a uniform block (b_l = b_r): mirror symmetry applies exactly
  std::string description;  // every parameter, enough to rebuild the scene by hand
};

struct SceneRanges {
  bool blocks_only = false;
  double max_duration_s = 4.0;  // length of the strong part of the motion
};

inline std::string fmt17(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

// --- motion builders (the parameters printed in Scene::description) ---------------------

inline GroundMotion harmonic_motion(double f_hz, double a_mps2, double duration_s, double phase_rad, double ramp_s) {
  HarmonicSpec h;
  h.frequency_hz = f_hz;
  h.acceleration_amplitude_mps2 = a_mps2;
  h.duration_s = duration_s;
  h.phase_rad = phase_rad;
  h.ramp_s = ramp_s;
  return make_harmonic(h);
}

inline GroundMotion pulse_motion(int shape, double a_mps2, double f_hz, double phase_rad) {
  PulseSpec p;
  p.shape = static_cast<PulseShape>(shape);
  p.amplitude_mps2 = a_mps2;
  p.frequency_hz = f_hz;
  p.phase_rad = phase_rad;
  return make_pulse(p);
}

// Enveloped Kanai-Tajimi noise: rise over the first 20 %, plateau to 50 %, decay 1/s.
inline GroundMotion kanai_tajimi_motion(double omega_g, double zeta_g, double pga_mps2, double duration_s, double dt_s,
                                        std::uint64_t seed) {
  KanaiTajimiSpec k;
  k.omega_g_rad_s = omega_g;
  k.zeta_g = zeta_g;
  k.target_pga_mps2 = pga_mps2;
  k.duration_s = duration_s;
  k.dt_s = dt_s;
  k.seed = seed;
  k.rise_s = 0.2 * duration_s;
  k.plateau_end_s = 0.5 * duration_s;
  k.decay_per_s = 1.0;
  return make_kanai_tajimi(k);
}

// `vertical`'s (horizontal) channel, interpolated at m's sample times, as m's vertical channel.
inline GroundMotion with_vertical(GroundMotion m, const GroundMotion& vertical) {
  m.accel_v_mps2.resize(m.size());
  for (std::size_t i = 0; i < m.size(); ++i) m.accel_v_mps2[i] = accel_h_at(vertical, m.time_s[i]);
  return m;
}

namespace detail_scenes {

// A motion from one of the generators; `what` receives its parameters.
inline GroundMotion random_generated(Dice& d, double max_duration_s, double pga_max_g, std::ostringstream& what) {
  const int kind = d.pick(3);
  if (kind == 0) {
    const double f = d.uniform(0.5, 8.0);
    const double a = d.uniform(0.0, pga_max_g) * kStandardGravity;
    const double duration = d.uniform(1.0, max_duration_s);
    const double phase = d.chance(0.5) ? 0.0 : d.uniform(0.0, 6.283);
    const double ramp = d.chance(0.5) ? 0.0 : 0.2;
    what << "harmonic_motion(" << fmt17(f) << ", " << fmt17(a) << ", " << fmt17(duration) << ", " << fmt17(phase)
         << ", " << fmt17(ramp) << ")";
    return harmonic_motion(f, a, duration, phase, ramp);
  }
  if (kind == 1) {
    const int shape = d.pick(5);
    const double a = d.uniform(-pga_max_g, pga_max_g) * kStandardGravity;
    const double f = d.uniform(0.3, 5.0);
    const double phase = d.chance(0.7) ? 0.0 : d.uniform(0.0, 6.283);
    what << "pulse_motion(" << shape << ", " << fmt17(a) << ", " << fmt17(f) << ", " << fmt17(phase) << ")";
    return pulse_motion(shape, a, f, phase);
  }
  const double omega_g = d.uniform(8.0, 25.0);
  const double zeta_g = d.uniform(0.3, 0.8);
  const double pga = d.uniform(0.05, pga_max_g) * kStandardGravity;
  const double duration = d.uniform(2.0, max_duration_s + 2.0);
  const double dt = d.chance(0.5) ? 0.005 : 0.01;
  const std::uint64_t seed = d.bits() % 100000;
  what << "kanai_tajimi_motion(" << fmt17(omega_g) << ", " << fmt17(zeta_g) << ", " << fmt17(pga) << ", "
       << fmt17(duration) << ", " << dt << ", " << seed << ")";
  return kanai_tajimi_motion(omega_g, zeta_g, pga, duration, dt, seed);
}

}  // namespace detail_scenes

// The description reads as the C++ that rebuilds the scene, e.g.
//   body = make_body({w, h, m}); surface = {mu_s, mu_k, e}; motion = scaled(harmonic_motion(...), k)
inline Scene random_scene(Dice& d, const SceneRanges& ranges = {}) {
  Scene s;
  std::ostringstream what;

  // Geometry: R from 5 cm to 3 m, alpha from slender to squat, mass from 0.5 kg to 5 t.
  const double R = d.log_uniform(0.05, 3.0);
  const double alpha = d.uniform(0.05, 1.3);
  const double mass = d.log_uniform(0.5, 5000.0);
  const double b = R * std::sin(alpha), h = R * std::cos(alpha);
  if (ranges.blocks_only || d.chance(0.6)) {
    s.body = make_body({2 * b, 2 * h, mass});
    s.symmetric = true;
    what << "body = make_body({" << fmt17(2 * b) << ", " << fmt17(2 * h) << ", " << fmt17(mass) << "});";
  } else {
    // Off-centre CG, any inertia between a point-like core and a thin shell.
    s.body.half_width_right_m = b;
    s.body.half_width_left_m = b * d.uniform(0.4, 2.5);
    s.body.cg_height_m = h;
    s.body.mass_kg = mass;
    const double rg = d.uniform(0.2, 0.7) * R;
    s.body.inertia_cg_kgm2 = mass * rg * rg;
    s.body.top_height_m = h * d.uniform(1.2, 2.5);
    what << "body = RigidBody{" << fmt17(s.body.half_width_left_m) << ", " << fmt17(b) << ", " << fmt17(h) << ", "
         << fmt17(mass) << ", " << fmt17(s.body.inertia_cg_kgm2) << ", " << fmt17(s.body.top_height_m) << "};";
  }

  // Surface: mu_s in [0, 1.5]; mu_k = mu_s, a fraction of it, or the default 0.88 ratio;
  // e Housner's, 0, 1 or in between.
  s.surface.mu_s = d.chance(0.08) ? 0.0 : d.uniform(0.02, 1.5);
  const int k_rule = d.pick(3);
  if (k_rule == 0) s.surface.mu_k = s.surface.mu_s;
  if (k_rule == 1) s.surface.mu_k = s.surface.mu_s * d.uniform(0.5, 1.0);
  const int e_rule = d.pick(5);
  if (e_rule == 1) s.surface.restitution = 0.0;
  if (e_rule == 2) s.surface.restitution = 1.0;
  if (e_rule >= 3) s.surface.restitution = d.unit();
  what << " surface = {" << fmt17(s.surface.mu_s) << ", "
       << (s.surface.mu_k ? fmt17(*s.surface.mu_k) : std::string("std::nullopt")) << ", "
       << (s.surface.restitution ? fmt17(*s.surface.restitution) : std::string("std::nullopt")) << "};";

  // Motion: a generator, scaled by a random factor of either sign.
  what << " motion = ";
  std::ostringstream horizontal;
  GroundMotion m = detail_scenes::random_generated(d, ranges.max_duration_s, 1.5, horizontal);
  const double factor = (d.chance(0.5) ? -1.0 : 1.0) * d.uniform(0.25, 2.0);
  m = scaled(std::move(m), factor);
  const std::string scaled_text = "scaled(" + horizontal.str() + ", " + fmt17(factor) + ")";
  // A quarter of the scenes also shake vertically, a few of them beyond 1 g (flight).
  if (d.chance(0.25)) {
    const double pga_v_g = d.chance(0.2) ? d.uniform(0.9, 1.4) : d.uniform(0.0, 0.7);
    std::ostringstream vertical;
    const GroundMotion v = detail_scenes::random_generated(d, ranges.max_duration_s, pga_v_g, vertical);
    m = with_vertical(std::move(m), v);
    what << "with_vertical(" << scaled_text << ", " << vertical.str() << ");";
  } else {
    what << scaled_text << ";";
  }
  s.motion = std::move(m);
  s.description = what.str();
  return s;
}

// Energy scale of a run: the largest energy it reports, and m PGV^2. The work done by the base
// passes through +-m v^2 / 2 during the motion even when the net input is nearly zero (a full
// one-sine pulse on a frictionless block), so its rounding error is relative to that.
inline double energy_scale(const RigidBody& body, const GroundMotion& motion, const SimulationResult& r) {
  const EnergyReport& e = r.energy;
  const double pgv = intensity_measures(motion).pgv_mps;
  return std::max({std::abs(e.input_j), e.initial_j, e.friction_j + e.impact_j, body.mass_kg * pgv * pgv});
}

// Tolerance of the energy balance. Each accepted step keeps the local error of the state below
// rtol relative (atol is negligible against the sizes of the scenes); the energy is a smooth
// function of the state, and the work and friction integrals are carried in the same steps to
// the same order, so each step, and each event (an impact restarts the integration from a
// located state), adds at most about rtol of the energy scale; errors add at worst linearly.
// The factor 10 is the margin for steps whose embedded error estimate falls short of the true
// error (near events, where the derivatives change fast).
inline double energy_tolerance(const RigidBody& body, const GroundMotion& motion, const SimulationResult& r,
                               double rtol) {
  return 10.0 * rtol * (1.0 + r.tolerances.steps + r.impacts) * energy_scale(body, motion, r);
}

// simulate() on a worker thread, waiting at most `limit`: nullopt means it was still running (a
// hang). The worker owns copies of its inputs, so a run that never returns is left detached
// without touching freed memory; it dies with the test process. Exceptions propagate.
inline std::optional<SimulationResult> simulate_within(const Scene& scene, const SimulationOptions& options,
                                                       std::chrono::milliseconds limit) {
  struct Job {
    Scene scene;
    SimulationOptions options;
    std::promise<SimulationResult> result;
  };
  auto job = std::make_shared<Job>(Job{scene, options, {}});
  std::future<SimulationResult> done = job->result.get_future();
  std::thread([job] {
    try {
      job->result.set_value(simulate(job->scene.body, job->scene.surface, job->scene.motion, job->options));
    } catch (...) {
      job->result.set_exception(std::current_exception());
    }
  }).detach();
  if (done.wait_for(limit) != std::future_status::ready) return std::nullopt;
  return done.get();
}

}  // namespace plinth::testing
