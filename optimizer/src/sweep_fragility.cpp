// Lognormal fragility fits and the incremental-scaling fragility run (plinth/optimizer/sweep.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>

#include "plinth/objects/intensity.hpp"
#include "plinth/objects/motion_pair.hpp"
#include "plinth/objects/number_text.hpp"
#include "plinth/optimizer/sweep.hpp"

namespace plinth {

namespace {

constexpr double kLog2Pi = 1.8378770664093453;  // ln(2 pi)

// phi(z) / Phi(z) (inverse Mills ratio), stable far in the lower tail where both underflow:
// Phi(z) ~ phi(z) / (-z) (1 - 1/z^2 + 3/z^4) for z -> -inf.
double mills(double z) {
  if (z > -30.0) {
    const double phi = std::exp(-0.5 * z * z - 0.5 * kLog2Pi);
    return phi / standard_normal_cdf(z);
  }
  const double z2 = z * z;
  return -z / (1.0 - 1.0 / z2 + 3.0 / (z2 * z2));
}

double log_cdf(double z) {
  if (z > -30.0) return std::log(standard_normal_cdf(z));
  const double z2 = z * z;
  return -0.5 * z2 - 0.5 * kLog2Pi - std::log(-z) + std::log1p(-1.0 / z2 + 3.0 / (z2 * z2));
}

struct Binomial {
  double x;  // ln level
  double n, k;
};

double log_likelihood(const std::vector<Binomial>& data, double a, double b) {
  double ll = 0.0;
  for (const auto& d : data) {
    const double eta = a + b * d.x;
    if (d.k > 0) ll += d.k * log_cdf(eta);
    if (d.n > d.k) ll += (d.n - d.k) * log_cdf(-eta);
  }
  return ll;
}

}  // namespace

double standard_normal_cdf(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

double standard_normal_quantile(double p) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("normal quantile needs 0 < p < 1, got " + number_text(p, Significant{6}));
  // Bisection then Newton polish: robust, and only called a few times per fit.
  double lo = -40.0, hi = 40.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const double mid = 0.5 * (lo + hi);
    (standard_normal_cdf(mid) < p ? lo : hi) = mid;
  }
  double z = 0.5 * (lo + hi);
  for (int i = 0; i < 3; ++i) {
    const double phi = std::exp(-0.5 * z * z - 0.5 * kLog2Pi);
    if (phi > 0) z -= (standard_normal_cdf(z) - p) / phi;
  }
  return z;
}

double lognormal_fragility(double im, double median, double beta) {
  if (im <= 0.0) return 0.0;
  if (beta == 0.0) return im >= median ? 1.0 : 0.0;
  return standard_normal_cdf(std::log(im / median) / beta);
}

