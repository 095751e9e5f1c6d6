// The record formats end to end through the executable: `plinth motion info` and a
// simulate spec on the CSMIP V2 and GeoNet V2A files of the shared set, with and without a
// component, and an unrecognised file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"
#include "test_support.hpp"

namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using namespace plinth::testing;

TEST(CliRecordFormats, MotionInfoChoosesAComponentOfAV2File) {
  const auto records = records_dir();
  if (!records) GTEST_SKIP() << "no records folder";
  const std::string v2 = quote((*records / "csmip_v2/ce36456p_CE36456.V2").string());
  // MANIFEST.csv: channel 3 (0 DEG) has 3250 points and PGA 0.2613 g (rounded to 4 decimals).
  RunResult r = run_plinth("motion info " + v2 + " --component 3");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j.at("pga_g").get<double>(), 0.2613, 1e-4);
  r = run_plinth("motion info " + v2);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("the file holds 3 components (1: 90 DEG, 2: UP, 3: 0 DEG)"));
  r = run_plinth("motion info " + v2 + " --component 4");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("component 4 does not exist"));
}

TEST(CliRecordFormats, SimulateSpecOnAGeonetComponentAndAnUnrecognisedFile) {
  const auto records = records_dir();
  if (!records) GTEST_SKIP() << "no records folder";
  TempDir dir;
  // A squat block on mu_s 0.3 under the Kaikoura N28W component (PGA 0.99 g): it must slide.
  const std::string spec = R"({"object": {"shape": "block", "width": 1.0, "height": 0.5, "mass": 50},
    "surface": {"mu_s": 0.3},
    "motion": {"type": "record", "path": ")" + (*records / "geonet_v2a/20161113_110259_WTMC_20.V2A").string() +
                           R"(", "component": 1}})";
  RunResult r = run_plinth("simulate " + quote(dir.write("spec.json", spec).string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_GT(nlohmann::json::parse(r.out).at("max_abs_slide").get<double>(), 0.0);

  const std::string bad = R"({"object": {"shape": "block", "width": 1.0, "height": 0.5, "mass": 50},
    "surface": {"mu_s": 0.3}, "motion": {"type": "record", "path": "page.html"}})";
  dir.write("page.html", "<html><body>404</body></html>\n");
  r = run_plinth("simulate " + quote(dir.write("bad.json", bad).string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("motion.path: "));
  EXPECT_THAT(r.err, HasSubstr("unrecognised record format"));
  EXPECT_THAT(r.err, HasSubstr("GeoNet V2A"));
}

}  // namespace
