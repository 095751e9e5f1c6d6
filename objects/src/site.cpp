#include "plinth/objects/site.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include "plinth/objects/motion_pair.hpp"
#include "plinth/objects/spectra.hpp"

namespace plinth {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

// In-place iterative radix-2 FFT with the e^{+i} sign (synthesis); size a power of two.
void inverse_fft(std::vector<std::complex<double>>& x) {
  const std::size_t n = x.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(x[i], x[j]);
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const double ang = kTwoPi / static_cast<double>(len);
    for (std::size_t i = 0; i < n; i += len) {
      for (std::size_t k = 0; k < len / 2; ++k) {
        // The twiddle from the angle directly (not a running product): no accumulated rounding.
        const std::complex<double> w = std::polar(1.0, ang * static_cast<double>(k));
        const auto u = x[i + k], v = x[i + k + len / 2] * w;
        x[i + k] = u + v;
        x[i + k + len / 2] = u - v;
      }
    }
  }
}

// The target where it is defined: a table is held at its end values outside its range (used
// only to shape the content outside the band, never in a check).
double target_clamped(const TargetSpectrum& target, double T) {
  if (target.code == DesignCode::Table) {
    T = std::clamp(T, target.table.points.front().first, target.table.points.back().first);
  }
  return target_sa(target, T);
}

// Linear interpolation of ratio (at log-spaced periods) in log T, held at the ends.
double ratio_at(const std::vector<double>& log_periods, const std::vector<double>& ratio, double T) {
  const double x = std::log(T);
  if (x <= log_periods.front()) return ratio.front();
  if (x >= log_periods.back()) return ratio.back();
  const auto hi = static_cast<std::size_t>(std::upper_bound(log_periods.begin(), log_periods.end(), x) - log_periods.begin());
  const double w = (x - log_periods[hi - 1]) / (log_periods[hi] - log_periods[hi - 1]);
  return ratio[hi - 1] + w * (ratio[hi] - ratio[hi - 1]);
}

EndState end_state_of(const std::vector<double>& t, const std::vector<double>& a) {
  EndState s;
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    const double h = t[k + 1] - t[k];
    s.displacement_m += h * s.velocity_mps + h * h * (2.0 * a[k] + a[k + 1]) / 6.0;
    s.velocity_mps += h * (a[k] + a[k + 1]) / 2.0;
  }
  return s;
}

// Adds alpha e(t) + beta e(t) t / L so that the final velocity and displacement are zero. The
// correction has the envelope's shape, so it starts and ends with the record and is small where
// the record is; both end values are linear in (alpha, beta): a 2 x 2 solve.
void correct_baseline(const std::vector<double>& t, const std::vector<double>& env, std::vector<double>& a) {
  const double L = t.back() - t.front();
  std::vector<double> g1 = env, g2 = env;
  for (std::size_t k = 0; k < t.size(); ++k) g2[k] *= (t[k] - t.front()) / L;
  const EndState x = end_state_of(t, a), s1 = end_state_of(t, g1), s2 = end_state_of(t, g2);
  const double det = s1.velocity_mps * s2.displacement_m - s2.velocity_mps * s1.displacement_m;
  if (det == 0.0) return;
  const double alpha = (-x.velocity_mps * s2.displacement_m + s2.velocity_mps * x.displacement_m) / det;
  const double beta = (-s1.velocity_mps * x.displacement_m + s1.displacement_m * x.velocity_mps) / det;
  for (std::size_t k = 0; k < a.size(); ++k) a[k] += alpha * g1[k] + beta * g2[k];
}

void validate_band(const PeriodBand& b) {
  require(std::isfinite(b.min_s) && std::isfinite(b.max_s) && b.min_s > 0.0 && b.max_s > b.min_s,
          "band: needs 0 < min < max (s)");
  require(b.points >= 2 && b.points <= 1000, "band: points must be in [2, 1000]");
}

