#include "plinth/objects/generators.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "plinth/objects/number_text.hpp"

namespace plinth {
namespace {

constexpr double kPi = std::numbers::pi;
// More samples than this is a mistaken dt or duration, not a ground motion (8 GB of doubles).
constexpr double kMaxSamples = 1e8;

[[noreturn]] void reject(const std::string& field, double v, const std::string& accepted) {
  throw std::invalid_argument(field + " " + number_text(v, Significant{10}) + " is not accepted: " + accepted);
}

void require_positive(double v, const char* field, const char* unit) {
  if (!std::isfinite(v) || v <= 0.0) reject(field, v, std::string("give a finite value > 0 in ") + unit);
}

void require_nonnegative(double v, const char* field, const char* unit) {
  if (!std::isfinite(v) || v < 0.0) reject(field, v, std::string("give a finite value >= 0 in ") + unit);
}

// Number of equal steps of at most dt covering length (the end lands exactly on a sample).
std::size_t steps_for(double length, double dt, const char* what) {
  const double n = std::ceil(length / dt * (1.0 - 1e-12));
  if (!(n <= kMaxSamples))
    throw std::invalid_argument(std::string(what) + ": " + number_text(length, Significant{10}) + " s at dt " + number_text(dt, Significant{10}) + " s needs more than " +
                                number_text(kMaxSamples, Significant{10}) + " samples; increase dt_s or shorten the motion");
  return std::max<std::size_t>(1, static_cast<std::size_t>(n));
}

// Samples of a piecewise-linear signal, appended in increasing time.
struct Samples {
  std::vector<double> t, a;
  void add(double time, double value) {
    if (!t.empty() && !(time > t.back())) return;  // keeps times strictly increasing
    t.push_back(time);
    a.push_back(value);
  }
  // Zero motion from the last sample (or `from` when empty) to `to`, steps of at most dt.
  void add_zeros_until(double from, double to, double dt) {
    if (t.empty()) add(from, 0.0);
    const double t0 = t.back();
    if (!(to > t0)) return;
    const std::size_t n = steps_for(to - t0, dt, "zero motion");
    for (std::size_t k = 1; k <= n; ++k) add(k == n ? to : t0 + (to - t0) * static_cast<double>(k) / static_cast<double>(n), 0.0);
  }
};

GroundMotion to_motion(std::string name, Samples&& s) {
  GroundMotion m;
  m.name = std::move(name);
  m.time_s = std::move(s.t);
  m.accel_h_mps2 = std::move(s.a);
  validate(m);
  return m;
}

// Box-Muller on mt19937_64 output: std::normal_distribution is implementation-defined, and
// a seed must give the same motion with every standard library.
class NormalSource {
 public:
  explicit NormalSource(std::uint64_t seed) : rng_(seed) {}
  double next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    // 53 random bits -> [0, 1); u1 is shifted to (0, 1] so log(u1) is finite.
    const double u1 = 1.0 - static_cast<double>(rng_() >> 11) * 0x1.0p-53;
    const double u2 = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * kPi * u2);
    has_spare_ = true;
    return r * std::cos(2.0 * kPi * u2);
  }

 private:
  std::mt19937_64 rng_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// Jennings, Housner & Tsai (1968) envelope: (t/t1)^2 rise, plateau to t2, exp(-c (t - t2)).
double jennings_envelope(double t, double t1, double t2, double c) {
  if (t < t1) return (t / t1) * (t / t1);
  if (t <= t2) return 1.0;
  return std::exp(-c * (t - t2));
}

double peak_abs(const std::vector<double>& a) {
  double p = 0.0;
  for (double v : a) p = std::max(p, std::abs(v));
  return p;
}

}  // namespace

