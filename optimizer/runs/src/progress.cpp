#include "plinth/runs/progress.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <unistd.h>

namespace plinth {

ProgressOptions stderr_progress(std::string command, bool enabled) {
  ProgressOptions o;
  o.command = std::move(command);
  o.enabled = enabled;
  o.terminal = isatty(STDERR_FILENO) != 0;
  return o;
}

std::string eta_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  if (seconds >= 100 * 3600.0) return ">99 h";  // also keeps lround in range
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%02ld:%02ld", s / 60, s % 60);
  return buf;
}

ProgressReporter::ProgressReporter(std::vector<ProgressStage> plan, ProgressOptions options)
    : plan_(std::move(plan)), o_(std::move(options)) {
  if (!o_.clock) {
    o_.clock = [] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    };
  }
  if (!o_.write) {
    o_.write = [](const std::string& s) {
      std::fputs(s.c_str(), stderr);
      std::fflush(stderr);
    };
  }
  if (!o_.terminal) o_.min_interval_s = std::max(o_.min_interval_s, 1.0);
  for (auto& s : plan_) {
    s.weight = std::max(s.weight, 0.0);
    s.passes = std::max(s.passes, 1);
    total_weight_ += s.weight;
  }
  start_s_ = o_.clock();
}

ProgressReporter::~ProgressReporter() { finish(); }

void ProgressReporter::update(const std::string& stage, double fraction) { advance(stage, fraction, ""); }

void ProgressReporter::count(const std::string& stage, std::size_t done, std::size_t total) {
  advance(stage, total > 0 ? static_cast<double>(done) / static_cast<double>(total) : 1.0,
          std::to_string(done) + "/" + std::to_string(total));
}

void ProgressReporter::advance(const std::string& stage, double fraction, std::string count_text) {
  if (finished_) return;
  fraction = std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0);
  // The planned stage this report belongs to: the current one or a later one (never back).
  std::size_t found = plan_.size();
  for (std::size_t i = stage_; i < plan_.size(); ++i) {
    if (stage.compare(0, plan_[i].name.size(), plan_[i].name) == 0) {
      found = i;
      break;
    }
  }
  if (found < plan_.size()) {
    if (found != stage_ || !started_) {
      stage_ = found;
      pass_ = 0;
    } else if (fraction < last_fraction_ || (stage != stage_name_ && fraction <= last_fraction_)) {
      ++pass_;  // the stage started its next pass
    }
    started_ = true;
    last_fraction_ = fraction;
    const ProgressStage& s = plan_[stage_];
    double before = 0.0;
    for (std::size_t i = 0; i < stage_; ++i) before += plan_[i].weight;
    const double within = std::min(1.0, (std::min(pass_, s.passes - 1) + fraction) / s.passes);
    if (total_weight_ > 0) overall_ = std::max(overall_, (before + s.weight * within) / total_weight_);
    if (count_text.empty() && s.passes > 1) {
      count_text = std::to_string(std::min(pass_ + 1, s.passes)) + "/" + std::to_string(s.passes);
    }
  }
  stage_name_ = stage;
  count_text_ = std::move(count_text);
  draw(false);
}

std::string ProgressReporter::line() const {
  const double elapsed = o_.clock() - start_s_;
  // The ETA assumes the remaining work goes at the pace so far (weights are estimates).
  const double eta = overall_ > 0.01 ? elapsed * (1 - overall_) / overall_ : NAN;
  char pct[16];
  std::snprintf(pct, sizeof pct, "%3d%%", static_cast<int>(std::floor(100 * overall_)));
  std::string s = o_.command + ": " + stage_name_;
  if (!count_text_.empty()) s += " " + count_text_;
  return s + "  " + pct + " ETA " + eta_text(eta);
}

void ProgressReporter::draw(bool force) {
  if (!o_.enabled) return;
  const double now = o_.clock();
  if (!force && now - start_s_ < o_.delay_s) return;
  if (!force && now - last_draw_s_ < o_.min_interval_s) return;
  last_draw_s_ = now;
  printed_ = true;
  // Padded so that a shorter line overwrites a longer one.
  std::string text = line();
  if (o_.terminal) {
    text.resize(std::max<std::size_t>(text.size(), 60), ' ');
    o_.write("\r" + text);
  } else {
    o_.write(text + "\n");
  }
}

void ProgressReporter::finish() {
  if (finished_) return;
  finished_ = true;
  // A terminal gets its line back; a log already has one line per update.
  if (o_.enabled && printed_ && o_.terminal) o_.write("\r\033[K");
}

}  // namespace plinth