double max_abs(const std::vector<double>& a) {
  double p = 0.0;
  for (double x : a) p = std::max(p, std::abs(x));
  return p;
}

// Pearson correlation of two equally long sample vectors.
double sample_correlation(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    syy += y[i] * y[i];
    sxy += x[i] * y[i];
  }
  const double den = std::sqrt((sxx - sx * sx / n) * (syy - sy * sy / n));
  return den > 0 ? (sxy - sx * sy / n) / den : 0.0;
}

}  // namespace

double envelope_value(const Envelope& e, double t) {
  if (t <= 0.0) return 0.0;
  if (e.shape == EnvelopeShape::Trapezoidal) {
    if (t < e.rise_s) return t / e.rise_s;
    if (t <= e.rise_s + e.strong_s) return 1.0;
    const double end = e.rise_s + e.strong_s + e.decay_s;
    return t >= end ? 0.0 : (end - t) / e.decay_s;
  }
  const double b = -e.epsilon * std::log(e.eta) / (1.0 + e.epsilon * (std::log(e.epsilon) - 1.0));
  const double c = b / e.epsilon, a = std::pow(std::numbers::e / e.epsilon, b);
  const double x = t / e.duration_s;
  return a * std::pow(x, b) * std::exp(-c * x);
}

double envelope_length(const Envelope& e) {
  return e.shape == EnvelopeShape::Trapezoidal ? e.rise_s + e.strong_s + e.decay_s : 1.5 * e.duration_s;
}

EndState end_state(const GroundMotion& m) {
  validate(m);
  return end_state_of(m.time_s, m.accel_h_mps2);
}

