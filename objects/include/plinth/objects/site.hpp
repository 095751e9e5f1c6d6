#pragma once
// Motion sets defined by the site hazard: spectrum-compatible synthetic records, amplitude
// scaling of real records to a target spectrum, and the EN 1998-1 §3.2.3.1.2 check of a set's
// mean spectrum (no value below 90 % of the target over the period band).
//
// Synthetic records (Gasparini & Vanmarcke 1976, SIMQKE): a stationary Gaussian process by the
// spectral representation s(t) = sum_k A_k cos(2 pi f_k t + phi_k) with phases uniform on
// [0, 2 pi) from the seed, times the envelope e(t); the baseline is corrected so that the final
// velocity and displacement vanish; then the amplitudes A_k are multiplied by the ratio of the
// target to the record's 5 %-damped (or the target's damping) spectrum at control periods, and
// the loop repeats until the ratio is within `tolerance` everywhere in the band or `iterations`
// are spent. docs/motions.md ("Site hazard") has the details.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "plinth/objects/design_spectrum.hpp"
#include "plinth/objects/ground_motion.hpp"

namespace plinth {

enum class EnvelopeShape { Trapezoidal, SaragoniHart };
// The spec's envelope "shape" names.
inline constexpr std::array<EnumName<EnvelopeShape>, 2> kEnvelopeShapeNames{
    {{EnvelopeShape::Trapezoidal, "trapezoidal"}, {EnvelopeShape::SaragoniHart, "saragoni_hart"}}};
constexpr const auto& enum_names(EnvelopeShape) { return kEnvelopeShapeNames; }
inline const char* to_string(EnvelopeShape s) { return name_in(kEnvelopeShapeNames, s); }

// Trapezoidal: linear rise over rise_s, 1 for strong_s, linear decay to 0 over decay_s.
// Saragoni & Hart (1974) in Boore's (2003) form: e(t) = a (t/t_eta)^b exp(-c t/t_eta),
// b = -eps ln(eta) / (1 + eps (ln eps - 1)), c = b / eps, a = (e/eps)^b: the peak 1 at
// eps t_eta and eta at t_eta = duration_s; the record runs to 1.5 t_eta (e = 0.4 % there).
struct Envelope {
  EnvelopeShape shape = EnvelopeShape::Trapezoidal;
  double rise_s = 2.0, strong_s = 10.0, decay_s = 8.0;  // trapezoidal: EN 1998-1 asks >= 10 s strong part
  double duration_s = 20.0, epsilon = 0.2, eta = 0.05;  // Saragoni-Hart
  bool operator==(const Envelope&) const = default;
};
double envelope_value(const Envelope& envelope, double t_s);
double envelope_length(const Envelope& envelope);  // the record's length (s)

struct PeriodBand {
  double min_s = 0.05, max_s = 4.0;  // the band the set must match (EN 1998-1: 0.2 T_1 to 2 T_1)
  int points = 60;                   // log-spaced control / check periods, ends included
  bool operator==(const PeriodBand&) const = default;
};

struct CompatibleRecordsOptions {
  TargetSpectrum target;
  int count = 7;                 // EN 1998-1 §4.3.3.4.3: with 7 records the mean response may be used
  std::uint64_t seed = 1;        // record i uses seed + i
  double dt_s = 0.01;
  Envelope envelope;
  PeriodBand band;
  int iterations = 10;           // spectrum-correction passes at most (the best pass is kept)
  double tolerance = 0.05;       // stop when |Sa / target - 1| <= tolerance at every control period
  std::string name_prefix = "site";
  // Given: each record is a pair (GroundMotion::accel_h2_mps2) with this correlation rho in
  // [-1, 1] between its components. The second component takes the first's random phases
  // shifted by +-acos(rho) (signs from the same seed), so that the stationary parts correlate by
  // exactly rho (sum A_k^2 cos(delta_k) / sum A_k^2), and is then matched to the target on its
  // own: both components are spectrum-compatible, and the sample correlation stays near rho.
  std::optional<double> pair_correlation;
  bool operator==(const CompatibleRecordsOptions&) const = default;
};
// Throws std::invalid_argument naming the field for bad options.
std::vector<GroundMotion> compatible_records(const CompatibleRecordsOptions& options);

// The set's mean spectrum against the target at the band's periods.
struct SpectrumCompliance {
  std::vector<double> periods_s, mean_sa_mps2, target_sa_mps2;
  double min_ratio = 0.0, min_ratio_period_s = 0.0;  // min over the band of mean / target
  double max_ratio = 0.0, max_ratio_period_s = 0.0;
  double mean_pga_mps2 = 0.0, design_pga_mps2 = 0.0;  // EN 1998-1 also asks mean PGA >= a_g S
  bool passes_90 = false;                              // min_ratio >= 0.9
};
SpectrumCompliance spectrum_compliance(const std::vector<GroundMotion>& set, const TargetSpectrum& target,
                                       const PeriodBand& band);

// The factor f per record that minimises sum_j (ln(f Sa_j) - ln(target_j))^2 over the band's
// periods: ln f = mean_j ln(target_j / Sa_j) (closed form). Throws for a record whose spectrum
// is zero somewhere in the band.
std::vector<double> scale_factors_to_target(const std::vector<GroundMotion>& records, const TargetSpectrum& target,
                                            const PeriodBand& band);

// Final velocity (m/s) and displacement (m) of the piecewise-linear horizontal channel, from rest
// at the first sample, integrated exactly.
struct EndState {
  double velocity_mps = 0.0, displacement_m = 0.0;
};
EndState end_state(const GroundMotion& motion);

}  // namespace plinth
