#pragma once
// Elastic response spectra of a ground motion: the peak response of a linear single-degree-of-
// freedom oscillator u'' + 2 zeta w u' + w^2 u = -a_g(t), w = 2 pi / T, at rest at the start.
// The record is piecewise linear between samples (as the solver reads it), and the oscillator
// is integrated exactly over each linear piece (Nigam & Jennings 1969: homogeneous solution
// plus the particular solution of a linear load), so the only error is where the peak falls
// between output points: each piece is split so that output points are at most T/200 apart,
// which bounds the relative peak error by (2 pi / 200)^2 / 8 = 1.3e-4. The run continues for
// one period of free vibration after the record, where a short pulse's peak may still come.
#include <vector>

#include "plinth/objects/ground_motion.hpp"

namespace plinth {

// Peak relative displacement Sd (m) of the oscillator of period T (s) and damping ratio zeta
// (0 <= zeta < 1). Throws std::invalid_argument for T <= 0, zeta outside [0, 1) or an invalid
// motion.
double spectral_displacement(const GroundMotion& motion, double period_s, double damping = 0.05);

// Pseudo-spectral acceleration Sa = w^2 Sd (m/s^2); T = 0 gives the PGA (the rigid limit).
double spectral_acceleration(const GroundMotion& motion, double period_s, double damping = 0.05);

// Sa at each period (same rules).
std::vector<double> response_spectrum(const GroundMotion& motion, const std::vector<double>& periods_s,
                                      double damping = 0.05);

}  // namespace plinth