GroundMotion make_harmonic(const HarmonicSpec& spec) {
  require_positive(spec.frequency_hz, "frequency_hz", "Hz");
  require_positive(spec.duration_s, "duration_s", "s");
  require_nonnegative(spec.start_s, "start_s", "s");
  require_nonnegative(spec.dt_s, "dt_s", "s (0 = automatic)");
  require_nonnegative(spec.ramp_s, "ramp_s", "s (0 = no ramp)");
  if (!std::isfinite(spec.phase_rad)) reject("phase_rad", spec.phase_rad, "give a finite phase in rad");
  if (spec.ramp_s > 0.5 * spec.duration_s)
    reject("ramp_s", spec.ramp_s, "the start and end ramps must fit in duration_s " + number_text(spec.duration_s, Significant{10}) + " (ramp_s <= duration_s / 2)");
  if (spec.displacement_amplitude_m.has_value() == spec.acceleration_amplitude_mps2.has_value())
    throw std::invalid_argument(
        "displacement_amplitude_m / acceleration_amplitude_mps2: give exactly one of the two amplitudes");
  const double omega = 2.0 * kPi * spec.frequency_hz;
  double amp = 0.0;
  if (spec.displacement_amplitude_m) {
    require_nonnegative(*spec.displacement_amplitude_m, "displacement_amplitude_m", "m");
    amp = omega * omega * *spec.displacement_amplitude_m;  // a = d'' of D sin(w t)
  } else {
    require_nonnegative(*spec.acceleration_amplitude_mps2, "acceleration_amplitude_mps2", "m/s^2");
    amp = *spec.acceleration_amplitude_mps2;
  }
  if (!std::isfinite(amp)) reject("displacement_amplitude_m", *spec.displacement_amplitude_m, "the acceleration amplitude overflows");
  const double period = 1.0 / spec.frequency_hz;
  const double dt = spec.dt_s > 0.0 ? spec.dt_s : std::min(0.005, period / 64.0);
  const double t0 = spec.start_s;

  Samples s;
  if (t0 > 0.0) s.add_zeros_until(0.0, t0, dt);
  const std::size_t n = steps_for(spec.duration_s, dt, "harmonic motion");
  for (std::size_t k = 0; k <= n; ++k) {
    const double tau = k == n ? spec.duration_s : spec.duration_s * static_cast<double>(k) / static_cast<double>(n);
    double ramp = 1.0;
    if (spec.ramp_s > 0.0) ramp = std::min({1.0, tau / spec.ramp_s, (spec.duration_s - tau) / spec.ramp_s});
    const double a = -amp * ramp * std::sin(omega * tau + spec.phase_rad);
    if (k == 0 && t0 > 0.0) {
      // The lead-in ends with a zero sample at t0; a jump there (phase != 0 and no ramp) is
      // drawn over a 1e-6-step segment, so its area error is negligible.
      if (a != 0.0) s.add(t0 + 1e-6 * spec.duration_s / static_cast<double>(n), a);
      continue;
    }
    s.add(t0 + tau, a);
  }
  return to_motion("harmonic_" + number_text(spec.frequency_hz, Significant{6}) + "hz", std::move(s));
}

