// The one progress reporter (cli/src/progress.hpp) with a fake clock: a monotone percentage
// across stages and their passes (recommend's sensitivity rows restart at 0 each), the stage
// name and count in the line, an ETA from the pace so far, quiet before the delay, and the
// sweep/fragility bar drawn through the same reporter.
#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

#include "cmd_recommend.hpp"
#include "plinth/runs/progress.hpp"

namespace plinth::cli {
namespace {

struct FakeRun {
  double now = 0.0;
  std::vector<std::string> written;
  ProgressOptions options(bool terminal = false) {
    ProgressOptions o;
    o.command = "recommend";
    o.enabled = true;
    o.terminal = terminal;
    o.delay_s = 0.0;
    o.min_interval_s = 0.0;
    o.clock = [this] { return now; };
    o.write = [this](const std::string& s) { written.push_back(s); };
    return o;
  }
};

TEST(Progress, PercentageIsMonotoneAcrossStagesAndRestartingPasses) {
  FakeRun run;
  // recommend's plan for a spec with sensitivity and curves (no base plate).
  RecommendSpec spec;
  spec.options.sensitivity = true;
  spec.options.curve_points = 25;
  ProgressReporter p(recommend_progress_plan(spec), run.options());
  // The order recommend() reports in: bounds over 4 motions, confirm, 10 sensitivity rows that
  // each count their motions from 1/4 again, then the curves.
  std::vector<std::pair<std::string, double>> calls;
  for (int i = 1; i <= 4; ++i) calls.emplace_back("bounds", i / 4.0);
  calls.emplace_back("confirm", 0.0);
  for (int row = 0; row < 10; ++row)
    for (int i = 1; i <= 4; ++i) calls.emplace_back("sensitivity", i / 4.0);
  for (int i = 1; i <= 8; ++i) calls.emplace_back("curves", i / 8.0);
  double last = 0.0;
  int drops = 0;
  for (const auto& [stage, f] : calls) {
    run.now += 1.0;
    p.update(stage, f);
    drops += p.overall() < last ? 1 : 0;
    last = p.overall();
  }
  EXPECT_EQ(drops, 0);
  EXPECT_DOUBLE_EQ(p.overall(), 1.0);  // the last stage's last pass is done: the whole run
  // Every line went out (delay 0, interval 0), one per update in a log, each with its stage.
  ASSERT_EQ(run.written.size(), calls.size());
  EXPECT_NE(run.written[4].find("recommend: confirm"), std::string::npos) << run.written[4];
  // The third sensitivity row, second motion: "sensitivity 3/10".
  const std::string row3 = run.written[5 + 2 * 4 + 1];
  EXPECT_NE(row3.find("recommend: sensitivity 3/10"), std::string::npos) << row3;
  // Percentages parsed back from the lines are monotone too.
  const std::regex pct("([0-9]+)% ETA");
  int prev = -1;
  for (const std::string& line : run.written) {
    std::smatch m;
    ASSERT_TRUE(std::regex_search(line, m, pct)) << line;
    const int v = std::stoi(m[1]);
    EXPECT_GE(v, prev) << line;
    prev = v;
  }
  EXPECT_EQ(prev, 100);
}

TEST(Progress, EtaFollowsThePaceAndUnknownStagesNeverMoveItBack) {
  FakeRun run;
  ProgressReporter p({{"a", 1.0, 1}, {"b", 1.0, 1}}, run.options());
  run.now = 10.0;
  p.update("a", 1.0);  // half the planned work in 10 s: 10 s to go
  EXPECT_DOUBLE_EQ(p.overall(), 0.5);
  EXPECT_NE(p.line().find("50% ETA 00:10"), std::string::npos) << p.line();
  p.update("unplanned", 0.0);  // shown, but the percentage stays
  EXPECT_DOUBLE_EQ(p.overall(), 0.5);
  EXPECT_NE(p.line().find("recommend: unplanned"), std::string::npos);
  p.update("a", 0.1);  // an earlier stage cannot pull it back either
  EXPECT_GE(p.overall(), 0.5);
  p.count("b", 3, 4);
  EXPECT_DOUBLE_EQ(p.overall(), 0.875);
  EXPECT_NE(p.line().find("recommend: b 3/4"), std::string::npos) << p.line();
}

TEST(Progress, QuietBeforeTheDelayAndWhenDisabledAndClearsATerminalLine) {
  FakeRun run;
  ProgressOptions o = run.options(/*terminal=*/true);
  o.delay_s = 1.0;
  {
    ProgressReporter p({{"bounds", 1.0, 1}}, o);
    run.now = 0.5;
    p.update("bounds", 0.5);
    EXPECT_TRUE(run.written.empty());  // a quick run stays quiet
    run.now = 2.0;
    p.update("bounds", 0.75);
    ASSERT_EQ(run.written.size(), 1u);
    EXPECT_EQ(run.written[0].rfind("\rrecommend: bounds", 0), 0u) << run.written[0];
  }
  ASSERT_EQ(run.written.size(), 2u);
  EXPECT_EQ(run.written[1], "\r\033[K");  // the terminal gets its line back

  FakeRun off;
  ProgressOptions q = off.options();
  q.enabled = false;
  {
    ProgressReporter p({{"bounds", 1.0, 1}}, q);
    off.now = 5.0;
    p.update("bounds", 1.0);
  }
  EXPECT_TRUE(off.written.empty());
}

TEST(Progress, EtaText) {
  EXPECT_EQ(eta_text(0), "00:00");
  EXPECT_EQ(eta_text(61.4), "01:01");
  EXPECT_EQ(eta_text(3725), "1:02:05");
  EXPECT_EQ(eta_text(NAN), "--:--");
  EXPECT_EQ(eta_text(1e30), ">99 h");
}

}  // namespace
}  // namespace plinth::cli