std::vector<GroundMotion> compatible_records(const CompatibleRecordsOptions& o) {
  validate(o.target);
  validate_band(o.band);
  require(o.count >= 1 && o.count <= 100, "records: must be in [1, 100]");
  require(std::isfinite(o.dt_s) && o.dt_s > 0.0 && o.dt_s <= 0.02, "dt: must be in (0, 0.02] s");
  require(o.band.min_s >= 4.0 * o.dt_s, "band: the shortest period must be at least 4 dt (the record's resolution)");
  require(o.iterations >= 0 && o.iterations <= 1000, "iterations: must be in [0, 1000]");
  require(o.tolerance > 0.0 && o.tolerance < 1.0, "tolerance: must be in (0, 1)");
  const Envelope& e = o.envelope;
  if (e.shape == EnvelopeShape::Trapezoidal) {
    require(e.rise_s >= 0.0 && e.strong_s > 0.0 && e.decay_s >= 0.0 && std::isfinite(envelope_length(e)),
            "envelope: rise and decay must be >= 0 and strong > 0 (s)");
  } else {
    require(e.duration_s > 0.0 && std::isfinite(e.duration_s), "envelope: duration must be positive (s)");
    require(e.epsilon > 0.0 && e.epsilon < 1.0 && e.eta > 0.0 && e.eta < 1.0, "envelope: epsilon and eta must be in (0, 1)");
  }
  const double length = envelope_length(e);
  require(length >= o.band.max_s, "envelope: the record must be at least as long as the longest band period");
  if (o.target.code == DesignCode::Table) {
    require(o.band.min_s >= o.target.table.points.front().first && o.band.max_s <= o.target.table.points.back().first,
            "band: must lie inside the spectrum table's periods");
  }

  const auto n = static_cast<std::size_t>(std::llround(length / o.dt_s)) + 1;
  require(n <= 1u << 24, "the record would have more than 2^24 samples; increase dt or shorten the envelope");
  // A typo such as dt 1e-4 or 1000 records must give an error, not hours of work: the cost is
  // about 1e-7 s per sample, control period and pass (the hazard default is ~1e7 of them).
  const double work = static_cast<double>(o.count) * static_cast<double>(n) * (o.iterations + 1.0) * o.band.points;
  require(work <= 1e9, "records x samples x (iterations + 1) x band points = " + std::to_string(work) +
                           " exceeds 1e9 (minutes of work); use fewer records, passes or band points, or a larger dt");
  std::size_t nfft = 1;
  while (nfft < n) nfft <<= 1;
  std::vector<double> t(n), env(n);
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = static_cast<double>(i) * o.dt_s;
    env[i] = envelope_value(e, t[i]);
  }
  const double damping = target_damping(o.target);
  const std::vector<double> control = log_spaced_periods(o.band.min_s, o.band.max_s, o.band.points);
  std::vector<double> log_control(control.size()), target(control.size());
  for (std::size_t j = 0; j < control.size(); ++j) {
    log_control[j] = std::log(control[j]);
    target[j] = target_sa(o.target, control[j]);
  }
  const double df = 1.0 / (static_cast<double>(nfft) * o.dt_s);
  // Below 1/(1.5 T_max) no content: it only feeds baseline drift, not the band's spectrum.
  const double f_low = 1.0 / (1.5 * o.band.max_s);

  // One component: the spectral representation with these phases, its amplitudes corrected
  // until its spectrum matches the target (the best pass is kept).
  auto matched = [&](const std::vector<double>& phase, std::vector<double> amp, const std::string& name) {
    GroundMotion best;
    double best_error = std::numeric_limits<double>::infinity();
    std::vector<std::complex<double>> buf(nfft);
    for (int it = 0; it <= o.iterations; ++it) {
      std::fill(buf.begin(), buf.end(), std::complex<double>(0.0, 0.0));
      for (std::size_t k = 1; k < nfft / 2; ++k) buf[k] = std::polar(amp[k], phase[k]);
      inverse_fft(buf);
      GroundMotion m;
      m.name = name;
      m.time_s = t;
      m.accel_h_mps2.resize(n);
      for (std::size_t i = 0; i < n; ++i) m.accel_h_mps2[i] = env[i] * buf[i].real();
      correct_baseline(t, env, m.accel_h_mps2);
      std::vector<double> ratio(control.size());
      double error = 0.0;
      for (std::size_t j = 0; j < control.size(); ++j) {
        ratio[j] = target[j] / spectral_acceleration(m, control[j], damping);
        error = std::max(error, std::abs(1.0 / ratio[j] - 1.0));
      }
      if (error < best_error) {
        best_error = error;
        best = m;
      }
      if (error <= o.tolerance) break;
      for (std::size_t k = 1; k < nfft / 2; ++k) amp[k] *= ratio_at(log_control, ratio, 1.0 / (static_cast<double>(k) * df));
    }
    require(max_abs(best.accel_h_mps2) > 0.0, "the synthetic record came out zero");
    return best;
  };
  if (o.pair_correlation) {
    require(std::abs(*o.pair_correlation) <= 1.0, "pairs.correlation: must be in [-1, 1]");
  }

  std::vector<GroundMotion> out;
  for (int r = 0; r < o.count; ++r) {
    std::mt19937_64 rng(o.seed + static_cast<std::uint64_t>(r));
    std::vector<double> amp(nfft / 2), phase(nfft / 2);
    for (std::size_t k = 1; k < nfft / 2; ++k) {
      // 53 random bits -> [0, 1): portable, unlike std::uniform_real_distribution.
      phase[k] = kTwoPi * static_cast<double>(rng() >> 11) * 0x1.0p-53;
      const double f = static_cast<double>(k) * df;
      // A_k ~ Sa / sqrt(f): the power spectral density that gives a spectrum Sa is roughly
      // G ~ zeta Sa^2 / omega (Vanmarcke 1976); the loop below corrects the rest.
      amp[k] = f < f_low ? 0.0 : target_clamped(o.target, 1.0 / f) / std::sqrt(f);
    }
    const std::string name = o.name_prefix + "_" + std::to_string(r + 1);
    GroundMotion first = matched(phase, amp, name);
    if (o.pair_correlation) {
      // Drawn after the first component's phases: the first components are those of the set
      // without pairs, draw for draw.
      const double rho = *o.pair_correlation;
      std::vector<char> sign(nfft / 2);
      for (std::size_t k = 1; k < nfft / 2; ++k) sign[k] = static_cast<char>(rng() >> 63);
      auto second = [&](double cos_delta) {
        const double delta = std::acos(std::clamp(cos_delta, -1.0, 1.0));
        std::vector<double> phase2(phase.size());
        for (std::size_t k = 1; k < nfft / 2; ++k) phase2[k] = phase[k] + (sign[k] ? delta : -delta);
        return matched(phase2, amp, name + "_y");
      };
      GroundMotion y = second(rho);
      // The envelope and the two components' own amplitude corrections shrink the sample
      // correlation towards 0 (by ~8 % on the hazard default): one more pass with the phase
      // offset scaled by rho / measured brings it back to within ~1 %.
      const double measured = sample_correlation(first.accel_h_mps2, y.accel_h_mps2);
      if (std::abs(rho) < 1.0 && std::abs(measured) > 1e-3 && std::signbit(measured) == std::signbit(rho)) {
        y = second(rho * rho / measured);
      }
      first = make_motion_pair(std::move(first), y);
      first.name = name;
    }
    out.push_back(std::move(first));
  }
  return out;
}

