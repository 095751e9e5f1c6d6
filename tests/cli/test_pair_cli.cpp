// Two horizontal components end to end through the built binary: the pair example through
// `plinth recommend` (orientations, axes, the planar warning), the RotD100 spectrum of a pair
// from `plinth motion spectrum`, eq. 3.2 not applied to a harmonic on a floor, fragility levels in
// the site's a_g, and the errors.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"
#include "test_support.hpp"

namespace plinth {
namespace {

using nlohmann::json;
using namespace plinth::testing;
namespace fs = std::filesystem;

TEST(PairCli, PairExampleSweepsBothAxesAndEveryOrientation) {
  if (!records_dir() || !std::filesystem::exists(kSource / "../shared/records/at2/RSN763_LOMAP_GIL067.AT2")) {
    GTEST_SKIP() << "the example reads ../shared/records next to the checkout";
  }
  TempDir dir;
  const RunResult r = run_plinth("recommend " + quote((kSource / "examples/recommend_pair.json").string()), dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_TRUE(j.contains("orientations"));
  EXPECT_EQ(j["orientations"]["psi_deg"].size(), 36u);
  EXPECT_TRUE(j["orientations"]["two_profiles"].get<bool>());
  EXPECT_EQ(j["orientations"]["cases"], 3 * 36 * 2);
  EXPECT_EQ(j["orientations"]["cases"].get<int>(),
            j["orientations"]["screened_at_rest"].get<int>() + j["orientations"]["screened_by_rank"].get<int>() +
                j["orientations"]["simulated"].get<int>() + j["orientations"]["same_as_width"].get<int>());
  ASSERT_EQ(j["per_motion"].size(), 3u);
  for (const auto& m : j["per_motion"]) {
    EXPECT_TRUE(m["axis"] == "width" || m["axis"] == "depth");
    const double psi = m["orientation_deg"].get<double>();
    EXPECT_TRUE(psi >= 0.0 && psi < 180.0);
    // The direction-independent peak is at least the axis's own.
    EXPECT_GE(m["demand_ratio"].get<double>(), m["axis_demand_ratio"].get<double>());
  }
  bool planar = false;
  for (const auto& w : j["warnings"]) planar |= w["code"] == "planar_axes";
  EXPECT_TRUE(planar);
  EXPECT_NE(r.err.find("[planar_axes]"), std::string::npos);
}

// Equal sines in quadrature: RotD100 of the spectrum is the single sine's spectrum (a circular
// orbit at steady state has the amplitude in every direction); the header names the column.
TEST(PairCli, MotionSpectrumWritesTheRotD100OfAPair) {
  TempDir dir;
  const auto spec = dir.write("pair.json", R"({"motion": {"type": "pair", "name": "circle", "components": [
      {"type": "harmonic", "frequency": 2, "acceleration_amplitude": 0.2, "units": "g", "duration": 5},
      {"type": "harmonic", "frequency": 2, "acceleration_amplitude": 0.2, "units": "g", "duration": 5, "phase": 1.5707963267948966}]}})");
  const RunResult r = run_plinth("motion spectrum " + quote(spec.string()) + " --points 5", dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')), "period_s,circle_rotd100_g,mean_g");
  const RunResult info = run_plinth("motion info " + quote(spec.string()), dir.path);
  ASSERT_EQ(info.code, 0) << info.err;
  const json j = json::parse(info.out);
  EXPECT_NEAR(j["rotd100_pga_g"].get<double>(), 0.2, 1e-9);  // samples on the circle: rounding only
}

TEST(PairCli, HarmonicOnAFloorIsNotCheckedByEq32) {
  TempDir dir;
  const auto spec = dir.write("floor.json", R"({
    "object": {"shape": "block", "width": 0.4, "height": 0.6, "mass": 60}, "clearance": 0.1,
    "criterion": "rigid", "limits": {"enlarged_slide_rock": true},
    "motions": [{"type": "harmonic", "frequency": 2, "acceleration_amplitude": 0.1, "units": "g", "duration": 3},
                {"type": "harmonic", "frequency": 2, "acceleration_amplitude": 0.1, "units": "g", "duration": 3,
                 "floor": {"z_over_h": 1, "building_period": 0.3, "tail": 1}}],
    "options": {"sensitivity": false}})");
  const RunResult r = run_plinth("recommend " + quote(spec.string()), dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_TRUE(j["per_motion"][0]["harmonic"].get<bool>());
  EXPECT_FALSE(j["per_motion"][1]["harmonic"].get<bool>());
}

TEST(PairCli, OrientationErrorsNameTheirJsonPath) {
  TempDir dir;
  const std::string head = R"({"object": {"shape": "block", "width": 0.4, "height": 0.6, "mass": 60}, "clearance": 0.1,
      "motion": {"type": "harmonic", "frequency": 2, "acceleration_amplitude": 0.1, "units": "g", "duration": 3}, )";
  auto error_of = [&](const std::string& tail) {
    const auto spec = dir.write("bad.json", head + tail + "}");
    const RunResult r = run_plinth("recommend " + quote(spec.string()), dir.path);
    EXPECT_EQ(r.code, 2) << tail;
    return r.err;
  };
  EXPECT_NE(error_of(R"("orientation": 10, "orientations": {"step": 5})").find("plinth: error: orientation: give"), std::string::npos);
  EXPECT_NE(error_of(R"("orientations": {"step": 0})").find("plinth: error: orientations.step: 0 is outside"), std::string::npos);
  EXPECT_NE(error_of(R"("orientations": {"steps": 5})").find("plinth: error: orientations.steps: unknown key"), std::string::npos);
  EXPECT_NE(error_of(R"("orientation": 10, "pad": {"requirement": 0.5})").find("plinth: error: pad.requirement: a fraction"),
            std::string::npos);
}

// Fragility levels as the site's a_g: each record of the site set is scaled by level / a_g.
TEST(PairCli, FragilityLevelsInTheSitesAg) {
  TempDir dir;
  const auto spec = dir.write("frag.json", R"({
    "object": {"shape": "block", "width": 0.4, "height": 0.6, "mass": 60}, "surface": {"mu_s": 0.5},
    "motions": {"site": {"code": "EC8", "ag_g": 0.25, "ground_type": "C", "records": 2}},
    "fragility": {"measure": "ag", "levels": [0.125, 0.25, 0.5], "units": "g"}})");
  const fs::path out = dir.path / "f.json";
  const RunResult r = run_plinth("fragility " + quote(spec.string()) + " --out-json " + quote(out.string()), dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(read_file(out));
  EXPECT_EQ(j["measure"], "ag");
  ASSERT_EQ(j["runs"].size(), 6u);
  for (const auto& run : j["runs"]) {
    EXPECT_NEAR(run["scale"].get<double>(), run["level"].get<double>() / 0.25, 1e-12);  // the g factor cancels to rounding
  }
  // Without a site set there is no a_g to scale.
  const auto plain = dir.write("plain.json", R"({
    "object": {"shape": "block", "width": 0.4, "height": 0.6, "mass": 60}, "surface": {"mu_s": 0.5},
    "motions": "default", "fragility": {"measure": "ag", "levels": [0.1], "units": "g"}})");
  const RunResult bad = run_plinth("fragility " + quote(plain.string()), dir.path);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("fragility.measure: \"ag\" needs a site-defined set"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace plinth
