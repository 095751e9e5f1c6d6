#include "plinth/objects/default_set.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "plinth/objects/generators.hpp"
#include "plinth/objects/number_text.hpp"

namespace plinth {
namespace {

// Rescales so that the peak |a_h| (at a sample, for piecewise-linear motion) is exactly pga.
GroundMotion scaled_to_pga(GroundMotion m, double pga_mps2, std::string name) {
  double peak = 0.0;
  for (double a : m.accel_h_mps2) peak = std::max(peak, std::abs(a));
  m = scaled(std::move(m), pga_mps2 / peak);
  m.name = std::move(name);
  return m;
}

GroundMotion kanai_tajimi(double omega, double zeta, std::uint64_t seed, double duration, double rise,
                          double plateau_end, double decay) {
  KanaiTajimiSpec kt;
  kt.omega_g_rad_s = omega;
  kt.zeta_g = zeta;
  kt.s0_m2_s3 = 1.0;  // any: the set rescales to the PGA
  kt.duration_s = duration;
  kt.dt_s = 0.005;
  kt.seed = seed;
  kt.enveloped = true;
  kt.rise_s = rise;
  kt.plateau_end_s = plateau_end;
  kt.decay_per_s = decay;
  return make_kanai_tajimi(kt);
}

}  // namespace

std::vector<GroundMotion> default_seismic_set(double pga_g, double gravity_mps2) {
  if (!std::isfinite(pga_g) || pga_g <= 0.0 || pga_g > 10.0) {
    throw std::invalid_argument("pga_g " + number_text(pga_g, Significant{6}) +
                                " is not accepted: give a peak ground acceleration in (0, 10] g");
  }
  const double pga = pga_g * gravity_mps2;
  std::vector<GroundMotion> set;
  set.reserve(8);
  // Firm soil (Kanai 1957 / Tajimi 1960 values, omega_g = 15.6 rad/s, zeta_g = 0.6), 20 s.
  set.push_back(scaled_to_pga(kanai_tajimi(15.6, 0.6, 1, 20.0, 2.0, 10.0, 0.3), pga, "kt_firm_seed1"));
  set.push_back(scaled_to_pga(kanai_tajimi(15.6, 0.6, 2, 20.0, 2.0, 10.0, 0.3), pga, "kt_firm_seed2"));
  // Soft soil (omega_g = 5 rad/s, zeta_g = 0.2, Der Kiureghian & Neuenhofer 1992), longer, 30 s.
  set.push_back(scaled_to_pga(kanai_tajimi(5.0, 0.2, 3, 30.0, 3.0, 15.0, 0.2), pga, "kt_soft_seed3"));
  set.push_back(scaled_to_pga(kanai_tajimi(5.0, 0.2, 4, 30.0, 3.0, 15.0, 0.2), pga, "kt_soft_seed4"));
  // Near-fault pulses: a 1 s one-sine (Zhang & Makris 2001) and a 1.5 Hz Ricker wavelet.
  const auto pulse = [pga](PulseShape shape, double frequency_hz) {
    PulseSpec spec;
    spec.shape = shape;
    spec.amplitude_mps2 = pga;
    spec.frequency_hz = frequency_hz;
    spec.start_s = 1.0;
    return make_pulse(spec);
  };
  set.push_back(scaled_to_pga(pulse(PulseShape::OneSine, 1.0), pga, "pulse_one_sine_1hz"));
  set.push_back(scaled_to_pga(pulse(PulseShape::Ricker, 1.5), pga, "pulse_ricker_1p5hz"));
  // Shaking-table harmonics as in the seed's experiments, 10 s with 1 s ramps.
  for (double f : {2.0, 5.0}) {
    HarmonicSpec hs;
    hs.frequency_hz = f;
    hs.acceleration_amplitude_mps2 = pga;
    hs.duration_s = 10.0;
    hs.ramp_s = 1.0;
    set.push_back(scaled_to_pga(make_harmonic(hs), pga, "harmonic_" + number_text(f, Significant{6}) + "hz"));
  }
  return set;
}

}  // namespace plinth
