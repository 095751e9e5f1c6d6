#pragma once
// A one-line progress bar on stderr with rate and ETA, drawn only when stderr is a terminal
// (isatty), so that logs and pipes stay quiet. Not thread-safe: call tick() from one thread
// at a time (parallel_for's done callback is serialised).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace plinth::cli {

class ProgressBar {
 public:
  ProgressBar(std::size_t total, std::string label, bool enabled = isatty(STDERR_FILENO) != 0)
      : total_(total), label_(std::move(label)), enabled_(enabled && total > 0), start_(Clock::now()), last_(start_) {}
  ~ProgressBar() { finish(); }
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void tick(std::size_t n = 1) {
    done_ += n;
    const auto now = Clock::now();
    // Redraw at most 10 times a second: a cheap sweep finishes thousands of rows a second.
    if (enabled_ && (now - last_ > std::chrono::milliseconds(100) || done_ == total_)) {
      last_ = now;
      draw(now);
    }
  }
  void finish() {
    if (enabled_ && !finished_) {
      draw(Clock::now());
      std::fputc('\n', stderr);
      finished_ = true;
    }
  }

 private:
  using Clock = std::chrono::steady_clock;
  void draw(Clock::time_point now) {
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0 ? static_cast<double>(done_) / elapsed : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : 0.0;
    const int width = 30;
    const int filled = static_cast<int>(width * static_cast<double>(done_) / static_cast<double>(total_));
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(width, ' ');
    std::fprintf(stderr, "\r%s [%s] %zu/%zu %5.1f%% %.1f/s ETA %02d:%02d ", label_.c_str(), bar.c_str(), done_,
                 total_, 100.0 * static_cast<double>(done_) / static_cast<double>(total_), rate,
                 static_cast<int>(eta) / 60, static_cast<int>(eta) % 60);
    std::fflush(stderr);
  }

  std::size_t total_, done_ = 0;
  std::string label_;
  bool enabled_, finished_ = false;
  Clock::time_point start_, last_;
};

}  // namespace plinth::cli