GroundMotion make_pulse(const PulseSpec& spec) {
  require_nonnegative(spec.start_s, "start_s", "s");
  require_nonnegative(spec.dt_s, "dt_s", "s (0 = automatic)");
  if (!std::isfinite(spec.amplitude_mps2)) reject("amplitude_mps2", spec.amplitude_mps2, "give a finite amplitude in m/s^2");
  if (!std::isfinite(spec.phase_rad)) reject("phase_rad", spec.phase_rad, "give a finite phase in rad");
  if (spec.frequency_hz.has_value() == spec.duration_s.has_value())
    throw std::invalid_argument("frequency_hz / duration_s: give exactly one of the pulse frequency and the pulse length");
  if (spec.frequency_hz) require_positive(*spec.frequency_hz, "frequency_hz", "Hz");
  if (spec.duration_s) require_positive(*spec.duration_s, "duration_s", "s");

  // Pulse length L per unit period 1/f_p; rectangular pulses of a given frequency last 1/f_p.
  const double ricker_span = 2.0 * std::sqrt(6.0) / kPi;  // 2 t_peak f_p
  double length_per_period = 1.0;
  if (spec.shape == PulseShape::HalfSine) length_per_period = 0.5;
  if (spec.shape == PulseShape::Ricker) length_per_period = ricker_span;
  const double length = spec.duration_s ? *spec.duration_s : length_per_period / *spec.frequency_hz;
  const double fp = spec.duration_s ? length_per_period / *spec.duration_s : *spec.frequency_hz;
  const double wp = 2.0 * kPi * fp;
  const double A = spec.amplitude_mps2;
  const double t0 = spec.start_s, t_end = spec.start_s + length;
  const double total = spec.total_s ? *spec.total_s : t_end + 2.0;
  if (spec.total_s) {
    require_positive(*spec.total_s, "total_s", "s");
    if (*spec.total_s < t_end) reject("total_s", *spec.total_s, "the record must hold the whole pulse: give total_s >= " + number_text(t_end, Significant{10}));
  }
  const double dt = spec.dt_s > 0.0 ? spec.dt_s : std::min(0.002, length / 200.0);

  const auto shape = [&](double tau) {  // tau = t - t0 in [0, L]
    switch (spec.shape) {
      case PulseShape::OneSine: return A * std::sin(wp * tau + spec.phase_rad);
      case PulseShape::OneCosine: return A * std::cos(wp * tau + spec.phase_rad);
      case PulseShape::HalfSine: return A * std::sin(wp * tau);
      case PulseShape::Rectangular: return A;
      case PulseShape::Ricker: {
        const double x = kPi * fp * (tau - 0.5 * length);
        return A * (1.0 - 2.0 * x * x) * std::exp(-x * x);
      }
    }
    return 0.0;
  };

  // A multiple of 4 steps puts samples on the quarter points (sine peaks, Ricker centre).
  std::size_t n = steps_for(length, dt, "pulse");
  n = (n + 3) / 4 * 4;
  const double h = length / static_cast<double>(n);
  // A jump (one-cosine, rectangular, Ricker tails, phased sines) is drawn as a ramp of width
  // delta centred on the jump time: the area, hence the velocity and (by symmetry of the two
  // ramps) the displacement after the pulse, equal those of the exact step to rounding.
  const double delta = 1e-3 * h;
  const double jump_tol = 1e-12 * std::abs(A);
  const double a_start = shape(0.0), a_end = shape(length);
  const bool jump_start = std::abs(a_start) > jump_tol && t0 > 0.0;  // at t = 0 the record edge is the step
  const bool jump_end = std::abs(a_end) > jump_tol && total >= t_end + delta;

  Samples s;
  if (t0 > 0.0) s.add_zeros_until(0.0, jump_start ? t0 - 0.5 * delta : t0, dt);
  if (jump_start) s.add(t0 + 0.5 * delta, a_start);
  else s.add(t0, a_start);
  for (std::size_t k = 1; k < n; ++k) s.add(t0 + h * static_cast<double>(k), shape(h * static_cast<double>(k)));
  if (jump_end) {
    s.add(t_end - 0.5 * delta, a_end);
    s.add(t_end + 0.5 * delta, 0.0);
  } else {
    s.add(t_end, a_end);
  }
  if (total > s.t.back()) s.add_zeros_until(0.0, total, dt);

  return to_motion(std::string("pulse_") + to_string(spec.shape) + "_" + number_text(fp, Significant{6}) + "hz", std::move(s));
}

