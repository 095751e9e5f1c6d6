// One g per run: options.gravity is the g of the dynamics and of every value given
// in g (records, inline motions, generators, the default set, fragility levels, recommend's
// limits and per-motion pga_g), through the binary. With the default 9.80665 nothing moves.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"
#include "test_support.hpp"

namespace plinth::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr double kG0 = 9.80665;  // standard gravity, the default

// Runs `command SPEC args` on `spec` written to a fresh file; the JSON on stdout (null on error).
json run_json(const std::string& command, const json& spec, const std::string& args = "", RunResult* result = nullptr) {
  TempDir dir;
  const fs::path file = dir.write("spec.json", spec.dump());
  const RunResult r = run_plinth(command + " " + quote(file.string()) + " " + args);
  if (result) *result = r;
  EXPECT_EQ(r.code, 0) << r.err;
  return r.code == 0 ? json::parse(r.out) : json();
}

// A block of b/h = 0.25 (0.2 x 0.8 m) with friction enough never to slide (mu_s 1 > b/h), under
// a 0.5 s rectangular pulse of `amplitude` in `units`.
json pulse_spec(double amplitude, const std::string& units, double gravity) {
  return {{"object", {{"shape", "block"}, {"width", 0.2}, {"height", 0.8}, {"mass", 10}}},
          {"surface", {{"mu_s", 1.0}}},
          {"motion", {{"type", "rectangular"}, {"amplitude", amplitude}, {"units", units}, {"duration", 0.5}}},
          {"options", {{"gravity", gravity}, {"stop_at_first_uplift", true}, {"after_motion", 0}}}};
}

TEST(OneGravity, TheUpliftThresholdIsGBOverHWithTheRunsG) {
  // Housner / Shenton: a block at rest on a base accelerating at a uplifts when a > g b/h
  // (friction permitting). In g the threshold is b/h = 0.25 whatever g is; in m/s^2 it is
  // 0.25 g. The 4 % margins are far above the event tolerance. With the motions' "g" converted
  // by 9.80665 under another gravity, 0.26 g at g = 24.8 would stay at rest.
  for (double g : {1.62, 9.80665, 9.81, 24.8}) {
    const std::string at = "g = " + std::to_string(g);
    EXPECT_TRUE(run_json("simulate", pulse_spec(0.24, "g", g))["first_uplift_time"].is_null()) << at;
    EXPECT_FALSE(run_json("simulate", pulse_spec(0.26, "g", g))["first_uplift_time"].is_null()) << at;
    EXPECT_TRUE(run_json("simulate", pulse_spec(0.24 * g, "m/s2", g))["first_uplift_time"].is_null()) << at;
    EXPECT_FALSE(run_json("simulate", pulse_spec(0.26 * g, "m/s2", g))["first_uplift_time"].is_null()) << at;
  }
}

TEST(OneGravity, ASlideUnderAMotionInGScalesWithG) {
  // Sliding only (squat block, mu_s 0.2 below b/h = 1): x'' = -a(t) - mu g sgn(v) with a = k(t) g,
  // so x is proportional to g at the same k(t): slide(9.81) / slide(9.80665) = 9.81 / 9.80665.
  // The closed-form slide between samples and events carries only rounding and the event
  // tolerance: measured 2e-15 (max slide) and 2e-14 (residual) relative; 1e-10 is stated with
  // room, while the old conversion (motion at 9.80665, friction at 9.81) moved the ratio by 3e-4.
  json spec = {{"object", {{"shape", "block"}, {"width", 0.6}, {"height", 0.3}, {"mass", 10}}},
               {"surface", {{"mu_s", 0.2}}},
               {"motion", {{"type", "harmonic"}, {"frequency", 2}, {"acceleration_amplitude", 0.35}, {"units", "g"},
                           {"duration", 3}}},
               {"options", {{"after_motion", 2}}}};
  const json at_g0 = run_json("simulate", spec);
  spec["options"]["gravity"] = 9.81;
  const json at_981 = run_json("simulate", spec);
  ASSERT_EQ(at_g0["first_mode"], "slide");
  ASSERT_EQ(at_g0["max_theta_over_alpha"], 0);
  const double s0 = at_g0["max_abs_slide"].get<double>(), s1 = at_981["max_abs_slide"].get<double>();
  ASSERT_GT(s0, 0.01);
  EXPECT_NEAR(s1 / s0, 9.81 / kG0, 1e-10);
  EXPECT_NEAR(at_981["residual_slide"].get<double>() / at_g0["residual_slide"].get<double>(), 9.81 / kG0, 1e-10);
}

