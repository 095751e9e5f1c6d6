// Site hazard and floor motion end to end through the built binary: the hazard default with no
// files through `plinth recommend` and `plinth simulate`, and `plinth motion spectrum` (CSV,
// SVG, its JSON summary and its errors).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"
#include "plinth/objects/body.hpp"
#include "plinth/objects/design_spectrum.hpp"
#include "test_support.hpp"

namespace plinth {
namespace {

using nlohmann::json;
using namespace plinth::testing;

const char* kHazardDefault = R"({"code": "EC8", "ag_g": 0.25, "ground_type": "C"})";

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> row;
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) row.push_back(f);
    rows.push_back(row);
  }
  return rows;
}

TEST(SiteCli, HazardDefaultRunsThroughRecommendWithNoFiles) {
  TempDir dir;
  const auto spec = dir.write("site.json", std::string(R"({
    "object": {"shape": "block", "width": 0.4, "height": 0.6, "mass": 60},
    "clearance": 0.1,
    "motions": {"site": )") + kHazardDefault + R"(},
    "pad": {"scatter": 0.1},
    "options": {"sensitivity": false}})");
  const RunResult r = run_plinth("recommend " + quote(spec.string()), dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["per_motion"].size(), 7u);
  for (std::size_t i = 0; i < 7; ++i) EXPECT_EQ(j["per_motion"][i]["name"], "site_" + std::to_string(i + 1));
  EXPECT_TRUE(j["feasible"].is_boolean());
}

TEST(SiteCli, SiteOnAFloorRunsThroughSimulate) {
  TempDir dir;
  const auto spec = dir.write("floor.json", std::string(R"({
    "object": {"shape": "block", "width": 0.4, "height": 0.6, "mass": 60},
    "surface": {"mu_s": 0.5},
    "motions": {"site": )") + kHazardDefault + R"(, "floor": {"z_over_h": 0.6, "building_period": 0.5, "modes": 2}}})");
  const RunResult r = run_plinth("simulate " + quote(spec.string()), dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["motions"].size(), 7u);
  EXPECT_EQ(j["motions"][0]["name"], "site_1@floor");
  // motion info reports the floor's code check beside the time history.
  const RunResult info = run_plinth("motion info " + quote(spec.string()), dir.path);
  ASSERT_EQ(info.code, 0) << info.err;
  const json k = json::parse(info.out);
  ASSERT_EQ(k["floors"].size(), 7u);
  const json& f = k["floors"][0];
  EXPECT_DOUBLE_EQ(f["code"]["asce7_16"]["factor"].get<double>(), 1 + 2 * 0.6);
  EXPECT_NEAR(f["floor_pfa_g"].get<double>(), k["motions"][0]["pga_g"].get<double>(), 1e-12);
  EXPECT_NEAR(f["amplification"].get<double>(), f["floor_pfa_g"].get<double>() / f["ground_pga_g"].get<double>(), 1e-12);
  EXPECT_TRUE(k["site"]["passes_90_percent_rule"].get<bool>());
}

// The site's a_g is a spec field like any other, so `plinth sweep` runs an intensity axis in
// terms of the hazard: the records for 0.3 g are 3 times those for 0.1 g (the matching is
// linear in the target), so the PGA column scales by 3 to rounding.
TEST(SiteCli, SweepOverTheSiteDesignAcceleration) {
  TempDir dir;
  const auto spec = dir.write("sweep.json", R"({
    "object": {"shape": "block", "width": 0.3, "height": 0.9, "mass": 50},
    "surface": {"mu_s": 0.5},
    "motions": {"site": {"code": "EC8", "ag_g": 0.1, "ground_type": "C", "records": 1, "iterations": 3}},
    "sweep": {"grid": {"motions.site.ag_g": {"values": [0.1, 0.3]}}, "outputs": ["first_mode", "motion.pga_g"]}})");
  const RunResult r = run_plinth("sweep " + quote(spec.string()) + " --threads 1", dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["rows"].size(), 2u);
  const double low = j["rows"][0]["outputs"]["motion.pga_g"].get<double>();
  const double high = j["rows"][1]["outputs"]["motion.pga_g"].get<double>();
  EXPECT_NEAR(high / low, 3.0, 1e-12);
  EXPECT_EQ(j["rows"][1]["motion"], "site_1");
}

