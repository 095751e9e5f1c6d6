#pragma once
// Calibration: estimate the uncertain parameters of the model (mu_k, e, mu_s, and a time shift
// between the base-motion and response recorders) from a measured shaking-table test, by
// nonlinear least squares (Ipopt, bounds, multi-start), as the seed's authors did by hand for
// Table 1 (seed section 4: mu_k = 0.88 mu_s, e per specimen). Method, finite-difference step,
// uncertainty and the identifiability rule: docs/calibrate.md.
//
//   CalibrationResult r = calibrate(problem, options);
//
// Ipopt stays behind this header (linked PRIVATE). Invalid problems throw
// std::invalid_argument naming the field; a fit that does not converge is a result
// (CalibrationTermination), not an exception.

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "plinth/objects/range.hpp"
#include "plinth/solver/simulate.hpp"

namespace plinth {

enum class CalibrationParameter { MuK, Restitution, MuS, TimeShift };
// The spec's keys of "free", in the order they are read.
inline constexpr std::array<EnumName<CalibrationParameter>, 4> kCalibrationParameterNames{
    {{CalibrationParameter::MuK, "mu_k"},
     {CalibrationParameter::Restitution, "e"},
     {CalibrationParameter::MuS, "mu_s"},
     {CalibrationParameter::TimeShift, "time_shift"}}};
constexpr const auto& enum_names(CalibrationParameter) { return kCalibrationParameterNames; }
inline const char* to_string(CalibrationParameter p) { return name_in(kCalibrationParameterNames, p); }

// One measured response history on its own recorder's clock.
struct MeasuredChannel {
  std::string name;                               // label in reports, e.g. "top_acceleration"
  Channel channel = Channel::PointAcceleration;   // PointAcceleration, X or Theta only
  // PointAcceleration: the accelerometer's position in body coordinates (origin at the base
  // point below the CG, y up; the seed's top-face centre is {0, top_height}). The value is the
  // absolute horizontal acceleration there (seed eq. 2.7-2.9 plus the base's), m/s^2.
  BodyPoint point;
  std::vector<double> time_s;  // strictly increasing
  std::vector<double> values;  // SI: m/s^2 (PointAcceleration), m (X), rad (Theta)
  double weight = 1.0;         // relative weight of this channel's residuals, > 0
  // How a sample relates to the continuous signal. true: the mean over the sample's interval
  // (midpoints to its neighbours), as an accelerometer's anti-alias integration gives; false:
  // the value at the sample time. Default (nullopt): true for PointAcceleration, false for X and
  // Theta. Averaging matters: the acceleration jumps at every stick/slip transition, and point
  // samples of a jump make the misfit a staircase in mu_k that no gradient method can descend.
  std::optional<bool> interval_average;
};

struct FreeParameter {
  CalibrationParameter parameter = CalibrationParameter::MuK;
  double lower = 0.0, upper = 0.0;  // bounds, lower < upper
  double start = 0.0;               // in [lower, upper]
};

struct CalibrationProblem {
  RigidBody body;
  // The known surface: mu_s (measured e.g. on a tilting plane as in the seed), and mu_k / e
  // used where they are not free (defaults as in plinth::Surface).
  Surface surface;
  GroundMotion motion;  // the base motion of the test, on the base recorder's clock
  // Solver settings (rtol, ...). Its points, histories and history_dt are replaced by the
  // calibration; stop_on_overturn is kept.
  SimulationOptions simulation;
  std::vector<MeasuredChannel> measured;
  std::vector<FreeParameter> free;  // at most one entry per CalibrationParameter
  // Only measured samples with window_start_s <= t <= window_end_s enter the misfit.
  double window_start_s = -std::numeric_limits<double>::infinity();
  double window_end_s = std::numeric_limits<double>::infinity();
  // > 0: a 2nd-order Butterworth low-pass at this corner frequency (Hz), run forward and
  // backward (zero phase), applied identically to measured and simulated histories on each
  // channel's time base (which must then be uniform). 0 = no filter.
  double lowpass_hz = 0.0;
};

struct CalibrationOptions {
  // Local fits: the problem's start, then multi_starts - 1 further starts (deterministic, see
  // prescan_points); the lowest cost wins. The misfit is non-smooth where the mode sequence
  // changes, so one start can end in a local minimum.
  int multi_starts = 4;
  // Before the local fits, the misfit is evaluated at this many Halton points of the box (one
  // simulation each); the multi_starts - 1 extra starts are the best of them rather than
  // blind points. Rocking misfits have basins a few hundredths of e wide, so a blind start
  // rarely lands in the right one. 0 = the extra starts are the first Halton points.
  int prescan_points = 32;
  int max_iterations = 60;  // Ipopt max_iter per start
  double tolerance = 1e-7;  // Ipopt tol (on the scaled NLP; the objective is O(1))
  // Relative central-difference step; 0 = cbrt(simulation.rtol) (optimal for central
  // differences of a function computed to relative accuracy rtol). The absolute step of
  // parameter j is fd_relative_step * max(|p_j|, upper_j - lower_j).
  double fd_relative_step = 0.0;
  // The simulated histories are written at min(measured dt) / oversample and interpolated
  // linearly onto each measured time base (shifted by the time shift), or averaged over each
  // sample interval (MeasuredChannel::interval_average) by exact integration of that linear
  // interpolant. A jump inside an interval then moves the average by at most 1/oversample of
  // its size per sub-step, so the misfit's residual steps shrink as oversample grows.
  int oversample = 16;
  // A parameter whose sensitivity (norm of its Jacobian column times its bound range, over the
  // norm of the scaled data) is below this is not identifiable.
  double identifiability_tol = 1e-6;
  // Called on the calling thread with a stage and its fraction done (0..1): "prescan" (the
  // Halton points evaluated so far), "fit" (Ipopt iterations of the current start over
  // max_iterations, from 0 again for each start, 1 when it ends) and "uncertainty" (the
  // Jacobian at the optimum).
  std::function<void(const std::string& stage, double fraction)> progress;
};

// The accepted ranges of the numeric options and of the problem's per-channel and filter
// numbers, stated once: validate() checks them and the calibrate spec's key tables (plinth/spec,
// docs/calibrate.md) are written from them. An open infinite end refuses infinity too.
namespace calibration_ranges {
inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr Range kMultiStarts{1, 1000};
inline constexpr Range kPrescanPoints{0, 100000};
inline constexpr Range kMaxIterations{1, 100000};
inline constexpr Range kTolerance{0, kInf, true, true};
// 0 (the default) is outside: it stands for cbrt(simulation.rtol), which validate() accepts.
inline constexpr Range kFdRelativeStep{0, 0.1, true, true};
inline constexpr Range kOversample{1, 64};
inline constexpr Range kIdentifiabilityTol{0, kInf, false, true};
inline constexpr Range kChannelWeight{0, kInf, true, true};  // measured[i].weight
// 0 (the default: no filter) is outside, as for fd_relative_step; the Nyquist frequency of each
// channel bounds it too.
inline constexpr Range kLowpassHz{0, kInf, true, true};  // filter.lowpass_hz
}  // namespace calibration_ranges

struct ParameterEstimate {
  CalibrationParameter parameter = CalibrationParameter::MuK;
  bool identifiable = false;
  std::optional<double> estimate;  // nullopt when not identifiable (no meaningless value)
  double value_used = NAN;         // value in the final simulation (the start if not identifiable)
  double standard_error = NAN;     // sqrt of the covariance diagonal; NaN if not identifiable
  double lower = 0.0, upper = 0.0, start = 0.0;
  bool at_bound = false;           // estimate within 1e-6 of the bound range of a bound
  double sensitivity = 0.0;        // see CalibrationOptions::identifiability_tol
  std::string note;                // why it is not identifiable, or a caveat
};

struct ChannelFit {
  std::string name;
  Channel channel = Channel::PointAcceleration;
  std::size_t samples = 0;     // samples inside the window
  double rms_residual = 0.0;   // RMS of (simulated - measured), channel units
  double normalised_misfit = 0.0;  // rms_residual / RMS(measured)
  // Inside the window, filtered when a filter is set: for plots and reports.
  std::vector<double> time_s, measured, simulated;
};

struct StartReport {
  std::vector<double> start, end;  // in the order of CalibrationProblem::free
  double cost = NAN;
  int iterations = 0;
  std::string status;  // Ipopt's outcome in words
};

enum class CalibrationTermination {
  Converged,      // the best start met Ipopt's tolerance (or an acceptable level)
  NotConverged,   // the best start stopped on max_iterations or a similar limit: usable, check
  Failed,         // no start produced a finite misfit (e.g. every simulation failed)
};
inline constexpr std::array<EnumName<CalibrationTermination>, 3> kCalibrationTerminationNames{
    {{CalibrationTermination::Converged, "converged"},
     {CalibrationTermination::NotConverged, "not_converged"},
     {CalibrationTermination::Failed, "failed"}}};
constexpr const auto& enum_names(CalibrationTermination) { return kCalibrationTerminationNames; }
inline const char* to_string(CalibrationTermination t) { return name_in(kCalibrationTerminationNames, t); }

struct CalibrationResult {
  CalibrationTermination termination = CalibrationTermination::Failed;
  std::string message;