FragilityFit fit_lognormal_fragility(const std::vector<double>& levels, const std::vector<int>& trials,
                                     const std::vector<int>& exceed, const FragilityFitOptions& options) {
  if (levels.size() != trials.size() || levels.size() != exceed.size()) {
    throw std::invalid_argument("fragility fit: levels, trials and exceedances must have the same length");
  }
  if (!(options.confidence > 0.0 && options.confidence < 1.0)) {
    throw std::invalid_argument("fragility fit: confidence must be in (0, 1)");
  }
  std::vector<Binomial> data;
  for (std::size_t i = 0; i < levels.size(); ++i) {
    if (!(levels[i] > 0.0) || !std::isfinite(levels[i])) {
      throw std::invalid_argument("fragility fit: level " + number_text(levels[i], Significant{6}) + " must be positive and finite");
    }
    if (trials[i] < 0 || exceed[i] < 0 || exceed[i] > trials[i]) {
      throw std::invalid_argument("fragility fit: need 0 <= exceedances <= trials at level " + number_text(levels[i], Significant{6}));
    }
    if (trials[i] > 0) data.push_back({std::log(levels[i]), double(trials[i]), double(exceed[i])});
  }
  FragilityFit fit;
  if (data.empty()) {
    fit.status = FitStatus::NoExceedance;
    fit.message = "no trials";
    return fit;
  }
  // Existence of the MLE: successes and failures must overlap in ln x (no quasi-separation).
  double min_success = INFINITY, max_failure = -INFINITY;
  for (const auto& d : data) {
    if (d.k > 0) min_success = std::min(min_success, d.x);
    if (d.k < d.n) max_failure = std::max(max_failure, d.x);
  }
  if (!std::isfinite(min_success)) {
    fit.status = FitStatus::NoExceedance;
    fit.message = "no level was exceeded: the median lies above the largest level";
    return fit;
  }
  if (!std::isfinite(max_failure)) {
    fit.status = FitStatus::AllExceed;
    fit.message = "every trial exceeded: the median lies below the smallest level";
    return fit;
  }
  if (min_success >= max_failure) {
    fit.status = FitStatus::Separated;
    fit.median = std::exp(0.5 * (min_success + max_failure));
    fit.beta = 0.0;
    fit.message = "a clean step between " + number_text(std::exp(max_failure), Significant{6}) + " and " + number_text(std::exp(min_success), Significant{6}) +
                  ": no finite maximum-likelihood estimate (beta -> 0); add levels in between";
    return fit;
  }

  // Start: weighted least squares on the probits of the smoothed fractions.
  double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& d : data) {
    const double y = standard_normal_quantile((d.k + 0.5) / (d.n + 1.0));
    sw += d.n;
    sx += d.n * d.x;
    sy += d.n * y;
    sxx += d.n * d.x * d.x;
    sxy += d.n * d.x * y;
  }
  const double var = sxx - sx * sx / sw;
  double b = var > 0 ? (sxy - sx * sy / sw) / var : 2.0;
  if (!(b > 0)) b = 2.0;
  double a = (sy - b * sx) / sw;

  double ll = log_likelihood(data, a, b);
  bool converged = false;
  for (fit.iterations = 0; fit.iterations < options.max_iterations && !converged; ++fit.iterations) {
    // Fisher scoring: expected information W = n phi^2 / (Phi (1 - Phi)) = n lambda1 lambda0.
    double g0 = 0, g1 = 0, i00 = 0, i01 = 0, i11 = 0;
    for (const auto& d : data) {
      const double eta = a + b * d.x;
      const double l1 = mills(eta), l0 = mills(-eta);
      const double g = d.k * l1 - (d.n - d.k) * l0;
      const double w = d.n * l1 * l0;
      g0 += g;
      g1 += g * d.x;
      i00 += w;
      i01 += w * d.x;
      i11 += w * d.x * d.x;
    }
    const double det = i00 * i11 - i01 * i01;
    if (!(det > 0)) break;
    double da = (i11 * g0 - i01 * g1) / det, db = (i00 * g1 - i01 * g0) / det;
    double step = 1.0, ll_new = log_likelihood(data, a + da, b + db);
    for (int h = 0; h < 40 && !(ll_new >= ll); ++h) {
      step *= 0.5;
      ll_new = log_likelihood(data, a + step * da, b + step * db);
    }
    if (!(ll_new >= ll)) {  // no ascent possible: at the optimum to rounding
      converged = true;
      break;
    }
    a += step * da;
    b += step * db;
    ll = ll_new;
    converged = std::max(std::abs(step * da), std::abs(step * db)) <= options.tolerance * (1.0 + std::abs(a) + std::abs(b));
  }
  fit.log_likelihood = ll;
  if (!converged) {
    fit.status = FitStatus::NotConverged;
    fit.message = "Fisher scoring did not converge in " + std::to_string(options.max_iterations) + " iterations";
  } else {
    fit.status = FitStatus::Converged;
  }
  fit.median = std::exp(-a / b);
  fit.beta = 1.0 / b;
  if (b <= 0) fit.message = "the fitted probability decreases with intensity (beta < 0)";

  // Observed information: minus the Hessian of the log-likelihood in (a, b).
  double h00 = 0, h01 = 0, h11 = 0;
  for (const auto& d : data) {
    const double eta = a + b * d.x;
    const double l1 = mills(eta), l0 = mills(-eta);
    const double h = d.k * l1 * (eta + l1) + (d.n - d.k) * l0 * (l0 - eta);  // -(d2 ll / d eta2)
    h00 += h;
    h01 += h * d.x;
    h11 += h * d.x * d.x;
  }
  const double det = h00 * h11 - h01 * h01;
  if (det > 0) {
    const double caa = h11 / det, cab = -h01 / det, cbb = h00 / det;  // covariance of (a, b)
    // Delta method: ln median = -a/b, beta = 1/b.
    const double ja = -1.0 / b, jb = a / (b * b);
    fit.ln_median_se = std::sqrt(std::max(0.0, ja * ja * caa + 2 * ja * jb * cab + jb * jb * cbb));
    fit.beta_se = std::sqrt(std::max(0.0, cbb)) / (b * b);
    const double z = standard_normal_quantile(0.5 + 0.5 * options.confidence);
    fit.median_lo = fit.median * std::exp(-z * fit.ln_median_se);
    fit.median_hi = fit.median * std::exp(z * fit.ln_median_se);
    if (fit.beta > 0) {
      fit.beta_lo = fit.beta * std::exp(-z * fit.beta_se / fit.beta);
      fit.beta_hi = fit.beta * std::exp(z * fit.beta_se / fit.beta);
    }
  }
  return fit;
}

