#pragma once
// Random scenes for the property tests: blocks and off-centre bodies, surfaces with
// mu_k <= mu_s and e in [0, 1], motions from the generators (harmonic, pulses, Kanai-Tajimi)
// with random scaling and sometimes a vertical channel. Reproducible from a seed with every
// standard library: only std::mt19937_64 (fully specified) and hand-made draws are used.
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>

#include "plinth/objects/body.hpp"
#include "plinth/objects/generators.hpp"
#include "plinth/objects/ground_motion.hpp"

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

namespace detail_scenes {

inline std::string fmt(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

// A motion from one of the generators; `what` receives its parameters.
inline GroundMotion random_generated(Dice& d, double max_duration_s, double pga_max_g, std::ostringstream& what) {
  const int kind = d.pick(3);
  if (kind == 0) {
    HarmonicSpec h;
    h.frequency_hz = d.uniform(0.5, 8.0);
    h.acceleration_amplitude_mps2 = d.uniform(0.0, pga_max_g) * kStandardGravity;
    h.duration_s = d.uniform(1.0, max_duration_s);
    h.phase_rad = d.chance(0.5) ? 0.0 : d.uniform(0.0, 6.283);
    h.ramp_s = d.chance(0.5) ? 0.0 : 0.2;
    what << "harmonic{f=" << fmt(h.frequency_hz) << " A=" << fmt(*h.acceleration_amplitude_mps2)
         << " dur=" << fmt(h.duration_s) << " phase=" << fmt(h.phase_rad) << " ramp=" << h.ramp_s << "}";
    return make_harmonic(h);
  }
  if (kind == 1) {
    PulseSpec p;
    p.shape = static_cast<PulseShape>(d.pick(5));
    p.amplitude_mps2 = d.uniform(-pga_max_g, pga_max_g) * kStandardGravity;
    p.frequency_hz = d.uniform(0.3, 5.0);
    p.phase_rad = d.chance(0.7) ? 0.0 : d.uniform(0.0, 6.283);
    what << "pulse{shape=" << static_cast<int>(p.shape) << " A=" << fmt(p.amplitude_mps2)
         << " f=" << fmt(*p.frequency_hz) << " phase=" << fmt(p.phase_rad) << "}";
    return make_pulse(p);
  }
  KanaiTajimiSpec k;
  k.omega_g_rad_s = d.uniform(8.0, 25.0);
  k.zeta_g = d.uniform(0.3, 0.8);
  k.target_pga_mps2 = d.uniform(0.05, pga_max_g) * kStandardGravity;
  k.duration_s = d.uniform(2.0, max_duration_s + 2.0);
  k.dt_s = d.chance(0.5) ? 0.005 : 0.01;
  k.seed = d.bits() % 100000;
  k.rise_s = 0.2 * k.duration_s;
  k.plateau_end_s = 0.5 * k.duration_s;
  k.decay_per_s = 1.0;
  what << "kanai_tajimi{wg=" << fmt(k.omega_g_rad_s) << " zg=" << fmt(k.zeta_g) << " pga=" << fmt(*k.target_pga_mps2)
       << " dur=" << fmt(k.duration_s) << " dt=" << k.dt_s << " seed=" << k.seed << " rise=0.2dur plateau=0.5dur decay=1}";
  return make_kanai_tajimi(k);
}

}  // namespace detail_scenes

inline Scene random_scene(Dice& d, const SceneRanges& ranges = {}) {
  using detail_scenes::fmt;
  Scene s;
  std::ostringstream what;
  what.precision(17);

  // Geometry: R from 5 cm to 3 m, alpha from slender to squat.
  const double R = d.log_uniform(0.05, 3.0);
  const double alpha = d.uniform(0.05, 1.3);
  const double mass = d.log_uniform(0.5, 5000.0);
  const double b = R * std::sin(alpha), h = R * std::cos(alpha);
  if (ranges.blocks_only || d.chance(0.6)) {
    s.body = make_body({2 * b, 2 * h, mass});
    s.symmetric = true;
    what << "block{width=" << fmt(2 * b) << " height=" << fmt(2 * h) << " mass=" << fmt(mass) << "}";
  } else {
    // Off-centre CG, any inertia between a thin shell and a point-like core.
    s.body.half_width_right_m = b;
    s.body.half_width_left_m = b * d.uniform(0.4, 2.5);
    s.body.cg_height_m = h;
    s.body.mass_kg = mass;
    const double rg = d.uniform(0.2, 0.7) * R;
    s.body.inertia_cg_kgm2 = mass * rg * rg;
    s.body.top_height_m = h * d.uniform(1.2, 2.5);
    what << "body{b_l=" << fmt(s.body.half_width_left_m) << " b_r=" << fmt(b) << " h=" << fmt(h) << " m=" << fmt(mass)
         << " I_G=" << fmt(s.body.inertia_cg_kgm2) << " top=" << fmt(s.body.top_height_m) << "}";
  }

  // Surface: mu_s in [0, 1.5], mu_k = mu_s, a fraction of it or the default 0.88 ratio;
  // e Housner's, 0, 1 or in between.
  s.surface.mu_s = d.chance(0.08) ? 0.0 : d.uniform(0.02, 1.5);
  const int k_rule = d.pick(3);
  if (k_rule == 0) s.surface.mu_k = s.surface.mu_s;
  if (k_rule == 1) s.surface.mu_k = s.surface.mu_s * d.uniform(0.5, 1.0);
  const int e_rule = d.pick(5);
  if (e_rule == 1) s.surface.restitution = 0.0;
  if (e_rule == 2) s.surface.restitution = 1.0;
  if (e_rule >= 3) s.surface.restitution = d.unit();
  what << " surface{mu_s=" << fmt(s.surface.mu_s) << " mu_k="
       << (s.surface.mu_k ? fmt(*s.surface.mu_k) : std::string("default")) << " e="
       << (s.surface.restitution ? fmt(*s.surface.restitution) : std::string("housner")) << "}";

  // Motion: a generator, scaled by a random factor of either sign.
  what << " motion{";
  GroundMotion m = detail_scenes::random_generated(d, ranges.max_duration_s, 1.5, what);
  const double factor = (d.chance(0.5) ? -1.0 : 1.0) * d.uniform(0.25, 2.0);
  m = scaled(std::move(m), factor);
  what << " scale=" << fmt(factor);
  // A quarter of the scenes also shake vertically, a few of them beyond 1 g (flight).
  if (d.chance(0.25)) {
    const double pga_v_g = d.chance(0.2) ? d.uniform(0.9, 1.4) : d.uniform(0.0, 0.7);
    what << " vertical{pga_max=" << fmt(pga_v_g) << "g ";
    const GroundMotion v = detail_scenes::random_generated(d, ranges.max_duration_s, pga_v_g, what);
    what << "}";
    m.accel_v_mps2.resize(m.size());
    for (std::size_t i = 0; i < m.size(); ++i) m.accel_v_mps2[i] = accel_h_at(v, m.time_s[i]);
  }
  what << "}";
  s.motion = std::move(m);
  s.description = what.str();
  return s;
}

}  // namespace plinth::testing
