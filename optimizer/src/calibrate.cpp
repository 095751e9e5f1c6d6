// calibrate(): residual model, multi-start driver and the statistics at the optimum
// (docs/calibrate.md). The Ipopt back end is in calibrate_ipopt.cpp.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "calibrate_internal.hpp"
#include "plinth/objects/number_text.hpp"

namespace plinth {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

// A time base is uniform when every step is within 1e-6 of the mean step (relative): readers
// of recorder files round times to a few digits, so exact equality is too strict.
bool uniform_step(const std::vector<double>& t, double& dt) {
  dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (std::abs(t[i] - t[i - 1] - dt) > 1e-6 * dt) return false;
  }
  return true;
}

// Piecewise-linear interpolation on increasing knots; constant beyond the ends (the body rests
// before the motion starts and after it has settled, docs/calibrate.md).
double interpolate(const std::vector<double>& t, const std::vector<double>& v, double x) {
  if (x <= t.front()) return v.front();
  if (x >= t.back()) return v.back();
  const auto it = std::upper_bound(t.begin(), t.end(), x);
  const std::size_t k = static_cast<std::size_t>(it - t.begin());
  const double w = (x - t[k - 1]) / (t[k] - t[k - 1]);
  return v[k - 1] + w * (v[k] - v[k - 1]);
}

// Integral from t.front() to x of the piecewise-linear interpolant (constant beyond the ends),
// given its cumulative trapezoid sums at the knots.
double integral_to(const std::vector<double>& t, const std::vector<double>& v, const std::vector<double>& cum, double x) {
  if (x <= t.front()) return (x - t.front()) * v.front();
  if (x >= t.back()) return cum.back() + (x - t.back()) * v.back();
  const auto it = std::upper_bound(t.begin(), t.end(), x);
  const std::size_t k = static_cast<std::size_t>(it - t.begin()) - 1;
  const double vx = v[k] + (x - t[k]) / (t[k + 1] - t[k]) * (v[k + 1] - v[k]);
  return cum[k] + 0.5 * (x - t[k]) * (v[k] + vx);
}

// Halton radical inverse: deterministic, well-spread multi-start points.
double halton(int index, int base) {
  double f = 1.0, r = 0.0;
  for (int i = index; i > 0; i /= base) {
    f /= base;
    r += f * (i % base);
  }
  return r;
}

}  // namespace

void validate(const CalibrationOptions& o) {
  namespace r = calibration_ranges;
  // "options.<key>: ..." as the spec names the key (the calibrate spec rethrows it under that path).
  const auto in_range = [](double x, const Range& range, const std::string& key, const std::string& zero = "") {
    if (!zero.empty() && x == 0.0) return;
    require(range.contains(x), "options." + key + ": must be in " + range.text() + zero + ", got " + number_text(x, Significant{6}));
  };
  in_range(o.multi_starts, r::kMultiStarts, "multi_starts");
  in_range(o.prescan_points, r::kPrescanPoints, "prescan_points");
  in_range(o.max_iterations, r::kMaxIterations, "max_iterations");
  in_range(o.tolerance, r::kTolerance, "tolerance");
  in_range(o.fd_relative_step, r::kFdRelativeStep, "fd_relative_step", " or 0 (cbrt(rtol))");
  in_range(o.oversample, r::kOversample, "oversample");
  in_range(o.identifiability_tol, r::kIdentifiabilityTol, "identifiability_tol");
}

