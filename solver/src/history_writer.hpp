#pragma once
// Histories: one row per output time on the grid t0 + k history_dt, with the channels the
// options request, sent to a HistorySink as they are produced. Nothing runs and nothing is
// allocated when no history is requested.

#include <cstddef>
#include <vector>

#include "dynamics.hpp"
#include "plinth/solver/simulate.hpp"

namespace plinth::detail {

// The sink of simulate() without one of the caller's: the whole History in memory, with its
// columns reserved for the rows the run can produce (at most 10^7 reserved).
class HistoryCollector final : public HistorySink {
 public:
  explicit HistoryCollector(History& history) : history_(history) {}
  void expect_rows(std::size_t rows) { rows_ = rows; }  // before columns()
  void columns(const std::vector<std::string>& names) override;
  void row(std::span<const double> values) override;

 private:
  History& history_;
  std::size_t rows_ = 0;
};

class HistoryWriter {
 public:
  // `sink` may be null: then no history is written whatever the options ask.
  HistoryWriter(const SimulationOptions& options, const GroundMotion& motion, double t_final, HistorySink* sink);
  bool active() const { return sink_ != nullptr; }
  // The next output time; rows before t_end (or up to it, inclusive) are due.
  bool due(double t_end, bool inclusive) const { return next_ < t_end || (inclusive && next_ <= t_end); }
  double next_time() const { return next_; }
  // The row at next_time() from the state there, then the next output time.
  void write(const Model& model, const State& state, Mode mode, const Kinematics& k, const Forcing& f);
  // The rows the run produces at most: the collector's reservation.
  std::size_t expected_rows() const { return expected_rows_; }

 private:
  const SimulationOptions& options_;
  const GroundMotion& motion_;
  HistorySink* sink_ = nullptr;
  double t0_ = 0.0, dt_ = 0.0, next_ = 0.0;
  std::size_t index_ = 0, expected_rows_ = 0;
  std::vector<double> values_;  // one row
};

// The column names of the requested channels, "t" first.
std::vector<std::string> history_names(const SimulationOptions& options);

}  // namespace plinth::detail
