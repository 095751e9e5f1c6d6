#pragma once
// The progress of a sweep or fragility run (rows done of the rows to run), through the one
// progress reporter every command uses (progress.hpp): "sweep: rows 120/1000  12% ETA 00:41".
// Drawn only when `enabled` (the caller decides: a terminal, or on request). Not thread-safe:
// call tick() from one thread at a time (parallel_for's done callback is serialised).
#include <unistd.h>

#include <cstddef>
#include <string>

#include "progress.hpp"

namespace plinth::cli {

class ProgressBar {
 public:
  ProgressBar(std::size_t total, std::string label, bool enabled = isatty(STDERR_FILENO) != 0)
      : total_(total),
        reporter_({{"rows", 1.0, 1}}, stderr_progress(std::move(label), enabled && total > 0)) {}
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void tick(std::size_t n = 1) {
    done_ += n;
    reporter_.count("rows", done_, total_);
  }
  void finish() { reporter_.finish(); }

 private:
  std::size_t total_, done_ = 0;
  ProgressReporter reporter_;
};

}  // namespace plinth::cli