void validate(const CalibrationProblem& pr) {
  validate(pr.body);
  validate(pr.surface);
  validate(pr.motion);
  validate(pr.simulation);
  require(!pr.free.empty(), "free: no free parameter; give at least one of mu_k, e, mu_s, time_shift");
  for (std::size_t j = 0; j < pr.free.size(); ++j) {
    const FreeParameter& f = pr.free[j];
    const std::string name = std::string("free.") + to_string(f.parameter);
    for (std::size_t k = 0; k < j; ++k) require(pr.free[k].parameter != f.parameter, name + ": given twice");
    require(std::isfinite(f.lower) && std::isfinite(f.upper) && std::isfinite(f.start), name + ": bounds and start must be finite");
    require(f.lower < f.upper, name + ": min " + number_text(f.lower, Significant{6}) + " must be below max " + number_text(f.upper, Significant{6}));
    require(f.start >= f.lower && f.start <= f.upper,
            name + ".start: " + number_text(f.start, Significant{6}) + " is outside the bounds [" + number_text(f.lower, Significant{6}) + ", " + number_text(f.upper, Significant{6}) + "]");
    switch (f.parameter) {
      case CalibrationParameter::MuK:
      case CalibrationParameter::MuS:
        require(f.lower >= 0, name + ".min: friction must be >= 0, got " + number_text(f.lower, Significant{6}));
        break;
      case CalibrationParameter::Restitution:
        require(f.lower >= 0 && f.upper <= 1, name + ": e must stay within [0, 1], got [" + number_text(f.lower, Significant{6}) + ", " + number_text(f.upper, Significant{6}) + "]");
        break;
      case CalibrationParameter::TimeShift: break;
    }
  }
  const auto find = [&](CalibrationParameter p) {
    return std::find_if(pr.free.begin(), pr.free.end(), [&](const FreeParameter& f) { return f.parameter == p; });
  };
  if (find(CalibrationParameter::MuK) != pr.free.end() && find(CalibrationParameter::MuS) == pr.free.end()) {
    const FreeParameter& f = *find(CalibrationParameter::MuK);
    require(f.upper <= pr.surface.mu_s, "free.mu_k.max: " + number_text(f.upper, Significant{6}) + " exceeds the known mu_s " + number_text(pr.surface.mu_s, Significant{6}) +
                                            "; kinetic friction cannot exceed static friction");
  }
  require(!pr.measured.empty(), "measured: no measured channel");
  require(!(pr.window_end_s <= pr.window_start_s), "window: end " + number_text(pr.window_end_s, Significant{6}) + " must be after start " + number_text(pr.window_start_s, Significant{6}));
  require(pr.lowpass_hz == 0.0 || calibration_ranges::kLowpassHz.contains(pr.lowpass_hz),
          "filter.lowpass_hz: must be > 0 (or 0: no filter), got " + number_text(pr.lowpass_hz, Significant{6}));
  const double sim_end = pr.motion.end_time() + pr.simulation.after_motion_s;
  std::size_t total = 0;
  for (std::size_t c = 0; c < pr.measured.size(); ++c) {
    const MeasuredChannel& m = pr.measured[c];
    const std::string p = "measured[" + std::to_string(c) + "]";
    require(m.channel == Channel::PointAcceleration || m.channel == Channel::X || m.channel == Channel::Theta,
            p + ".channel: only point_acceleration, x and theta can be calibrated against");
    require(m.time_s.size() == m.values.size(), p + ": " + std::to_string(m.values.size()) + " values but " +
                                                    std::to_string(m.time_s.size()) + " times; they must have the same length");
    require(m.time_s.size() >= 2, p + ": needs at least 2 samples");
    for (std::size_t i = 0; i < m.time_s.size(); ++i) {
      require(std::isfinite(m.time_s[i]), p + ".time[" + std::to_string(i) + "]: not a finite number");
      require(std::isfinite(m.values[i]), p + ".values[" + std::to_string(i) + "]: not a finite number (NaN or inf)");
      // (not through require(): its message would read time_s[i - 1] even for i == 0)
      if (i > 0 && !(m.time_s[i] > m.time_s[i - 1])) {
        throw std::invalid_argument(p + ".time[" + std::to_string(i) + "]: times must be strictly increasing (" +
                                    number_text(m.time_s[i - 1], Significant{6}) + " then " + number_text(m.time_s[i], Significant{6}) + ")");
      }
    }
    require(calibration_ranges::kChannelWeight.contains(m.weight), p + ".weight: must be > 0, got " + number_text(m.weight, Significant{6}));
    require(std::isfinite(m.point.x_m) && std::isfinite(m.point.y_m), p + ".point: must be finite");
    std::size_t in_window = 0, in_span = 0;
    for (double t : m.time_s) {
      if (t >= pr.window_start_s && t <= pr.window_end_s) {
        ++in_window;
        if (t >= pr.motion.start_time() && t <= sim_end) ++in_span;
      }
    }
    require(in_window >= 2, p + ": fewer than 2 samples inside the window");
    require(in_span >= 2, p + ": its samples in the window lie outside the simulated span [" + number_text(pr.motion.start_time(), Significant{6}) +
                              ", " + number_text(sim_end, Significant{6}) + "] s; measured and base-motion time bases do not overlap");
    total += in_window;
    if (pr.lowpass_hz > 0) {
      double dt = 0;
      require(uniform_step(m.time_s, dt), p + ".time: a low-pass filter needs uniformly spaced samples");
      require(pr.lowpass_hz < 0.5 / dt, "filter.lowpass_hz: " + number_text(pr.lowpass_hz, Significant{6}) + " Hz is not below the Nyquist frequency " +
                                            number_text(0.5 / dt, Significant{6}) + " Hz of " + p);
    }
  }
  require(total > pr.free.size(), "measured: " + std::to_string(total) + " samples in the window cannot determine " +
                                      std::to_string(pr.free.size()) + " parameters");
}

