// `plinth calibrate` end to end through the built binary, and the spec parser's errors.
// Fits are short (a 3 s synthetic record, few starts) so this runs in about a second.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "plinth/spec/calibrate_spec.hpp"
#include "cli_helpers.hpp"
#include "plinth/spec/spec.hpp"

namespace plinth {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using namespace plinth::testing;

const fs::path kExamples = fs::path(PLINTH_SOURCE_DIR) / "examples";

// The example: synthetic top-face accelerometer at mu_k = 0.88 * 0.30 = 0.264, clock offset 8 ms,
// 0.02 g noise (examples/data/calibrate_seed_cp_top.csv).
TEST(CalibrateCli, ExampleRecoversSeedReductionAndWritesReport) {
  TempDir dir;
  const fs::path out = dir.path / "result.json", report = dir.path / "report.html";
  const RunResult r = run_plinth("calibrate '" + (kExamples / "calibrate_seed_cp.json").string() + "' --out '" + out.string() +
                              "' --report '" + report.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());  // --out given: nothing on stdout
  const json j = json::parse(read_file(out));
  EXPECT_EQ(j["termination"], "converged");
  const double mu_k = j["parameters"]["mu_k"]["estimate"], se = j["parameters"]["mu_k"]["standard_error"];
  EXPECT_LT(std::abs(mu_k - 0.264), 3 * se);
  const double tau = j["parameters"]["time_shift"]["estimate"], se_tau = j["parameters"]["time_shift"]["standard_error"];
  EXPECT_LT(std::abs(tau - 0.008), 3 * se_tau);
  EXPECT_NEAR(j["kinetic_reduction"].get<double>(), 0.12, 0.01);  // the seed's 12 %
  EXPECT_EQ(j["channels"][0]["units"], "m/s2");
  const std::string html = read_file(report);
  EXPECT_THAT(html, StartsWith("<!DOCTYPE html>"));
  EXPECT_THAT(html, HasSubstr("<svg"));
  EXPECT_THAT(html, ::testing::Not(HasSubstr("src=\"http")));  // self-contained
  for (const auto& e : fs::directory_iterator(dir.path)) EXPECT_NE(e.path().extension(), ".tmp");
}

TEST(CalibrateCli, NonIdentifiableRestitutionIsNullInJson) {
  TempDir dir;
  json spec = json::parse(read_file(kExamples / "calibrate_seed_cp.json"));
  spec["measured"][0]["path"] = (kExamples / "data" / "calibrate_seed_cp_top.csv").string();
  spec["free"]["e"] = {{"min", 0.5}, {"max", 1.0}, {"start", 0.8}};
  spec["options"]["multi_starts"] = 1;
  dir.write("spec.json", spec.dump());
  const RunResult r = run_plinth("calibrate '" + (dir.path / "spec.json").string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_FALSE(j["parameters"]["e"]["identifiable"].get<bool>());
  EXPECT_TRUE(j["parameters"]["e"]["estimate"].is_null());
  EXPECT_TRUE(j["parameters"]["e"]["standard_error"].is_null());
  EXPECT_TRUE(j["parameters"]["mu_k"]["identifiable"].get<bool>());
}

// Bad specs: exit code 2, one line naming the JSON path, and no output file left behind.
TEST(CalibrateCli, BadSpecsNameThePath) {
  TempDir dir;
  const json base = [] {
    json s = json::parse(read_file(kExamples / "calibrate_seed_cp.json"));
    s["measured"] = json::array({{{"channel", "x"}, {"units", "mm"}, {"time", {0.0, 0.1, 0.2, 0.3}}, {"values", {0, 0.1, 0.2, 0.1}}}});
    s.erase("window");
    return s;
  }();
  struct Case {
    std::string name;
    std::function<void(json&)> edit;
    std::string fragment;
  };
  const std::vector<Case> cases{
      {"length", [](json& s) { s["measured"][0]["values"] = {0, 1, 2}; }, "measured[0].values: 3 values but 4 times"},
      {"nan", [](json& s) { s["measured"][0]["values"][2] = nullptr; }, "measured[0].values[2]"},
      {"start", [](json& s) { s["free"]["mu_k"]["start"] = 0.5; }, "free.mu_k.start: 0.5 is outside the bounds"},
      {"none", [](json& s) { s["free"] = json::object(); }, "free: no free parameter"},
      {"mu_k above mu_s", [](json& s) { s["free"]["mu_k"]["max"] = 0.35; }, "free.mu_k.max"},
      {"order", [](json& s) { s["measured"][0]["time"] = {0.0, 0.2, 0.1, 0.3}; }, "measured[0].time[2]"},
      {"clock", [](json& s) { s["measured"][0]["time"] = {100.0, 100.1, 100.2, 100.3}; }, "do not overlap"},
      {"units", [](json& s) { s["measured"][0].erase("units"); }, "measured[0].units"},
      {"channel", [](json& s) { s["measured"][0]["channel"] = "velocity"; }, "measured[0].channel"},
      {"point", [](json& s) { s["measured"][0]["channel"] = "point_acceleration"; s["measured"][0]["units"] = "g"; }, "measured[0].point"},
      {"unknown", [](json& s) { s["free"]["mu"] = {{"min", 0}, {"max", 1}}; }, "free.mu"},
      {"history option", [](json& s) { s["options"]["histories"] = {"x"}; }, "options.histories"},
      {"file", [](json& s) { s["measured"][0].erase("time"); s["measured"][0].erase("values"); s["measured"][0]["path"] = "nope.csv"; }, "measured[0].path"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    json s = base;
    c.edit(s);
    dir.write("spec.json", s.dump());
    const fs::path out = dir.path / "out.json";
    const RunResult r = run_plinth("calibrate '" + (dir.path / "spec.json").string() + "' --out '" + out.string() + "'");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.fragment));
    EXPECT_THAT(r.err, StartsWith("plinth: error: "));
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(CalibrateSpec, ParsesUnitsPointsAndOptions) {
  json s = json::parse(read_file(kExamples / "calibrate_seed_cp.json"));
  s["measured"].push_back({{"channel", "theta"}, {"units", "deg"}, {"time", {0.0, 0.5, 1.0}}, {"values", {0.0, 1.0, 0.0}},
                           {"weight", 2.0}, {"sampling", "average"}});
  s["filter"] = {{"lowpass_hz", 0.4}};  // below the 1 Hz Nyquist of the theta channel
  s["measured"][1]["time"] = {0.0, 0.5, 1.0};
  const cli::CalibrateSpec spec = cli::parse_calibrate_spec(s, kExamples);
  ASSERT_EQ(spec.problem.measured.size(), 2u);
  const auto& top = spec.problem.measured[0];
  EXPECT_EQ(top.channel, Channel::PointAcceleration);
  EXPECT_DOUBLE_EQ(top.point.y_m, 0.20);  // "top" = the top-face centre, full height
  EXPECT_NEAR(top.values[0], 0.016738 * kStandardGravity, 1e-12);  // g -> m/s^2
  const auto& th = spec.problem.measured[1];
  EXPECT_NEAR(th.values[1], std::numbers::pi / 180, 1e-15);
  EXPECT_EQ(th.weight, 2.0);
  EXPECT_EQ(th.interval_average, std::optional<bool>(true));
  EXPECT_EQ(spec.problem.free.size(), 2u);
  EXPECT_EQ(spec.options.multi_starts, 3);
  EXPECT_EQ(spec.problem.lowpass_hz, 0.4);
  EXPECT_EQ(spec.problem.window_start_s, 0.25);
}

}  // namespace
}  // namespace plinth