// ---- fragility analysis --------------------------------------------------------------------

std::string intensity_name(const IntensityMeasureSpec& im) {
  if (im.kind == IntensityKind::Sa)
    return "sa(" + number_text(im.period_s, Significant{6}) + "s," + number_text(100 * im.damping, Significant{6}) + "%)";
  return to_string(im.kind);
}

double intensity_of(const GroundMotion& motion, const IntensityMeasureSpec& im) {
  switch (im.kind) {
    // A pair's PGA, PGV and Sa are its RotD100 values, the peak over every direction (the demand
    // the worst orientation feels).
    case IntensityKind::Pga: return motion.is_pair() ? rotd100_pga(motion) : intensity_measures(motion).pga_mps2;
    case IntensityKind::Pgv: return motion.is_pair() ? rotd100_pgv(motion) : intensity_measures(motion).pgv_mps;
    case IntensityKind::Sa:
      return motion.is_pair() ? rotd100_spectrum(motion, {im.period_s}, im.damping).front()
                              : spectral_acceleration(motion, im.period_s, im.damping);
    case IntensityKind::SiteAg: return im.site_ag_mps2;
  }
  return 0.0;
}

bool exceeds(const FragilityRun& r, const LimitState& limit) {
  switch (limit.kind) {
    case LimitKind::Uplift: return r.uplift;
    case LimitKind::ThetaOverAlpha: return r.overturned || r.max_theta_over_alpha > limit.threshold;
    case LimitKind::Overturn: return r.overturned;
    case LimitKind::Slide:
      return r.max_slide_right > limit.threshold ||
             r.max_slide_left > (std::isnan(limit.threshold_left) ? limit.threshold : limit.threshold_left);
  }
  return false;
}

namespace {

FragilityRun run_of(const SimulationResult& res, double scale) {
  FragilityRun run;
  run.scale = scale;
  run.max_theta_over_alpha = res.max_theta_over_alpha;
  run.max_abs_slide = res.max_abs_slide;
  run.max_slide_right = res.max_slide_right;
  run.max_slide_left = res.max_slide_left;
  run.overturned = res.overturned;
  run.uplift = !std::isnan(res.first_uplift_time_s);
  return run;
}

}  // namespace