std::vector<double> butterworth_lowpass(const std::vector<double>& x, double dt_s, double cutoff_hz) {
  require(dt_s > 0 && cutoff_hz > 0, "butterworth_lowpass: dt and cutoff must be > 0");
  require(cutoff_hz < 0.5 / dt_s, "butterworth_lowpass: cutoff " + number_text(cutoff_hz, Significant{6}) + " Hz is not below Nyquist " + number_text(0.5 / dt_s, Significant{6}));
  if (x.empty()) return {};
  // Bilinear transform of H(s) = 1 / (s^2 + sqrt2 s + 1) with the cutoff prewarped.
  const double k = std::tan(std::numbers::pi * cutoff_hz * dt_s);
  const double norm = 1.0 / (1.0 + std::numbers::sqrt2 * k + k * k);
  const double b0 = k * k * norm, b1 = 2.0 * b0, b2 = b0;
  const double a1 = 2.0 * (k * k - 1.0) * norm, a2 = (1.0 - std::numbers::sqrt2 * k + k * k) * norm;
  const auto pass = [&](std::vector<double>& v) {
    double x1 = v.front(), x2 = v.front(), y1 = v.front(), y2 = v.front();  // steady state
    for (double& s : v) {
      const double y = b0 * s + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
      x2 = x1;
      x1 = s;
      y2 = y1;
      y1 = y;
      s = y;
    }
  };
  std::vector<double> y = x;
  pass(y);
  std::reverse(y.begin(), y.end());
  pass(y);
  std::reverse(y.begin(), y.end());
  return y;
}