  std::vector<ParameterEstimate> parameters;  // in the order of CalibrationProblem::free
  // Correlation of the identifiable parameters (same order as parameters); rows and columns
  // of non-identifiable ones are NaN.
  std::vector<std::vector<double>> correlation;
  // Residual r_i = sqrt(w_c) (sim_i - meas_i) / s_c with s_c the RMS of channel c's measured
  // samples in the window (1 if they are all zero); cost = sum r_i^2.
  double cost = NAN;
  double residual_rms = NAN;       // sqrt(cost / N), dimensionless
  double normalised_misfit = NAN;  // sqrt(sum_c w_c sum_i (sim-meas)^2/s_c^2 / sum_c w_c sum_i meas^2/s_c^2)
  double residual_variance = NAN;  // cost / (N - p_identifiable), scales the covariance
  std::size_t residuals = 0;       // N
  std::optional<double> mu_k_over_mu_s;  // fitted (or fixed) mu_k over mu_s
  Surface fitted_surface;
  double time_shift_s = 0.0;
  std::vector<ChannelFit> channels;
  std::vector<StartReport> starts;
  double fd_relative_step = 0.0;  // the step actually used
  int simulations = 0;
};

// Throws std::invalid_argument naming the field when the problem is inconsistent (no free
// parameter, bounds excluding the start, mismatched lengths, NaNs, samples outside the
// simulated span, non-uniform time base with a filter, ...).
void validate(const CalibrationProblem& problem);
void validate(const CalibrationOptions& options);

CalibrationResult calibrate(const CalibrationProblem& problem, const CalibrationOptions& options = {});

// The zero-phase 2nd-order Butterworth low-pass of CalibrationProblem::lowpass_hz on uniform
// samples dt_s apart (bilinear transform with prewarping, run forward then backward, each pass
// started at steady state on its first sample). Throws std::invalid_argument when
// cutoff_hz >= the Nyquist frequency 0.5 / dt_s.
std::vector<double> butterworth_lowpass(const std::vector<double>& x, double dt_s, double cutoff_hz);

}  // namespace plinth
