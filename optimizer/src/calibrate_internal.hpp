#pragma once
// Internals of calibrate(): the residual model (simulate, sample, filter, scale) shared by the
// Ipopt back end (calibrate_ipopt.cpp) and the driver (calibrate.cpp). Not installed.

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "plinth/optimizer/calibrate.hpp"

namespace plinth::detail {

// Residuals and their Jacobian as functions of the free-parameter vector p (the order of
// CalibrationProblem::free). Thread-compatible: const methods only count simulations.
class ResidualModel {
 public:
  ResidualModel(const CalibrationProblem& problem, const CalibrationOptions& options);

  std::size_t parameters() const { return problem_.free.size(); }
  std::size_t residual_count() const { return residual_count_; }
  const std::vector<double>& lower() const { return lower_; }
  const std::vector<double>& upper() const { return upper_; }
  double fd_relative_step() const { return fd_step_; }
  int simulations() const { return simulations_.load(); }
  // Index of mu_k / mu_s in p, or -1 when it is not free.
  int index_of(CalibrationParameter which) const;

  // r(p); nullopt when the simulation fails (throws or ends in NumericalFailure).
  std::optional<std::vector<double>> residuals(const std::vector<double>& p) const;
  // Central differences (one-sided at a bound), column-major: jac[j][i] = d r_i / d p_j.
  std::optional<std::vector<std::vector<double>>> jacobian(const std::vector<double>& p) const;

  // The simulated channels (filtered, inside the window) at p, for the report.
  std::optional<std::vector<ChannelFit>> channel_fits(const std::vector<double>& p) const;
  // sqrt(sum_c w_c sum_i (meas_i / s_c)^2): the norm the identifiability rule compares with.
  double scaled_data_norm() const { return data_norm_; }
  double scaled_data_sum_squares() const { return data_norm_ * data_norm_; }

  Surface surface_at(const std::vector<double>& p) const;
  double time_shift_at(const std::vector<double>& p) const;

 private:
  struct ChannelData {
    std::vector<double> time_s;    // all samples of the channel
    std::vector<double> measured;  // filtered when a filter is set
    std::size_t first = 0, last = 0;  // window: samples [first, last)
    double scale = 1.0;            // s_c
    double sqrt_weight = 1.0;
    double dt_s = 0.0;             // uniform step (filter only)
    int history_column = 0;        // column of the solver history
    bool average = false;          // interval averages (MeasuredChannel::interval_average)
    std::vector<double> lo_s, hi_s;  // averaging interval of each sample (average only)
  };

  // The channel's simulated samples on its own full time base (filtered when set).
  std::optional<std::vector<std::vector<double>>> simulate_channels(const std::vector<double>& p) const;

  CalibrationProblem problem_;
  SimulationOptions sim_options_;
  std::vector<ChannelData> channels_;
  std::vector<double> lower_, upper_;
  std::size_t residual_count_ = 0;
  double fd_step_ = 0.0;
  double data_norm_ = 0.0;
  mutable std::atomic<int> simulations_{0};
};

struct LocalFit {
  std::vector<double> x;
  double cost = NAN;  // sum r^2 at x
  int iterations = 0;
  bool converged = false;  // Solve_Succeeded or Solved_To_Acceptable_Level
  bool usable = false;     // finite cost at x
  std::string status;
};

// One Ipopt run from `start` (Gauss-Newton Hessian J^T J, exact in the sense of Ipopt's
// hessian_approximation; a linear constraint mu_k <= mu_s when both are free).
LocalFit solve_local(const ResidualModel& model, const std::vector<double>& start, const CalibrationOptions& options);

}  // namespace plinth::detail