GroundMotion make_kanai_tajimi(const KanaiTajimiSpec& spec) {
  require_positive(spec.omega_g_rad_s, "omega_g_rad_s", "rad/s");
  require_positive(spec.zeta_g, "zeta_g", "(dimensionless)");
  require_positive(spec.duration_s, "duration_s", "s");
  require_positive(spec.dt_s, "dt_s", "s");
  if (spec.s0_m2_s3.has_value() == spec.target_pga_mps2.has_value())
    throw std::invalid_argument("s0_m2_s3 / target_pga_mps2: give exactly one (the noise intensity, or the PGA to scale to)");
  if (spec.s0_m2_s3) require_positive(*spec.s0_m2_s3, "s0_m2_s3", "m^2/s^3");
  if (spec.target_pga_mps2) require_positive(*spec.target_pga_mps2, "target_pga_mps2", "m/s^2");
  if (spec.enveloped) {
    require_nonnegative(spec.rise_s, "rise_s", "s");
    require_nonnegative(spec.decay_per_s, "decay_per_s", "1/s");
    if (!std::isfinite(spec.plateau_end_s) || spec.plateau_end_s < spec.rise_s)
      reject("plateau_end_s", spec.plateau_end_s, "give a finite time >= rise_s " + number_text(spec.rise_s, Significant{10}));
  }
  const double w = spec.omega_g_rad_s, z = spec.zeta_g;
  const std::size_t n = steps_for(spec.duration_s, spec.dt_s, "Kanai-Tajimi motion");
  const double h = spec.duration_s / static_cast<double>(n);

  // Filter x'' + 2 z w x' + w^2 x = -u(t) with u white noise held constant over each step
  // (variance 2 pi S0 / h for two-sided spectral density S0). For constant u the step is
  // exact: (x, v) relaxes to the static point (-u / w^2, 0) through Phi = exp(M h),
  // M = [[0, 1], [-w^2, -2 z w]], written for any damping with s^2 = w^2 (z^2 - 1):
  //   Phi = e^{-z w h} [c I + S (M + z w I)], c = cosh(s h) or cos, S = sinh(s h)/s or sin/s.
  const double s2 = w * w * (z * z - 1.0);
  double c = 1.0, S = h;
  if (s2 > 0.0) {
    const double sr = std::sqrt(s2);
    c = std::cosh(sr * h);
    S = std::sinh(sr * h) / sr;
  } else if (s2 < 0.0) {
    const double wd = std::sqrt(-s2);
    c = std::cos(wd * h);
    S = std::sin(wd * h) / wd;
  }
  const double decay = std::exp(-z * w * h);
  const double p11 = decay * (c + S * z * w), p12 = decay * S;
  const double p21 = decay * (-S * w * w), p22 = decay * (c + S * (z * w - 2.0 * z * w));

  const double s0 = spec.s0_m2_s3 ? *spec.s0_m2_s3 : 1.0;  // target_pga rescales at the end
  const double sigma_u = std::sqrt(2.0 * kPi * s0 / h);
  NormalSource normal(spec.seed);
  double x = 0.0, v = 0.0;
  // Burn-in of 10 filter time constants so the output starts stationary, not from rest.
  const auto burn = static_cast<std::size_t>(std::ceil(10.0 / (z * w) / h));
  const auto step = [&] {
    const double xs = -sigma_u * normal.next() / (w * w);
    const double dx = x - xs;
    x = xs + p11 * dx + p12 * v;
    v = p21 * dx + p22 * v;
  };
  for (std::size_t k = 0; k < std::min<std::size_t>(burn, static_cast<std::size_t>(kMaxSamples)); ++k) step();

  Samples s;
  s.t.reserve(n + 1);
  s.a.reserve(n + 1);
  for (std::size_t k = 0; k <= n; ++k) {
    const double t = k == n ? spec.duration_s : h * static_cast<double>(k);
    // Absolute acceleration of the filter mass: x'' + u = -(2 z w x' + w^2 x).
    double a = -(2.0 * z * w * v + w * w * x);
    if (spec.enveloped) a *= jennings_envelope(t, spec.rise_s, spec.plateau_end_s, spec.decay_per_s);
    s.add(t, a);
    step();
  }
  if (spec.target_pga_mps2) {
    const double peak = peak_abs(s.a);
    if (!(peak > 0.0)) throw std::invalid_argument("target_pga_mps2: the generated motion is identically zero, cannot scale it");
    for (double& a : s.a) a *= *spec.target_pga_mps2 / peak;
  }
  return to_motion("kanai_tajimi_seed" + std::to_string(spec.seed), std::move(s));
}

}  // namespace plinth