SpectrumCompliance spectrum_compliance(const std::vector<GroundMotion>& set, const TargetSpectrum& target,
                                       const PeriodBand& band) {
  validate(target);
  validate_band(band);
  require(!set.empty(), "a compliance check needs at least one motion");
  SpectrumCompliance c;
  const double damping = target_damping(target);
  c.periods_s = log_spaced_periods(band.min_s, band.max_s, band.points);
  c.target_sa_mps2 = target_sa(target, c.periods_s);
  c.mean_sa_mps2.assign(c.periods_s.size(), 0.0);
  for (const auto& m : set) {
    const auto sa = response_spectrum(m, c.periods_s, damping);
    for (std::size_t j = 0; j < sa.size(); ++j) c.mean_sa_mps2[j] += sa[j] / static_cast<double>(set.size());
    c.mean_pga_mps2 += max_abs(m.accel_h_mps2) / static_cast<double>(set.size());
  }
  c.min_ratio = std::numeric_limits<double>::infinity();
  c.max_ratio = 0.0;
  for (std::size_t j = 0; j < c.periods_s.size(); ++j) {
    const double ratio = c.mean_sa_mps2[j] / c.target_sa_mps2[j];
    if (ratio < c.min_ratio) {
      c.min_ratio = ratio;
      c.min_ratio_period_s = c.periods_s[j];
    }
    if (ratio > c.max_ratio) {
      c.max_ratio = ratio;
      c.max_ratio_period_s = c.periods_s[j];
    }
  }
  c.design_pga_mps2 = design_pga(target);
  c.passes_90 = c.min_ratio >= 0.9;
  return c;
}

std::vector<double> scale_factors_to_target(const std::vector<GroundMotion>& records, const TargetSpectrum& target,
                                            const PeriodBand& band) {
  validate(target);
  validate_band(band);
  const double damping = target_damping(target);
  const auto periods = log_spaced_periods(band.min_s, band.max_s, band.points);
  const auto tsa = target_sa(target, periods);
  std::vector<double> factors;
  for (const auto& m : records) {
    const auto sa = response_spectrum(m, periods, damping);
    double sum = 0.0;
    for (std::size_t j = 0; j < sa.size(); ++j) {
      require(sa[j] > 0.0, "motion '" + m.name + "' has a zero spectrum at T = " + std::to_string(periods[j]) +
                               " s; it cannot be scaled to the target");
      sum += std::log(tsa[j] / sa[j]);
    }
    factors.push_back(std::exp(sum / static_cast<double>(sa.size())));
  }
  return factors;
}

}  // namespace plinth
