// `plinth calibrate` progress: calibrate() reports its stages through
// CalibrationOptions::progress, and the one reporter (progress.hpp) turns them into a monotone
// percentage with the stage, its count and an ETA; `--progress` draws it when stderr is not a
// terminal, and changes no output byte.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "plinth/spec/calibrate_spec.hpp"
#include "cli_helpers.hpp"
#include "cmd_calibrate.hpp"
#include "plinth/runs/progress.hpp"

namespace plinth {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using namespace plinth::testing;

const fs::path kExample = kSource / "examples" / "calibrate_seed_cp.json";

TEST(CalibrateProgress, StagesArriveInOrderAndTheReporterStaysMonotone) {
  cli::CalibrateSpec spec = cli::load_calibrate_spec(kExample);
  spec.options.multi_starts = 2;
  spec.options.prescan_points = 6;
  std::vector<std::pair<std::string, double>> calls;
  spec.options.progress = [&calls](const std::string& stage, double f) { calls.emplace_back(stage, f); };
  const CalibrationResult r = calibrate(spec.problem, spec.options);
  ASSERT_NE(r.termination, CalibrationTermination::Failed) << r.message;
  ASSERT_FALSE(calls.empty());

  // The stages in their order, never back: prescan (one call per point), fit, uncertainty.
  const std::vector<std::string> order = {"prescan", "fit", "uncertainty"};
  std::size_t at = 0;
  int prescan = 0, fit_ends = 0;
  for (const auto& [stage, f] : calls) {
    const auto it = std::find(order.begin(), order.end(), stage);
    ASSERT_NE(it, order.end()) << stage;
    const auto index = static_cast<std::size_t>(it - order.begin());
    EXPECT_GE(index, at) << stage << " after " << order[at];
    at = index;
    EXPECT_GE(f, 0.0);
    EXPECT_LE(f, 1.0);
    prescan += stage == "prescan" ? 1 : 0;
    fit_ends += stage == "fit" && f == 1.0 ? 1 : 0;
  }
  EXPECT_EQ(prescan, 6);
  EXPECT_EQ(fit_ends, 2);  // one per start
  EXPECT_EQ(calls.back(), std::make_pair(std::string("uncertainty"), 1.0));

  // Replayed into the reporter with a fake clock: monotone, every line with its stage, the
  // prescan with its count of points, each fit with its start, 100 % at the end.
  double now = 0.0;
  std::vector<std::string> lines;
  ProgressOptions o;
  o.command = "calibrate";
  o.enabled = true;
  o.delay_s = 0.0;
  o.min_interval_s = 0.0;
  o.clock = [&now] { return now; };
  o.write = [&lines](const std::string& s) { lines.push_back(s); };
  ProgressReporter p(cli::calibrate_progress_plan(spec), o);
  const std::size_t scan = 6;
  double last = 0.0;
  for (const auto& [stage, f] : calls) {
    now += 1.0;
    if (stage == "prescan") p.count(stage, static_cast<std::size_t>(std::lround(f * scan)), scan);
    else p.update(stage, f);
    EXPECT_GE(p.overall(), last) << stage << " " << f;
    last = p.overall();
  }
  EXPECT_DOUBLE_EQ(p.overall(), 1.0);
  ASSERT_EQ(lines.size(), calls.size());
  EXPECT_THAT(lines[2], HasSubstr("calibrate: prescan 3/6")) << lines[2];
  bool second_start = false;
  for (const std::string& l : lines) second_start = second_start || l.find("calibrate: fit 2/2") != std::string::npos;
  EXPECT_TRUE(second_start);
  const std::regex pct("([0-9]+)% ETA ([0-9:-]+)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(lines.back(), m, pct)) << lines.back();
  EXPECT_EQ(m[1], "100");
  EXPECT_EQ(m[2], "00:00");  // nothing left
}

// --progress into a file: a line a second after the 1 s delay (required only when the run
// clearly outlasted it: the delay counts from the reporter's start, after the process has started
// and read the spec and records, which under build load took more than the 0.2 s margin once),
// nothing without the flag, and the same JSON either way.
TEST(CalibrateProgress, OnRequestWhenStderrIsNotATerminal) {
  TempDir dir;
  const auto t0 = std::chrono::steady_clock::now();
  RunResult r = run_plinth("calibrate " + quote(kExample.string()) + " --progress --out " + quote((dir.path / "p.json").string()));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(r.code, 0) << r.err;
  if (seconds > 2.5) {
    EXPECT_THAT(r.err, HasSubstr("calibrate: ")) << seconds << " s";
    EXPECT_THAT(r.err, HasSubstr(" ETA ")) << r.err;
  }
  r = run_plinth("calibrate " + quote(kExample.string()) + " --out " + quote((dir.path / "q.json").string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  // The provenance keys carry the date; the rest is the result.
  auto result = [](const std::string& text) {
    nlohmann::json j = nlohmann::json::parse(text);
    j.erase("date");
    return j.dump();
  };
  EXPECT_EQ(result(read_file(dir.path / "p.json")), result(read_file(dir.path / "q.json")));
}

}  // namespace
}  // namespace plinth
