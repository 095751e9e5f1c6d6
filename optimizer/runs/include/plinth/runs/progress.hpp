#pragma once
// One progress reporter for every long command (recommend, sweep, fragility, calibrate): a line
// on stderr with the command, the stage, a count, the overall percentage and an ETA, e.g.
//   recommend: sensitivity 3/10   62% ETA 00:07
// The percentage is monotone over the whole run: the run's stages are planned up front with
// weights (their expected share of the work), a stage that reports its fraction from 0 again
// counts as its next pass, and the overall value never goes back. Drawn over itself on a
// terminal; otherwise (on request, e.g. --progress into a log) one line per update, at most one
// a second. Not thread-safe: callers serialise (recommend's callback and parallel_for's done
// callback already are). ProgressBar below is the reporter of a run of rows (sweep, fragility).
#include <unistd.h>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace plinth {

struct ProgressStage {
  std::string name;     // matched as a prefix of the reported stage ("plate" matches "plate 3")
  double weight = 1.0;  // expected share of the run's work (any unit; normalised over the plan)
  int passes = 1;       // times the stage reports 0..1 (e.g. one per sensitivity row)
};

struct ProgressOptions {
  std::string command;          // "recommend"
  bool enabled = false;         // false: nothing is ever written
  bool terminal = false;        // redraw one line with \r; else append lines
  double delay_s = 1.0;         // nothing before this: a quick run stays quiet
  double min_interval_s = 0.1;  // between redraws on a terminal (1 s in a log)
  std::function<double()> clock;                   // seconds; default: steady_clock
  std::function<void(const std::string&)> write;   // default: stderr
};

class ProgressReporter {
 public:
  ProgressReporter(std::vector<ProgressStage> plan, ProgressOptions options);
  ~ProgressReporter();
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;

  // The current pass of `stage` is `fraction` (0..1) done.
  void update(const std::string& stage, double fraction);
  // `done` of `total` items of `stage` (one pass) are done; shown as the count.
  void count(const std::string& stage, std::size_t done, std::size_t total);
  // Ends the line (a terminal gets it cleared; a log keeps the last state).
  void finish();

  double overall() const { return overall_; }  // 0..1, monotone
  std::string line() const;                    // what would be drawn now (without \r)

 private:
  void advance(const std::string& stage, double fraction, std::string count_text);
  void draw(bool force);

  std::vector<ProgressStage> plan_;
  ProgressOptions o_;
  double total_weight_ = 0.0;
  std::size_t stage_ = 0;  // index into plan_
  int pass_ = 0;
  double last_fraction_ = 0.0;
  bool started_ = false;
  double overall_ = 0.0;
  std::string stage_name_, count_text_;
  double start_s_ = 0.0, last_draw_s_ = -1e300;
  bool printed_ = false, finished_ = false;
};

// The options of a command's reporter on stderr: enabled as given, redrawn when stderr is a
// terminal, steady clock.
ProgressOptions stderr_progress(std::string command, bool enabled);

// "MM:SS" (or "H:MM:SS"), "--:--" when not known, ">99 h" beyond.
std::string eta_text(double seconds);

// The progress of a run of rows (rows done of the rows to run), e.g. a sweep's
// "sweep: rows 120/1000  12% ETA 00:41". Drawn only when `enabled` (the caller decides: a
// terminal, or on request). Not thread-safe: call tick() from one thread at a time.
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

}  // namespace plinth