TEST(SiteCli, SpectrumOfASiteSetWritesCsvSvgAndTheCompliance) {
  TempDir dir;
  const auto spec = dir.write("site.json", std::string(R"({"motions": {"site": )") + kHazardDefault + "}}");
  const auto csv = dir.path / "sa.csv", svg = dir.path / "sa.svg";
  const RunResult r = run_plinth("motion spectrum " + quote(spec.string()) + " --csv " + quote(csv.string()) + " --svg " +
                                     quote(svg.string()) + " --points 40",
                                 dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["motions"], 7);
  EXPECT_DOUBLE_EQ(j["t_min"].get<double>(), 0.05);  // the site's band
  EXPECT_TRUE(j["site"]["passes_90_percent_rule"].get<bool>());
  const auto rows = csv_rows(read_file(csv));
  ASSERT_EQ(rows.size(), 41u);
  ASSERT_EQ(rows[0].size(), 1u + 7u + 3u);
  EXPECT_EQ(rows[0][1], "site_1_g");
  EXPECT_EQ(rows[0][8], "mean_g");
  EXPECT_EQ(rows[0][9], "target_g");
  TargetSpectrum t;
  t.ec8 = {0.25 * kStandardGravity, 'C', 1, 1.0, 0.05};
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double T = std::stod(rows[i][0]);
    double mean = 0;
    for (int k = 1; k <= 7; ++k) mean += std::stod(rows[i][k]) / 7;
    // The CSV prints 10 significant digits: 1e-9 relative.
    EXPECT_NEAR(std::stod(rows[i][8]), mean, 1e-9 * mean);
    const double target = target_sa(t, T) / kStandardGravity;
    EXPECT_NEAR(std::stod(rows[i][9]), target, 1e-9 * target) << T;
    EXPECT_NEAR(std::stod(rows[i][10]), 0.9 * target, 1e-9 * target);
    EXPECT_GE(std::stod(rows[i][8]), 0.9 * target) << T;  // the 90 % rule, row by row
  }
  const std::string plot = read_file(svg);
  EXPECT_EQ(plot.rfind("<svg", 0), 0u);
  EXPECT_NE(plot.find("90 % of the target"), std::string::npos);
}

TEST(SiteCli, SpectrumOfARecordGoesToStdout) {
  const auto records = records_dir();
  if (!records) GTEST_SKIP() << "shared records folder not found";
  const RunResult r = run_plinth("motion spectrum " + quote((*records / "at2/RSN763_LOMAP_GIL067.AT2").string()) +
                                 " --t-min 0.01 --t-max 2 --points 30");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = csv_rows(r.out);
  ASSERT_EQ(rows.size(), 31u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"period_s", "RSN763_LOMAP_GIL067_g", "mean_g"}));
  // A 10 ms oscillator follows the 5 ms record closely: Sa is the PGA (0.3585 g, MANIFEST.csv)
  // within a few percent.
  EXPECT_NEAR(std::stod(rows[1][1]), 0.3585, 0.02);
  double peak = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) peak = std::max(peak, std::stod(rows[i][1]));
  EXPECT_GT(peak, 2.0 * 0.3585);  // a firm-site record's spectrum peaks well above its PGA
}

TEST(SiteCli, SpectrumErrorsExitTwoWithTheCulprit) {
  TempDir dir;
  const auto spec = dir.write("bad.json", R"({"motions": {"site": {"code": "EC8", "ag_g": 0.25, "ground_type": "Z"}}})");
  RunResult r = run_plinth("motion spectrum " + quote(spec.string()), dir.path);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("plinth: error: motions.site.ground_type: "), std::string::npos) << r.err;
  const auto ok = dir.write("ok.json", R"({"motion": {"type": "harmonic", "frequency": 2, "acceleration_amplitude": 0.1,
      "units": "g", "duration": 4}})");
  r = run_plinth("motion spectrum " + quote(ok.string()) + " --t-min 0", dir.path);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("plinth: error: --t-min: "), std::string::npos) << r.err;
  r = run_plinth("motion spectrum " + quote(ok.string()) + " --damping 1.5", dir.path);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("plinth: error: --damping: "), std::string::npos) << r.err;
}

}  // namespace
}  // namespace plinth