namespace detail {

ResidualModel::ResidualModel(const CalibrationProblem& problem, const CalibrationOptions& options) : problem_(problem) {
  sim_options_ = problem.simulation;
  sim_options_.points.clear();
  sim_options_.histories.clear();
  sim_options_.record_events = false;
  sim_options_.stop_at_first_uplift = false;
  double min_dt = std::numeric_limits<double>::infinity();
  for (const MeasuredChannel& m : problem.measured) {
    for (std::size_t i = 1; i < m.time_s.size(); ++i) min_dt = std::min(min_dt, m.time_s[i] - m.time_s[i - 1]);
  }
  sim_options_.history_dt_s = min_dt / options.oversample;

  for (const MeasuredChannel& m : problem.measured) {
    ChannelData c;
    c.time_s = m.time_s;
    c.measured = m.values;
    if (problem.lowpass_hz > 0) {
      c.dt_s = (m.time_s.back() - m.time_s.front()) / static_cast<double>(m.time_s.size() - 1);
      c.measured = butterworth_lowpass(m.values, c.dt_s, problem.lowpass_hz);
    }
    c.first = static_cast<std::size_t>(std::lower_bound(c.time_s.begin(), c.time_s.end(), problem.window_start_s) - c.time_s.begin());
    c.last = static_cast<std::size_t>(std::upper_bound(c.time_s.begin(), c.time_s.end(), problem.window_end_s) - c.time_s.begin());
    double ss = 0.0;
    for (std::size_t i = c.first; i < c.last; ++i) ss += c.measured[i] * c.measured[i];
    const double rms = std::sqrt(ss / static_cast<double>(c.last - c.first));
    c.scale = rms > 0 ? rms : 1.0;
    c.sqrt_weight = std::sqrt(m.weight);
    c.average = m.interval_average.value_or(m.channel == Channel::PointAcceleration);
    if (c.average) {
      // Sample i stands for [midpoint to i-1, midpoint to i+1]; the ends mirror their one step.
      const std::size_t ns = c.time_s.size();
      for (std::size_t i = 0; i < ns; ++i) {
        const double left = i > 0 ? c.time_s[i] - c.time_s[i - 1] : c.time_s[1] - c.time_s[0];
        const double right = i + 1 < ns ? c.time_s[i + 1] - c.time_s[i] : left;
        c.lo_s.push_back(c.time_s[i] - 0.5 * left);
        c.hi_s.push_back(c.time_s[i] + 0.5 * right);
      }
    }
    data_norm_ += m.weight * ss / (c.scale * c.scale);
    residual_count_ += c.last - c.first;
    // Histories are requested per channel (duplicates are harmless and keep the mapping simple).
    HistoryRequest req{m.channel, -1};
    if (m.channel == Channel::PointAcceleration) {
      sim_options_.points.push_back(m.point);
      req.point = static_cast<int>(sim_options_.points.size() - 1);
      sim_options_.points.back().name = "p" + std::to_string(req.point);
    }
    sim_options_.histories.push_back(req);
    c.history_column = static_cast<int>(sim_options_.histories.size());  // column 0 is t
    channels_.push_back(std::move(c));
  }
  data_norm_ = std::sqrt(data_norm_);
  for (const FreeParameter& f : problem.free) {
    lower_.push_back(f.lower);
    upper_.push_back(f.upper);
  }
  fd_step_ = options.fd_relative_step > 0 ? options.fd_relative_step : std::cbrt(std::max(problem.simulation.rtol, 1e-15));
}

int ResidualModel::index_of(CalibrationParameter which) const {
  for (std::size_t j = 0; j < problem_.free.size(); ++j) {
    if (problem_.free[j].parameter == which) return static_cast<int>(j);
  }
  return -1;
}

Surface ResidualModel::surface_at(const std::vector<double>& p) const {
  Surface s = problem_.surface;
  for (std::size_t j = 0; j < p.size(); ++j) {
    const double v = std::clamp(p[j], lower_[j], upper_[j]);
    switch (problem_.free[j].parameter) {
      case CalibrationParameter::MuK: s.mu_k = v; break;
      case CalibrationParameter::MuS: s.mu_s = v; break;
      case CalibrationParameter::Restitution: s.restitution = v; break;
      case CalibrationParameter::TimeShift: break;
    }
  }
  // Ipopt keeps mu_k <= mu_s only up to its constraint tolerance when both are free.
  if (s.mu_k && *s.mu_k > s.mu_s) s.mu_k = s.mu_s;
  return s;
}

double ResidualModel::time_shift_at(const std::vector<double>& p) const {
  const int j = index_of(CalibrationParameter::TimeShift);
  return j < 0 ? 0.0 : std::clamp(p[static_cast<std::size_t>(j)], lower_[static_cast<std::size_t>(j)],
                                  upper_[static_cast<std::size_t>(j)]);
}

std::optional<std::vector<std::vector<double>>> ResidualModel::simulate_channels(const std::vector<double>& p) const {
  ++simulations_;
  SimulationResult r;
  try {
    r = simulate(problem_.body, surface_at(p), problem_.motion, sim_options_);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (r.termination == Termination::NumericalFailure || r.history.columns.empty() || r.history.columns[0].size() < 2) {
    return std::nullopt;
  }
  const double shift = time_shift_at(p);
  const std::vector<double>& t = r.history.columns[0];
  std::vector<std::vector<double>> out;
  for (const ChannelData& c : channels_) {
    const std::vector<double>& v = r.history.columns[static_cast<std::size_t>(c.history_column)];
    std::vector<double> s(c.time_s.size());
    // A measured sample stamped t shows the response at t - shift on the base clock.
    if (c.average) {
      std::vector<double> cum(t.size(), 0.0);
      for (std::size_t k = 1; k < t.size(); ++k) cum[k] = cum[k - 1] + 0.5 * (t[k] - t[k - 1]) * (v[k] + v[k - 1]);
      for (std::size_t i = 0; i < s.size(); ++i) {
        const double a = c.lo_s[i] - shift, b = c.hi_s[i] - shift;
        s[i] = (integral_to(t, v, cum, b) - integral_to(t, v, cum, a)) / (b - a);
      }
    } else {
      for (std::size_t i = 0; i < s.size(); ++i) s[i] = interpolate(t, v, c.time_s[i] - shift);
    }
    if (problem_.lowpass_hz > 0) s = butterworth_lowpass(s, c.dt_s, problem_.lowpass_hz);
    out.push_back(std::move(s));
  }
  return out;
}

std::optional<std::vector<double>> ResidualModel::residuals(const std::vector<double>& p) const {
  const auto sim = simulate_channels(p);
  if (!sim) return std::nullopt;
  std::vector<double> r;
  r.reserve(residual_count_);
  for (std::size_t k = 0; k < channels_.size(); ++k) {
    const ChannelData& c = channels_[k];
    for (std::size_t i = c.first; i < c.last; ++i) r.push_back(c.sqrt_weight * ((*sim)[k][i] - c.measured[i]) / c.scale);
  }
  return r;
}

std::optional<std::vector<std::vector<double>>> ResidualModel::jacobian(const std::vector<double>& p) const {
  std::vector<std::vector<double>> jac(p.size());
  for (std::size_t j = 0; j < p.size(); ++j) {
    const double h = fd_step_ * std::max(std::abs(p[j]), upper_[j] - lower_[j]);
    // Central where the stencil fits inside the bounds, one-sided at a bound (the simulator
    // rejects e > 1, mu_k > mu_s, ...).
    double lo = p[j] - h, hi = p[j] + h;
    if (hi > upper_[j]) {
      hi = p[j];
      lo = p[j] - h;
    } else if (lo < lower_[j]) {
      lo = p[j];
      hi = p[j] + h;
    }
    std::vector<double> a = p, b = p;
    a[j] = lo;
    b[j] = hi;
    const auto ra = residuals(a);
    const auto rb = residuals(b);
    if (!ra || !rb) return std::nullopt;
    jac[j].resize(residual_count_);
    for (std::size_t i = 0; i < residual_count_; ++i) jac[j][i] = ((*rb)[i] - (*ra)[i]) / (hi - lo);
  }
  return jac;
}

std::optional<std::vector<ChannelFit>> ResidualModel::channel_fits(const std::vector<double>& p) const {
  const auto sim = simulate_channels(p);
  if (!sim) return std::nullopt;
  std::vector<ChannelFit> fits;
  for (std::size_t k = 0; k < channels_.size(); ++k) {
    const ChannelData& c = channels_[k];
    ChannelFit f;
    f.name = problem_.measured[k].name;
    f.channel = problem_.measured[k].channel;
    f.samples = c.last - c.first;
    double ss = 0.0, sm = 0.0;
    for (std::size_t i = c.first; i < c.last; ++i) {
      f.time_s.push_back(c.time_s[i]);
      f.measured.push_back(c.measured[i]);
      f.simulated.push_back((*sim)[k][i]);
      ss += ((*sim)[k][i] - c.measured[i]) * ((*sim)[k][i] - c.measured[i]);
      sm += c.measured[i] * c.measured[i];
    }
    f.rms_residual = std::sqrt(ss / static_cast<double>(f.samples));
    f.normalised_misfit = sm > 0 ? std::sqrt(ss / sm) : NAN;
    fits.push_back(std::move(f));
  }
  return fits;
}

}  // namespace detail

CalibrationResult calibrate(const CalibrationProblem& problem, const CalibrationOptions& options) {
  validate(problem);
  validate(options);
  const detail::ResidualModel model(problem, options);
  const std::size_t n = model.parameters();

  CalibrationResult out;
  out.fd_relative_step = model.fd_relative_step();
  out.residuals = model.residual_count();

  // Multi-start: the given start first, then Halton points in the interior of the box.
  static constexpr int kPrimes[] = {2, 3, 5, 7, 11, 13};
  std::vector<std::vector<double>> starts;
  std::vector<double> s0;
  for (const FreeParameter& f : problem.free) s0.push_back(f.start);
  starts.push_back(s0);
  const auto halton_point = [&](int k) {
    std::vector<double> s(n);
    for (std::size_t j = 0; j < n; ++j) {
      const double u = halton(k, kPrimes[j % 6]);
      s[j] = model.lower()[j] + (0.02 + 0.96 * u) * (model.upper()[j] - model.lower()[j]);
    }
    const int ik = model.index_of(CalibrationParameter::MuK), is = model.index_of(CalibrationParameter::MuS);
    if (ik >= 0 && is >= 0) s[static_cast<std::size_t>(ik)] = std::min(s[static_cast<std::size_t>(ik)], s[static_cast<std::size_t>(is)]);
    return s;
  };
  const auto report = [&options](const char* stage, double fraction) {
    if (options.progress) options.progress(stage, fraction);
  };
  std::vector<std::pair<double, std::vector<double>>> candidates;
  const int scan = std::max(options.prescan_points, options.multi_starts - 1);
  for (int k = 1; k <= scan; ++k) {
    std::vector<double> s = halton_point(k);
    double c = static_cast<double>(k);  // without a prescan: keep the Halton order
    if (options.prescan_points > 0) {
      const auto r = model.residuals(s);
      c = INFINITY;
      if (r) {
        c = 0.0;
        for (double v : *r) c += v * v;
      }
    }
    candidates.emplace_back(c, std::move(s));
    if (options.prescan_points > 0) report("prescan", static_cast<double>(k) / scan);
  }
  std::stable_sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (int k = 0; k + 1 < options.multi_starts; ++k) starts.push_back(candidates[static_cast<std::size_t>(k)].second);

  std::optional<detail::LocalFit> best;
  for (const auto& s : starts) {
    detail::LocalFit fit = detail::solve_local(model, s, options);
    out.starts.push_back({s, fit.x, fit.cost, fit.iterations, fit.status});
    report("fit", 1.0);
    if (fit.usable && (!best || fit.cost < best->cost)) best = fit;
  }
  if (!best) {
    out.termination = CalibrationTermination::Failed;
    out.message = "no start gave a finite misfit (every local fit failed; see starts)";
    out.simulations = model.simulations();
    return out;
  }
  const std::vector<double>& x = best->x;
  report("uncertainty", 0.0);
  const auto r = model.residuals(x);
  const auto jac = model.jacobian(x);
  const auto fits = model.channel_fits(x);
  if (!r || !jac || !fits) {
    out.termination = CalibrationTermination::Failed;
    out.message = "the simulation failed at the optimum while computing the Jacobian";
    out.simulations = model.simulations();
    return out;
  }
  report("uncertainty", 1.0);
  double cost = 0.0;
  for (double v : *r) cost += v * v;
  const double N = static_cast<double>(r->size());
  out.cost = cost;
  out.residual_rms = std::sqrt(cost / N);
  out.normalised_misfit = std::sqrt(cost / std::max(model.scaled_data_sum_squares(), 1e-300));
  out.channels = *fits;
  out.fitted_surface = model.surface_at(x);
  out.time_shift_s = model.time_shift_at(x);
  out.mu_k_over_mu_s = out.fitted_surface.mu_s > 0
                           ? std::optional<double>(kinetic_friction(out.fitted_surface) / out.fitted_surface.mu_s)
                           : std::nullopt;

  // Identifiability, step 1: a (near) zero Jacobian column means the data do not depend on it.
  out.parameters.resize(n);
  std::vector<std::size_t> active;
  for (std::size_t j = 0; j < n; ++j) {
    ParameterEstimate& e = out.parameters[j];
    const FreeParameter& f = problem.free[j];
    e.parameter = f.parameter;
    e.lower = f.lower;
    e.upper = f.upper;
    e.start = f.start;
    e.value_used = std::clamp(x[j], f.lower, f.upper);
    double cn = 0.0;
    for (double v : (*jac)[j]) cn += v * v;
    e.sensitivity = std::sqrt(cn) * (f.upper - f.lower) / std::max(model.scaled_data_norm(), 1e-300);
    if (e.sensitivity <= options.identifiability_tol) {
      e.note = "the measured channels do not depend on it (sensitivity " + number_text(e.sensitivity, Significant{6}) + " <= " +
               number_text(options.identifiability_tol, Significant{6}) + ")";
      if (f.parameter == CalibrationParameter::Restitution) e.note += "; e only acts at rocking impacts and this test has none";
    } else {
      active.push_back(j);
    }
  }
  // Covariance of the active parameters: s^2 (J^T J)^-1 with s^2 = cost / (N - p), through the
  // eigen-decomposition so that an (almost) singular J^T J flags the parameters it cannot fix.
  const std::size_t na = active.size();
  out.residual_variance = N > static_cast<double>(na) ? cost / (N - static_cast<double>(na)) : NAN;
  std::vector<std::vector<double>> cov(n, std::vector<double>(n, NAN));
  if (na > 0) {
    Eigen::MatrixXd j_active(r->size(), na);
    for (std::size_t a = 0; a < na; ++a)
      for (std::size_t i = 0; i < r->size(); ++i) j_active(Eigen::Index(i), Eigen::Index(a)) = (*jac)[active[a]][i];
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(j_active.transpose() * j_active);
    const Eigen::VectorXd& lambda = eigen.eigenvalues();
    const Eigen::MatrixXd& v = eigen.eigenvectors();
    const double lmax = lambda.maxCoeff();
    std::vector<bool> degenerate(na, false);
    for (std::size_t a = 0; a < na; ++a)
      for (std::size_t b = 0; b < na; ++b) {
        double c = 0.0;
        for (std::size_t k = 0; k < na; ++k) {
          const auto ia = Eigen::Index(a), ib = Eigen::Index(b), ik = Eigen::Index(k);
          if (lambda[ik] > 1e-12 * lmax) {
            c += v(ia, ik) * v(ib, ik) / lambda[ik];
          } else if (std::abs(v(ia, ik)) > 1e-3) {
            degenerate[a] = true;  // part of a combination the data cannot resolve
          }
        }
        cov[active[a]][active[b]] = out.residual_variance * c;
      }
    for (std::size_t a = 0; a < na; ++a) {
      ParameterEstimate& e = out.parameters[active[a]];
      const double var = cov[active[a]][active[a]];
      e.standard_error = degenerate[a] ? INFINITY : std::sqrt(std::max(var, 0.0));
      // Step 2: an error bar wider than the whole bound range says nothing about the value.
      if (!(e.standard_error <= e.upper - e.lower)) {
        e.note = degenerate[a] ? "J^T J is singular in its direction (correlated with another parameter)"
                               : "its standard error " + number_text(e.standard_error, Significant{6}) + " exceeds the bound range " + number_text(e.upper - e.lower, Significant{6});
      } else {
        e.identifiable = true;
        e.estimate = e.value_used;
      }
    }
  }
  out.correlation.assign(n, std::vector<double>(n, NAN));
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = 0; b < n; ++b) {
      if (!out.parameters[a].identifiable || !out.parameters[b].identifiable) continue;
      const double d = std::sqrt(cov[a][a] * cov[b][b]);
      out.correlation[a][b] = a == b ? 1.0 : (d > 0 ? cov[a][b] / d : 0.0);
    }
  }
  for (ParameterEstimate& e : out.parameters) {
    if (!e.identifiable) {
      e.standard_error = NAN;
      continue;
    }
    const double tol = 1e-6 * (e.upper - e.lower);
    e.at_bound = *e.estimate - e.lower <= tol || e.upper - *e.estimate <= tol;
    if (e.at_bound) e.note = "at a bound: the standard error assumes an interior optimum; widen the bounds";
  }

  out.termination = best->converged ? CalibrationTermination::Converged : CalibrationTermination::NotConverged;
  out.message = "best of " + std::to_string(starts.size()) + " start(s): " + best->status + ", " +
                std::to_string(best->iterations) + " iterations, residual RMS " +
                number_text(out.residual_rms, Significant{6}) + ", normalised misfit " +
                number_text(out.normalised_misfit, Significant{6});
  out.simulations = model.simulations();
  return out;
}

}  // namespace plinth