std::vector<double> record_intensities(const std::vector<GroundMotion>& records, const IntensityMeasureSpec& measure) {
  std::vector<double> out;
  for (const GroundMotion& m : records) {
    const double im = intensity_of(m, measure);
    if (!(im > 0.0) || !std::isfinite(im)) {
      throw std::invalid_argument("fragility: record \"" + m.name + "\" has " + intensity_name(measure) + " = " +
                                  number_text(im, Significant{6}) + "; it cannot be scaled to a level");
    }
    out.push_back(im);
  }
  return out;
}

FragilityRun fragility_run(const RigidBody& body, const Surface& surface, const GroundMotion& record, double scale,
                           const SimulationOptions& sim, const std::vector<LimitState>& limit_states) {
  FragilityRun run = run_of(simulate(body, surface, scaled(record, scale), sim), scale);
  for (const LimitState& ls : limit_states) run.exceeded.push_back(exceeds(run, ls) ? 1 : 0);
  return run;
}

FragilityRun fragility_run(const RigidBody& width, const RigidBody& depth, const Surface& surface,
                           const GroundMotion& record, double scale, const SimulationOptions& sim,
                           const OrientationSweep& placement, const std::vector<LimitState>& limit_states) {
  const OrientedResult o = simulate_oriented(width, depth, surface, scaled(record, scale), sim, placement);
  FragilityRun run = run_of(o.governing(), scale);
  run.orientation_deg = o.orientation_deg;
  run.axis = to_string(o.axis);
  for (const LimitState& ls : limit_states) run.exceeded.push_back(exceeds(run, ls) ? 1 : 0);
  return run;
}

void validate(const FragilityOptions& o) {
  namespace r = fragility_ranges;
  const auto in_range = [](double x, const Range& range, const std::string& field) {
    if (!range.contains(x)) throw std::invalid_argument(field + ": must be in " + range.text() + ", got " + number_text(x, Significant{6}));
  };
  if (o.levels.empty()) throw std::invalid_argument("fragility.levels: no intensity levels");
  for (std::size_t i = 0; i < o.levels.size(); ++i) in_range(o.levels[i], r::kLevel, "fragility.levels[" + std::to_string(i) + "]");
  if (o.measure.kind == IntensityKind::Sa) {
    in_range(o.measure.period_s, r::kSaPeriod, "fragility.period");
    in_range(o.measure.damping, r::kSaDamping, "fragility.damping");
  }
  if (o.limit_states.empty()) throw std::invalid_argument("fragility.limit_states: no limit states");
  for (std::size_t i = 0; i < o.limit_states.size(); ++i) {
    const LimitState& ls = o.limit_states[i];
    const std::string at = "fragility.limit_states[" + std::to_string(i) + "]";
    if (ls.kind == LimitKind::ThetaOverAlpha) in_range(ls.threshold, r::kThreshold, at + ".threshold");
    if (ls.kind == LimitKind::Slide) {
      in_range(ls.threshold, r::kClearance, at + ".clearance");
      if (!std::isnan(ls.threshold_left)) in_range(ls.threshold_left, r::kClearance, at + ".clearance.left");
    }
  }
  in_range(o.fit.confidence, r::kConfidence, "fragility.confidence");
  if (o.bootstrap_samples != 0) in_range(o.bootstrap_samples, r::kBootstrapSamples, "fragility.bootstrap.samples");
  in_range(static_cast<double>(o.bootstrap_seed), r::kBootstrapSeed, "fragility.bootstrap.seed");
}

FragilityResult fragility_analysis(const RigidBody& body, const Surface& surface, const std::vector<GroundMotion>& records,
                                   const SimulationOptions& sim, const FragilityOptions& options) {
  if (records.empty()) throw std::invalid_argument("fragility: no records");
  validate(options);
  const std::vector<double> intensity = record_intensities(records, options.measure);
  const std::size_t L = options.levels.size(), R = records.size();
  std::vector<std::vector<FragilityRun>> runs(L, std::vector<FragilityRun>(R));
  std::size_t finished = 0;
  parallel_for(
      L * R, options.parallel,
      [&](std::size_t task) {
        const std::size_t l = task / R, r = task % R;
        runs[l][r] = fragility_run(body, surface, records[r], options.levels[l] / intensity[r], sim, options.limit_states);
      },
      [&](std::size_t) {
        ++finished;
        if (options.progress) options.progress(finished, L * R);
      });
  return fragility_from_runs(options, intensity, std::move(runs));
}

