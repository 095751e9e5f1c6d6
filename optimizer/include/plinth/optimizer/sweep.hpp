#pragma once
// The pure parts of sweeps and fragility analysis (no JSON, no files): grid values and point
// numbering, lognormal fragility fits by maximum likelihood, and the incremental-scaling
// fragility run.
// The JSON-level sweep driver (`plinth sweep`) lives in cli/src/sweep_*.cpp.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "plinth/objects/range.hpp"
#include "plinth/objects/spectra.hpp"
#include "plinth/optimizer/orientation.hpp"
#include "plinth/runs/parallel.hpp"
#include "plinth/runs/shard.hpp"
#include "plinth/solver/simulate.hpp"

namespace plinth {

// ---- grids ---------------------------------------------------------------------------------

// The accepted number of values of a {"from", "to", "steps"} range (a sweep's grid axis, the
// fragility levels), stated once for grid_values() and the spec (plinth/spec parse_range).
namespace sweep_ranges {
inline constexpr Range kGridSteps{1, 1e7};
}  // namespace sweep_ranges

enum class Spacing { Linear, Log };
inline constexpr std::array<EnumName<Spacing>, 2> kSpacingNames{{{Spacing::Linear, "linear"}, {Spacing::Log, "log"}}};
constexpr const auto& enum_names(Spacing) { return kSpacingNames; }
inline const char* to_string(Spacing s) { return name_in(kSpacingNames, s); }

// `steps` values from `from` to `to` inclusive (both ends exact; steps == 1 gives {from}).
// Log spacing is uniform in ln(value). Throws std::invalid_argument for steps outside
// sweep_ranges::kGridSteps, non-finite ends, or log spacing with an end <= 0.
std::vector<double> grid_values(double from, double to, int steps, Spacing spacing = Spacing::Linear);

// Number of points of a full grid (product of the axis sizes; 1 for no axes). Throws
// std::invalid_argument for an empty axis or a product above 2^53 (indices must stay exact in
// doubles, e.g. in JSON).
std::size_t grid_size(const std::vector<std::size_t>& axis_sizes);
// Per-axis indices of point `index`: mixed radix, the last axis varies fastest (row-major).
std::vector<std::size_t> grid_point(std::size_t index, const std::vector<std::size_t>& axis_sizes);

// Shards (plinth/runs/shard.hpp) and the thread pool (plinth/runs/parallel.hpp) are plinth::runs'.

// ---- lognormal fragility fit ---------------------------------------------------------------

// P(exceed | IM = x) = Phi(ln(x / median) / beta).
double lognormal_fragility(double im, double median, double beta);
double standard_normal_cdf(double z);
double standard_normal_quantile(double p);  // inverse of the CDF, p in (0, 1)

enum class FitStatus {
  Converged,     // finite maximum-likelihood estimate
  NoExceedance,  // no level exceeded: median above the largest level, not identifiable
  AllExceed,     // every trial exceeded: median below the smallest level
  Separated,     // a clean step between two levels (beta -> 0): the MLE does not exist
  NotConverged,  // iteration cap reached
};
inline constexpr std::array<EnumName<FitStatus>, 5> kFitStatusNames{{{FitStatus::Converged, "converged"},
                                                                     {FitStatus::NoExceedance, "no_exceedance"},
                                                                     {FitStatus::AllExceed, "all_exceed"},
                                                                     {FitStatus::Separated, "separated"},
                                                                     {FitStatus::NotConverged, "not_converged"}}};
constexpr const auto& enum_names(FitStatus) { return kFitStatusNames; }
inline const char* to_string(FitStatus s) { return name_in(kFitStatusNames, s); }

struct FragilityFitOptions {
  int max_iterations = 200;
  // Stop when the Fisher-scoring step in (a, b) of Phi(a + b ln x) is below this (max norm).
  double tolerance = 1e-12;
  double confidence = 0.95;  // two-sided level of the intervals
};

struct FragilityFit {
  FitStatus status = FitStatus::NotConverged;
  std::string message;
  double median = NAN;  // theta, same unit as the levels
  double beta = NAN;    // lognormal standard deviation
  // Standard errors from the observed information (inverse Hessian of the log-likelihood,
  // delta method to ln(median) and beta).
  double ln_median_se = NAN, beta_se = NAN;
  // Confidence intervals at FragilityFitOptions::confidence: Wald intervals on ln(median) and
  // ln(beta) (so both stay positive), or bootstrap percentiles when fragility_analysis is asked
  // for a bootstrap.
  double median_lo = NAN, median_hi = NAN, beta_lo = NAN, beta_hi = NAN;
  std::string interval_method = "observed_information";
  double log_likelihood = NAN;
  int iterations = 0;
};

// Maximum-likelihood fit to binomial data: at levels[i] (> 0), exceed[i] of trials[i] trials
// exceeded. Probit regression on ln x by Fisher scoring (Baker 2015's MLE formulation).
// Throws std::invalid_argument for mismatched lengths, non-positive levels, exceed > trials.
FragilityFit fit_lognormal_fragility(const std::vector<double>& levels, const std::vector<int>& trials,
                                     const std::vector<int>& exceed, const FragilityFitOptions& options = {});

// ---- fragility analysis by incremental scaling ---------------------------------------------

// SiteAg: the site parameter a_g of a hazard-defined set (EN 1998-1 a_gR, "ag_g" of the site),
// the same for every record of the set, which scales exactly with it (docs/sweep.md).
enum class IntensityKind { Pga, Pgv, Sa, SiteAg };
// The spec's "measure" names.
inline constexpr std::array<EnumName<IntensityKind>, 4> kIntensityKindNames{
    {{IntensityKind::Pga, "pga"}, {IntensityKind::Pgv, "pgv"}, {IntensityKind::Sa, "sa"}, {IntensityKind::SiteAg, "ag"}}};
constexpr const auto& enum_names(IntensityKind) { return kIntensityKindNames; }
inline const char* to_string(IntensityKind k) { return name_in(kIntensityKindNames, k); }
struct IntensityMeasureSpec {
  IntensityKind kind = IntensityKind::Pga;
  double period_s = 0.0;  // Sa only
  double damping = 0.05;  // Sa only
  double site_ag_mps2 = 0.0;  // SiteAg only: the a_g the set was made for
};
std::string intensity_name(const IntensityMeasureSpec& im);  // "pga", "pgv", "sa(0.5s,5%)"
// The measure of the horizontal channel in SI (m/s^2, m/s).
double intensity_of(const GroundMotion& motion, const IntensityMeasureSpec& im);

enum class LimitKind {
  Uplift,          // any uplift (first_uplift_time is finite)
  ThetaOverAlpha,  // max |theta| / alpha > threshold
  Overturn,        // overturned
  Slide,           // slid beyond the clearance: max_slide_right > threshold or max_slide_left > threshold_left
};
inline constexpr std::array<EnumName<LimitKind>, 4> kLimitKindNames{{{LimitKind::Uplift, "uplift"},
                                                                     {LimitKind::ThetaOverAlpha, "theta_over_alpha"},
                                                                     {LimitKind::Overturn, "overturn"},
                                                                     {LimitKind::Slide, "slide"}}};
constexpr const auto& enum_names(LimitKind) { return kLimitKindNames; }
inline const char* to_string(LimitKind k) { return name_in(kLimitKindNames, k); }
struct LimitState {
  std::string name;
  LimitKind kind = LimitKind::Overturn;
  double threshold = 0.0;  // theta/alpha, or the clearance to the right (m, x > 0)
  // Slide only: the clearance to the left (m); NaN = the same as to the right.
  double threshold_left = NAN;
};

struct FragilityRun {  // one record scaled to one level
  double scale = 1.0;
  double max_theta_over_alpha = 0.0;
  double max_abs_slide = 0.0;
  double max_slide_right = 0.0, max_slide_left = 0.0;  // m, both >= 0
  bool overturned = false;
  bool uplift = false;
  std::vector<char> exceeded;  // per limit state
  // Oriented runs (a pair, two profiles or a placement): the governing orientation (degrees) and
  // axis ("width" | "depth"), whose planar outcome the fields above are; NaN and "" otherwise.
  double orientation_deg = NAN;
  std::string axis;
};
bool exceeds(const FragilityRun& run, const LimitState& limit);

struct FragilityOptions {
  IntensityMeasureSpec measure;
  std::vector<double> levels;  // SI, > 0
  std::vector<LimitState> limit_states;
  FragilityFitOptions fit;
  // 0: intervals from the observed information; else this many bootstrap resamples of the
  // records (with replacement, generator seeded with bootstrap_seed: the same on every run).
  int bootstrap_samples = 0;
  std::uint64_t bootstrap_seed = 1;
  ParallelOptions parallel;
  // Called serialised after each simulation with (finished, total).
  std::function<void(std::size_t, std::size_t)> progress;
};

// The accepted ranges of the fragility options, stated once: validate() checks them and the
// fragility spec's key tables (plinth/spec, docs/sweep.md) are written from them. An open
// infinite end refuses infinity too.
namespace fragility_ranges {
inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr Range kLevel{0, kInf, true, true};      // each level, in the measure's unit
inline constexpr Range kSaPeriod{0, kInf, true, true};   // s, measure sa
inline constexpr Range kSaDamping{0, 1, false, true};    // measure sa
inline constexpr Range kConfidence{0, 1, true, true};    // fit.confidence
inline constexpr Range kThreshold{0, kInf, true, true};  // theta/alpha of a theta_over_alpha limit
inline constexpr Range kClearance{0, kInf, true, true};  // m, both sides of a slide limit
// 0 (the default: no bootstrap) is outside; validate() accepts it.
inline constexpr Range kBootstrapSamples{1, 1e6};
// 2^53: the seed stays exact in JSON and in the CSV's metadata (doubles).
inline constexpr Range kBootstrapSeed{0, 9007199254740992.0};
}  // namespace fragility_ranges

// Throws std::invalid_argument naming the field ("fragility.levels[2]: ...") for options out of
// range: no levels or limit states, or a number outside fragility_ranges.
void validate(const FragilityOptions& options);

struct FragilityResult {
  std::vector<double> record_intensity;                // IM of each unscaled record (SI)
  std::vector<std::vector<FragilityRun>> runs;         // [level][record]
  std::vector<std::vector<int>> exceed_count;          // [limit state][level]
  std::vector<FragilityFit> fits;                      // per limit state
};

// The IM of each record (SI); throws std::invalid_argument for a record whose IM is zero.
std::vector<double> record_intensities(const std::vector<GroundMotion>& records, const IntensityMeasureSpec& measure);
// One record scaled by `scale` and simulated; `exceeded` filled for each limit state.
FragilityRun fragility_run(const RigidBody& body, const Surface& surface, const GroundMotion& record, double scale,
                           const SimulationOptions& sim, const std::vector<LimitState>& limit_states);
// The same along both footprint axes at every orientation of `placement` (simulate_oriented):
// the worst (orientation, axis) governs, and the run carries it.
FragilityRun fragility_run(const RigidBody& width, const RigidBody& depth, const Surface& surface,
                           const GroundMotion& record, double scale, const SimulationOptions& sim,
                           const OrientationSweep& placement, const std::vector<LimitState>& limit_states);
// Exceedance counts, fits (and bootstrap intervals) from finished runs ([level][record]); the
// second half of fragility_analysis, for runs computed elsewhere (streamed, resumed, merged).
FragilityResult fragility_from_runs(const FragilityOptions& options, std::vector<double> record_intensity,
                                    std::vector<std::vector<FragilityRun>> runs);

// Scales every record to every level (factor = level / IM(record)) and simulates it.
// Throws std::invalid_argument for a record whose IM is zero or options out of range.
FragilityResult fragility_analysis(const RigidBody& body, const Surface& surface,
                                   const std::vector<GroundMotion>& records, const SimulationOptions& sim,
                                   const FragilityOptions& options);

}  // namespace plinth