TEST(OneGravity, AnAt2RecordInGConvertsWithTheRunsG) {
  // RSN1633's last value is -0.2599064e-3 g; the history's ground_acceleration row at that
  // sample is the file's value times the run's g (to the 17 digits the CSV carries).
  const auto records = records_dir();
  if (!records) GTEST_SKIP() << "shared records folder not found";
  TempDir dir;
  const json spec = {{"object", {{"shape", "block"}, {"width", 0.2}, {"height", 0.6}, {"mass", 12}}},
                     {"surface", {{"mu_s", 0.3}}},
                     {"motion", {{"type", "record"}, {"path", (*records / "at2/RSN1633_MANJIL_ABBAR--L.AT2").string()}}},
                     {"options", {{"gravity", 9.81}, {"histories", {"ground_acceleration"}}, {"after_motion", 0}}}};
  const fs::path csv = dir.path / "h.csv";
  const RunResult r = run_plinth("simulate " + quote(dir.write("s.json", spec.dump()).string()) + " --histories " +
                                 quote(csv.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream in(read_file(csv));
  std::string line, last;
  while (std::getline(in, line)) last = line;
  EXPECT_NEAR(std::stod(last.substr(last.find(',') + 1)), -0.2599064e-3 * 9.81, 1e-17);
}

TEST(OneGravity, RecommendTakesGravityAndReportsPgaInTheRunsG) {
  // A 0.3 g harmonic under gravity 9.81: pga = 0.3 x 9.81 m/s^2 and pga_g = 0.3, to rounding
  // (1e-12: a product and a quotient of doubles).
  const json spec = {{"object", {{"shape", "block"}, {"width", 0.3}, {"height", 0.6}, {"mass", 20}}},
                     {"clearance", 0.1},
                     {"motions", {{{"type", "harmonic"}, {"frequency", 2}, {"acceleration_amplitude", 0.3},
                                   {"units", "g"}, {"duration", 2}}}},
                     {"options", {{"gravity", 9.81}, {"sensitivity", false}, {"after_motion", 1}}}};
  const json r = run_json("recommend", spec, "--threads 1");
  ASSERT_EQ(r["per_motion"].size(), 1u);
  EXPECT_NEAR(r["per_motion"][0]["pga"].get<double>(), 0.3 * 9.81, 1e-12);
  EXPECT_NEAR(r["per_motion"][0]["pga_g"].get<double>(), 0.3, 1e-12);
  // The demand ratio D = PGA / g of the safeguard criterion is in the run's g as well.
  EXPECT_NEAR(r["per_motion"][0]["demand_ratio"].get<double>(), 0.3, 1e-12);
}

TEST(OneGravity, RecommendSiteChecksAreInTheRunsG) {
  // A 0.3 g harmonic through a floor: the site checks' ground PGA is 0.3 in the run's g, whatever
  // g is (it was divided by standard g: 0.3 x 9.81 / 9.80665 under g = 9.81). 1e-12: rounding.
  for (double g : {9.81, 1.62}) {
    const json spec = {{"object", {{"shape", "block"}, {"width", 0.3}, {"height", 0.6}, {"mass", 20}}},
                       {"clearance", 0.1},
                       {"motions", {{{"type", "harmonic"}, {"frequency", 2}, {"acceleration_amplitude", 0.3},
                                     {"units", "g"}, {"duration", 2},
                                     {"floor", {{"z_over_h", 0.5}, {"building_period", 0.4}}}}}},
                       {"options", {{"gravity", g}, {"sensitivity", false}, {"after_motion", 1}}}};
    const json r = run_json("recommend", spec, "--threads 1");
    ASSERT_EQ(r["site_checks"]["floors"].size(), 1u) << g;
    const json& f = r["site_checks"]["floors"][0];
    EXPECT_NEAR(f["ground_pga_g"].get<double>(), 0.3, 1e-12) << g;
    EXPECT_NEAR(f["floor_pfa_g"].get<double>() / f["ground_pga_g"].get<double>(), f["amplification"].get<double>(), 1e-12)
        << g;
  }
}

TEST(OneGravity, FragilityLevelsInGScaleRecordsInGAlikeUnderAnyG) {
  // Levels in g and a motion in g: the scale factor to each level is level / PGA_g, which must
  // not depend on g (with levels and motion converted by different g's it moved by g / 9.80665,
  // 3e-4 at 9.81). 1e-14 relative: the quotient of two products with g, rounded differently.
  json spec = {{"object", {{"shape", "block"}, {"width", 0.2}, {"height", 0.6}, {"mass", 12}}},
               {"surface", {{"mu_s", 0.5}}},
               {"motions", {{{"type", "harmonic"}, {"frequency", 3}, {"acceleration_amplitude", 0.2}, {"units", "g"},
                             {"duration", 1}}}},
               {"options", {{"after_motion", 1}}},
               {"fragility", {{"measure", "pga"}, {"units", "g"}, {"levels", {0.1, 0.4}}}}};
  TempDir dir;
  std::vector<std::vector<double>> scales;
  for (double g : {kG0, 9.81, 3.7}) {
    spec["options"]["gravity"] = g;
    const fs::path csv = dir.path / "runs.csv";
    fs::remove(csv);
    const RunResult r = run_plinth("fragility " + quote(dir.write("f.json", spec.dump()).string()) + " --runs-csv " +
                                   quote(csv.string()) + " --threads 1 --out-json " + quote((dir.path / "out.json").string()));
    ASSERT_EQ(r.code, 0) << r.err;
    std::istringstream in(read_file(csv));
    std::string header, row, col;
    std::getline(in, header);
    ASSERT_THAT(header, StartsWith("point,level,motion_index,motion,scale,"));
    scales.emplace_back();
    while (std::getline(in, row)) {
      std::istringstream f(row);
      for (int c = 0; c < 5 && std::getline(f, col, ','); ++c) {}
      scales.back().push_back(std::stod(col));
    }
  }
  ASSERT_EQ(scales[0].size(), 2u);
  EXPECT_NEAR(scales[0][1] / scales[0][0], 4.0, 1e-14);  // 0.4 g / 0.1 g
  for (std::size_t g = 1; g < scales.size(); ++g) {
    ASSERT_EQ(scales[g].size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) EXPECT_NEAR(scales[g][i], scales[0][i], 1e-14 * scales[0][i]) << g;
  }
}

TEST(OneGravity, ASweepOverGravityReReadsTheMotionsInG) {
  // motion.pga in m/s^2 follows the point's g; motion.pga_g stays the motion's 0.3.
  const json spec = {{"object", {{"shape", "block"}, {"width", 0.2}, {"height", 0.6}, {"mass", 12}}},
                     {"surface", {{"mu_s", 0.5}}},
                     {"motion", {{"type", "harmonic"}, {"frequency", 2}, {"acceleration_amplitude", 0.3}, {"units", "g"},
                                 {"duration", 1}}},
                     {"sweep", {{"grid", {{"options.gravity", {{"values", {kG0, 5.0}}}}}},
                                {"outputs", {"motion.pga", "motion.pga_g"}}}}};
  const json r = run_json("sweep", spec, "--threads 1");
  ASSERT_EQ(r["rows"].size(), 2u);
  EXPECT_NEAR(r["rows"][0]["outputs"]["motion.pga"].get<double>(), 0.3 * kG0, 1e-12);
  EXPECT_NEAR(r["rows"][1]["outputs"]["motion.pga"].get<double>(), 0.3 * 5.0, 1e-12);
  EXPECT_NEAR(r["rows"][0]["outputs"]["motion.pga_g"].get<double>(), 0.3, 1e-12);
  EXPECT_NEAR(r["rows"][1]["outputs"]["motion.pga_g"].get<double>(), 0.3, 1e-12);
}

TEST(OneGravity, GravityOutsideItsRangeIsRefusedInEverySpecKind) {
  // 9810 is g in mm/s^2, 0.98 would pass; 0 and 1e3 are refused with the key's path.
  RunResult r;
  TempDir dir;
  json sim = pulse_spec(0.1, "g", 9810);
  r = run_plinth("simulate " + quote(dir.write("s.json", sim.dump()).string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, StartsWith("plinth: error: options.gravity: 9810 m/s^2 is outside the accepted range [0.1, 100]"));
  const json rec = {{"object", {{"shape", "block"}, {"width", 0.3}, {"height", 0.6}, {"mass", 20}}},
                    {"clearance", 0.1},
                    {"motions", "default"},
                    {"options", {{"gravity", 0}}}};
  r = run_plinth("recommend " + quote(dir.write("r.json", rec.dump()).string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, StartsWith("plinth: error: options.gravity: "));
}

}  // namespace
}  // namespace plinth::testing