FragilityResult fragility_from_runs(const FragilityOptions& options, std::vector<double> record_intensity,
                                    std::vector<std::vector<FragilityRun>> runs) {
  validate(options);
  const std::size_t L = options.levels.size(), R = record_intensity.size(), S = options.limit_states.size();
  if (R == 0) throw std::invalid_argument("fragility: no records");
  if (runs.size() != L) throw std::invalid_argument("fragility: runs are not one list per level");
  for (const auto& level : runs) {
    if (level.size() != R) throw std::invalid_argument("fragility: runs are not one per record at every level");
    for (const FragilityRun& run : level) {
      if (run.exceeded.size() != S) throw std::invalid_argument("fragility: a run lacks its limit-state flags");
    }
  }
  FragilityResult out;
  out.record_intensity = std::move(record_intensity);
  out.runs = std::move(runs);
  auto counts_of = [&](const std::vector<std::size_t>& picks, std::size_t s) {
    std::vector<int> k(L, 0);
    for (std::size_t l = 0; l < L; ++l)
      for (std::size_t r : picks) k[l] += out.runs[l][r].exceeded[s];
    return k;
  };
  std::vector<std::size_t> all(R);
  for (std::size_t r = 0; r < R; ++r) all[r] = r;
  const std::vector<int> trials(L, static_cast<int>(R));
  for (std::size_t s = 0; s < S; ++s) {
    out.exceed_count.push_back(counts_of(all, s));
    out.fits.push_back(fit_lognormal_fragility(options.levels, trials, out.exceed_count.back(), options.fit));
  }

  if (options.bootstrap_samples > 0) {
    // Records are the sampling unit (a record's outcomes at all levels move together).
    std::mt19937_64 rng(options.bootstrap_seed);
    std::vector<std::vector<double>> medians(S), betas(S);
    std::vector<std::size_t> picks(R);
    for (int b = 0; b < options.bootstrap_samples; ++b) {
      for (auto& p : picks) p = static_cast<std::size_t>(rng() % R);
      for (std::size_t s = 0; s < S; ++s) {
        const FragilityFit f = fit_lognormal_fragility(options.levels, trials, counts_of(picks, s), options.fit);
        if (f.status == FitStatus::Converged) {
          medians[s].push_back(f.median);
          betas[s].push_back(f.beta);
        }
      }
    }
    const double lo_q = 0.5 - 0.5 * options.fit.confidence, hi_q = 0.5 + 0.5 * options.fit.confidence;
    auto quantile = [](std::vector<double> v, double q) {
      std::sort(v.begin(), v.end());
      const double pos = q * static_cast<double>(v.size() - 1);
      const std::size_t i = static_cast<std::size_t>(pos);
      const double f = pos - static_cast<double>(i);
      return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
    };
    for (std::size_t s = 0; s < S; ++s) {
      FragilityFit& f = out.fits[s];
      f.interval_method = "bootstrap";
      const std::size_t used = medians[s].size();
      if (used * 2 < static_cast<std::size_t>(options.bootstrap_samples)) {
        f.median_lo = f.median_hi = f.beta_lo = f.beta_hi = NAN;
        f.message += (f.message.empty() ? "" : "; ") + std::string("fewer than half of the bootstrap resamples had a "
                                                                   "finite fit: no interval");
        continue;
      }
      f.median_lo = quantile(medians[s], lo_q);
      f.median_hi = quantile(medians[s], hi_q);
      f.beta_lo = quantile(betas[s], lo_q);
      f.beta_hi = quantile(betas[s], hi_q);
    }
  }
  return out;
}

}  // namespace plinth
