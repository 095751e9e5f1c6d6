#pragma once
// Elastic response of a linear single-degree-of-freedom oscillator
//   u'' + 2 zeta w u' + w^2 u = -a_g(t),   w = 2 pi / T,   at rest at the start,
// and the response spectra built on it. The ground acceleration is piecewise linear between
// samples (as the solver reads it), and the oscillator is integrated exactly over each linear
// piece by the Nigam & Jennings (1969) recurrence (homogeneous solution plus the particular
// solution of a linear load), so states at the samples carry rounding error only.
//
// Peaks are exact too: every piece is split so that steps are at most T/10 long (a relative
// velocity that changes sign twice inside such a step has an extremum of u that differs from
// the step's end values by a second-order amount), and where the relative velocity changes
// sign inside a step its root is found by safeguarded Newton on the closed form, so the peak
// |u| is the exact maximum of the piecewise-linear response to ~1e-12 relative. The run
// continues for one period of free vibration after the record, where a short pulse's peak may
// still come (the ground is zero after the record).
#include <vector>

#include "plinth/objects/ground_motion.hpp"

namespace plinth {

// Relative displacement u (m), velocity u' (m/s) and absolute acceleration u'' + a_g (m/s^2)
// of the oscillator at each sample time of (time_s, accel_mps2), from rest at time_s[0] with
// zero input before it. Throws std::invalid_argument for T <= 0, zeta outside [0, 1), fewer than
// 2 samples, lengths that differ or times that do not increase.
struct OscillatorResponse {
  std::vector<double> displacement_m;
  std::vector<double> velocity_mps;
  std::vector<double> absolute_accel_mps2;
};
OscillatorResponse oscillator_response(const std::vector<double>& time_s, const std::vector<double>& accel_mps2,
                                       double period_s, double damping);

// Peak relative displacement Sd (m) of the oscillator of period T (s) and damping ratio zeta
// (0 <= zeta < 1) under the horizontal channel. Throws std::invalid_argument for T <= 0, zeta
// outside [0, 1) or an invalid motion.
double spectral_displacement(const GroundMotion& motion, double period_s, double damping = 0.05);

// Pseudo-spectral acceleration Sa = w^2 Sd (m/s^2); T = 0 gives the PGA (the rigid limit).
double spectral_acceleration(const GroundMotion& motion, double period_s, double damping = 0.05);

// Sa at each period (same rules).
std::vector<double> response_spectrum(const GroundMotion& motion, const std::vector<double>& periods_s,
                                      double damping = 0.05);

// n periods spaced evenly in log T from t_min to t_max inclusive (n >= 2, 0 < t_min < t_max).
std::vector<double> log_spaced_periods(double t_min_s, double t_max_s, int n);

}  // namespace plinth
