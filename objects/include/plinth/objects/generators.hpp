#pragma once
// Synthetic ground motions, each sampled uniformly at dt_s (the solver interpolates
// linearly between samples, so choose dt small against the shortest period: >= 40 samples
// a period is the default rule in the JSON layer).

#include <array>
#include <cstdint>
#include <optional>

#include "plinth/objects/enum_names.hpp"
#include "plinth/objects/ground_motion.hpp"

namespace plinth {

// Shaking-table harmonic motion a(t) = -A_a sin(2 pi f (t - t0) + phase), with amplitude either
// given directly (acceleration_amplitude) or from the table's displacement amplitude D:
// A_a = (2 pi f)^2 D (the seed's table: D = 1.5 mm). An optional linear ramp of ramp_s
// at the start and end multiplies the signal (0 = none).
struct HarmonicSpec {
  double frequency_hz = 0.0;
  std::optional<double> displacement_amplitude_m;
  std::optional<double> acceleration_amplitude_mps2;
  double duration_s = 0.0;
  double phase_rad = 0.0;
  double ramp_s = 0.0;
  double start_s = 0.0;
  double dt_s = 0.0;  // 0 = choose: min(0.005, period / 64)
};
GroundMotion make_harmonic(const HarmonicSpec& spec);

enum class PulseShape { OneSine, OneCosine, HalfSine, Rectangular, Ricker };
// The spec's motion "type" of each pulse, and its generated name "pulse_<name>_<f>hz".
inline constexpr std::array<EnumName<PulseShape>, 5> kPulseShapeNames{{{PulseShape::OneSine, "one_sine"},
                                                                      {PulseShape::OneCosine, "one_cosine"},
                                                                      {PulseShape::HalfSine, "half_sine"},
                                                                      {PulseShape::Rectangular, "rectangular"},
                                                                      {PulseShape::Ricker, "ricker"}}};
constexpr const auto& enum_names(PulseShape) { return kPulseShapeNames; }
inline const char* to_string(PulseShape s) { return name_in(kPulseShapeNames, s); }

// Acceleration pulses (Zhang & Makris 2001; Housner 1963): amplitude A_p (m/s^2) and
// frequency f_p (Hz) or duration; start time t0; phase for sine-type pulses.
//   one-sine:   a = A_p sin(w_p (t - t0) + phase),       0 <= t - t0 <= T_p = 1/f_p
//   one-cosine: a = A_p cos(w_p (t - t0) + phase),       0 <= t - t0 <= T_p
//   half-sine:  a = A_p sin(w_p (t - t0)),               0 <= t - t0 <= T_p / 2
//   rectangular:a = A_p,                                 0 <= t - t0 <= duration
//   Ricker:     a = A_p (1 - 2 (pi f_p tau)^2) exp(-(pi f_p tau)^2), tau = t - t0 - t_peak,
//               t_peak = sqrt(6)/(pi f_p) (so the wavelet starts near zero)
// total_s is the record length (default: pulse end + 2 s of zero motion).
struct PulseSpec {
  PulseShape shape = PulseShape::OneSine;
  double amplitude_mps2 = 0.0;
  std::optional<double> frequency_hz;
  std::optional<double> duration_s;  // alternative to frequency: pulse length
  double phase_rad = 0.0;
  double start_s = 0.0;
  std::optional<double> total_s;
  double dt_s = 0.0;  // 0 = choose: min(0.002, pulse length / 200)
};
GroundMotion make_pulse(const PulseSpec& spec);

// Kanai-Tajimi filtered white noise: white noise of spectral intensity S0 through the
// ground filter (omega_g, zeta_g); the absolute acceleration of the filter mass is the output.
// Optionally multiplied by a Jennings-type envelope (rise t1, plateau to t2, exp decay c);
// deterministic for a given seed. Either S0 or target_pga_mps2 (rescales the result).
struct KanaiTajimiSpec {
  double omega_g_rad_s = 15.6;  // Kanai-Tajimi firm-soil values
  double zeta_g = 0.6;
  std::optional<double> s0_m2_s3;
  std::optional<double> target_pga_mps2;
  double duration_s = 20.0;
  double dt_s = 0.005;
  std::uint64_t seed = 1;
  bool enveloped = true;
  double rise_s = 2.0;      // t1
  double plateau_end_s = 10.0;  // t2
  double decay_per_s = 0.3;     // c
};
GroundMotion make_kanai_tajimi(const KanaiTajimiSpec& spec);

}  // namespace plinth
