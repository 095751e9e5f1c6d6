// Two horizontal components end to end through the built binary: the pair example through
// `plinth recommend` (orientations, axes, the planar warning), the RotD100 spectrum of a pair
// from `plinth motion spectrum`, eq. 3.2 not applied to a harmonic on a floor, a requirement
// below 1 counted over pairs, a base plate under two profiles, fragility levels in the site's a_g,
// and the errors.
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
}

// The three Loma Prieta pairs of examples/recommend_pair.json as spec text, named, scaled by `scale`.
std::string loma_prieta_pair(const fs::path& records, std::size_t i, double scale) {
  static const char* const kFiles[3][3] = {{"gilroy", "RSN763_LOMAP_GIL067", "RSN763_LOMAP_GIL337"},
                                           {"corralitos", "RSN753_LOMAP_CLS000", "RSN753_LOMAP_CLS090"},
                                           {"treasure_island", "RSN808_LOMAP_TRI000", "RSN808_LOMAP_TRI090"}};
  auto component = [&](int k) {
    const fs::path file = records / "at2" / (std::string(kFiles[i][k]) + ".AT2");
    return R"({"type": "record", "path": )" + json(file.string()).dump() + R"(, "units": "g"})";
  };
  return R"({"type": "pair", "name": ")" + std::string(kFiles[i][0]) + R"(", "scale": )" + json(scale).dump() +
         R"(, "components": [)" + component(1) + ", " + component(2) + "]}";
}

// `plinth recommend` of a spec's text; the JSON answer.
json recommend_spec(TempDir& dir, const std::string& spec_text) {
  const auto spec = dir.write("recommend.json", spec_text);
  const RunResult r = run_plinth("recommend " + quote(spec.string()), dir.path);
  EXPECT_EQ(r.code, 0) << r.err;
  return json::parse(r.out);
}

// pad.requirement counts motion pairs, each at its worst orientation, not orientation cases. Three
// real pairs under a 0.6 x 1.2 m block (square footprint, b_eff / (FS h) = 0.3 / (1.3 x 0.6) =
// 0.385): Gilroy x 0.5 (RotD100 0.22 g) and Treasure Island x 1.5 (0.24 g) stay below the safeguard
// limit, Corralitos (0.65 g) is above it at every friction. Every pair required: no window. Two of
// three (0.66): Corralitos is the one failure allowed, and the others' window opens; each of its
// sides is checked here by direct simulation at the worst orientation of the pair that sets it.
TEST(PairCli, ARequiredFractionCountsPairsNotOrientationCases) {
  const auto rec = records_dir();
  if (!rec) GTEST_SKIP() << "no records folder";
  std::vector<std::string> pairs{loma_prieta_pair(*rec, 0, 0.5), loma_prieta_pair(*rec, 1, 1.0),
                                 loma_prieta_pair(*rec, 2, 1.5)};
  const std::string object = R"("object": {"shape": "block", "width": 0.6, "height": 1.2, "mass": 700})";
  TempDir dir;
  auto recommend_at = [&](const std::string& requirement) {
    return recommend_spec(dir, "{" + object + R"(, "clearance": 0.05, "motions": [)" + pairs[0] + ", " + pairs[1] +
                                   ", " + pairs[2] + R"(], "pad": {"requirement": )" + requirement + "}}");
  };
  const json all = recommend_at("1");
  EXPECT_FALSE(all["feasible"].get<bool>());
  EXPECT_EQ(all["governing"]["upper"]["motion"], "corralitos");
  EXPECT_EQ(all["governing"]["upper"]["limit"], "safeguard");

  const json most = recommend_at("0.66");
  ASSERT_TRUE(most["feasible"].get<bool>()) << most["message"];
  EXPECT_EQ(most["problem"]["required_motions"], 2);  // ceil(0.66 x 3) of the 3 pairs (not of 108 cases)
  ASSERT_EQ(most["per_motion"].size(), 3u);
  for (const auto& m : most["per_motion"]) {
    const bool corralitos = m["name"] == "corralitos";
    EXPECT_EQ(m["at_reference"]["passes"].get<bool>(), !corralitos) << m["name"];
    EXPECT_EQ(m["above_safeguard_limit"].get<bool>(), corralitos) << m["name"];
  }
  const json& lower = most["governing"]["lower"];
  EXPECT_EQ(lower["motion"], "treasure_island");  // a pair, not one of its orientation cases
  EXPECT_EQ(lower["limit"], "clearance");
  EXPECT_TRUE(lower["confirmed"].get<bool>());
  EXPECT_TRUE(most["governing"]["upper"]["confirmed"].get<bool>());
  const double mu = most["recommended_mu_s"].get<double>(), lo = most["mu_s_window"][0].get<double>();
  EXPECT_GT(mu, lo);
  // Corralitos's ranked-out orientations are not checked at the window's edges (it fails
  // throughout the window): none is added, and the screen is verified.
  EXPECT_EQ(most["orientations"]["added_by_probe"], 0);
  for (const auto& wn : most["warnings"]) EXPECT_NE(wn["code"], "orientation_screen_unverified");

  // Direct runs of each pair at its worst orientation, at the corners of the pad's scatter box
  // (+-20 %, mu_k / mu_s 0.8 at the slide corner, 0.95 at the rock corner), as the search uses.
  const double mu_tol = 1e-3;
  auto simulate_at = [&](std::size_t i, double mu_s, double mu_k_ratio) {
    const double psi = most["per_motion"][i]["orientation_deg"].get<double>();
    const auto spec = dir.write("sim.json", "{" + object + R"(, "surface": {"mu_s": )" + std::to_string(mu_s) +
                                                R"(, "mu_k": )" + std::to_string(mu_k_ratio * mu_s) +
                                                R"(}, "motion": )" + pairs[i] + R"(, "orientation": )" +
                                                std::to_string(psi) + "}");
    const RunResult r = run_plinth("simulate " + quote(spec.string()), dir.path);
    EXPECT_EQ(r.code, 0) << r.err;
    return json::parse(r.out);
  };
  for (std::size_t i : {0u, 2u}) {
    const json slide = simulate_at(i, 0.8 * mu, 0.8), rock = simulate_at(i, 1.2 * mu, 0.95);
    EXPECT_LE(std::max(slide["max_slide_right"].get<double>(), slide["max_slide_left"].get<double>()), 0.05) << i;
    EXPECT_TRUE(rock["first_uplift_time"].is_null()) << i;
  }
  // Below the window's lower side (bracketed to mu_tol; 2 mu_tol below it is beyond the bracket,
  // and the slide grows as the friction drops) Treasure Island slides past the clearance.
  const json below = simulate_at(2, 0.8 * (lo - 2 * mu_tol), 0.8);
  EXPECT_GT(std::max(below["max_slide_right"].get<double>(), below["max_slide_left"].get<double>()), 0.05);
  // Corralitos fails by the safeguard criterion: its RotD100 demand ratio against 0.3 / (1.3 x 0.6).
  const auto one = dir.write("info.json", "{" + object + R"(, "surface": {"mu_s": 0.5}, "motion": )" + pairs[1] + "}");
  const RunResult info = run_plinth("motion info " + quote(one.string()), dir.path);
  ASSERT_EQ(info.code, 0) << info.err;
  EXPECT_GT(json::parse(info.out)["rotd100_pga_g"].get<double>(), 0.3 / (1.3 * 0.6));

  // Gilroy unscaled (RotD100 0.447 g) exceeds the limit too: two pairs fail, one may. The
  // safeguard plate is then sized for the second largest pair's D, Gilroy's (not Corralitos's
  // 0.652), the one that must pass: FS D (1 + step) h = 1.3 x D x 1.1 x 0.6, up to base_plate_tol.
  pairs[0] = loma_prieta_pair(*rec, 0, 1.0);
  const json two_fail = recommend_at("0.66");
  EXPECT_FALSE(two_fail["feasible"].get<bool>());
  const json& plate = two_fail["safeguard_plate"];
  EXPECT_EQ(plate["motion"], "gilroy");
  const double d = plate["demand_ratio"].get<double>();
  EXPECT_LE(d, two_fail["per_motion"][0]["demand_ratio"].get<double>());  // the grid's peak, at most RotD100
  EXPECT_GE(plate["half_width"].get<double>(), 1.3 * d * 1.1 * 0.6);
  EXPECT_LE(plate["half_width"].get<double>(), 1.3 * d * 1.1 * 0.6 + 1e-3);
  EXPECT_TRUE(plate["window"]["feasible"].get<bool>());
  EXPECT_NE(two_fail["message"].get<std::string>().find("2 of 3 motions exceed the safeguard limit"), std::string::npos)
      << two_fail["message"];
}

// A base plate under an object with two footprint profiles: a square plate of half-width B
// (docs/recommend.md "Base plate"), each axis's footprint widened to max(own, B). The stele of
// examples/recommend_pair.json (0.6 x 0.4 x 1.2 m) under its three pairs at RotD100 0.3 g: the
// depth axis's safeguard limit 0.2 / (1.3 x 0.6) = 0.256 is below 0.3, so no pad alone works; the
// plate must bring it to 0.3 x 1.1 (the +10 % intensity row), B = 1.3 x 0.33 x 0.6 = 0.2574 m at
// the worst orientation of the 5-degree grid (within cos 2.5 degrees of RotD100), to base_plate_tol.
TEST(PairCli, ABasePlateOpensTheWindowOfAnObjectWithTwoProfiles) {
  const auto rec = records_dir();
  if (!rec) GTEST_SKIP() << "no records folder";
  auto pair = [&](std::size_t i, double scale) { return loma_prieta_pair(*rec, i, scale); };
  const std::vector<std::string> pairs{pair(0, 1), pair(1, 1), pair(2, 1)};
  const std::string head = R"({"object": {"shape": "block", "width": 0.6, "depth": 0.4, "height": 1.2, "mass": 700},
      "clearance": 0.1, "scale_to": {"pga": 0.3, "units": "g"}, "motions": [)" +
                           pairs[0] + ", " + pairs[1] + ", " + pairs[2] + "]";
  TempDir dir;
  auto recommend_with = [&](const std::string& tail) { return recommend_spec(dir, head + tail + "}"); };
  const json alone = recommend_with("");
  EXPECT_FALSE(alone["feasible"].get<bool>());
  EXPECT_EQ(alone["governing"]["upper"]["limit"], "safeguard");
  const json plated = recommend_with(R"(, "base_plate": {"min_half_width": 0.05, "max_half_width": 0.6})");
  ASSERT_TRUE(plated["feasible"].get<bool>()) << plated["message"];
  const double b = plated["base_plate"]["half_width"].get<double>(), tol = 1e-3;
  const double need = 1.3 * 0.3 * 1.1 * 0.6;
  EXPECT_LE(b, need + tol);
  EXPECT_GE(b, need * std::cos(2.5 * std::acos(-1.0) / 180));
  EXPECT_GT(b, 0.2);  // wider than the depth profile's own half-width
  EXPECT_EQ(plated["base_plate"]["search_range"][0].get<double>(), 0.2);  // from the narrower profile
  // The closed-form plate of the diagnosis without base_plate agrees (it rounds up to the tolerance).
  EXPECT_NEAR(alone["safeguard_plate"]["half_width"].get<double>(), b, 2 * tol);
  const double mu = plated["recommended_mu_s"].get<double>();

  // Direct runs at the plate's geometry: a massless plate widens the footprint and keeps the
  // inertia, I_G = m (b^2 + h^2) / 3 of each profile (b = 0.3 and 0.2, h = 0.6), at every pair's
  // worst orientation and the corners of the pad's scatter box.
  auto simulate_at = [&](std::size_t i, double mu_s, double mu_k_ratio) {
    const double psi = plated["per_motion"][i]["orientation_deg"].get<double>();
    const auto info_spec = dir.write("info.json", R"({"object": {"shape": "block", "width": 0.6, "height": 1.2,
        "mass": 700}, "surface": {"mu_s": 0.5}, "motion": )" + pairs[i] + "}");
    const RunResult info = run_plinth("motion info " + quote(info_spec.string()), dir.path);
    EXPECT_EQ(info.code, 0) << info.err;
    const double rotd100_g = json::parse(info.out)["rotd100_pga_g"].get<double>();  // as scale_to measures it
    std::ostringstream spec;
    spec.precision(17);
    spec << R"({"object": {"shape": "body", "half_width_left": )" << b << R"(, "half_width_right": )" << b
         << R"(, "cg_height": 0.6, "mass": 700, "inertia": )" << 700 * (0.09 + 0.36) / 3
         << R"(, "depth_profile": {"half_width_left": )" << b << R"(, "half_width_right": )" << b
         << R"(, "inertia": )" << 700 * (0.04 + 0.36) / 3 << R"(}}, "surface": {"mu_s": )" << mu_s
         << R"(, "mu_k": )" << mu_k_ratio * mu_s << R"(}, "motion": )" << pair(i, 0.3 / rotd100_g)
         << R"(, "orientation": )" << psi << "}";
    const auto path = dir.write("sim.json", spec.str());
    const RunResult r = run_plinth("simulate " + quote(path.string()), dir.path);
    EXPECT_EQ(r.code, 0) << r.err;
    return json::parse(r.out);
  };
  for (std::size_t i = 0; i < 3; ++i) {
    const json slide = simulate_at(i, 0.8 * mu, 0.8), rock = simulate_at(i, 1.2 * mu, 0.95);
    EXPECT_LE(std::max(slide["max_slide_right"].get<double>(), slide["max_slide_left"].get<double>()), 0.1) << i;
    EXPECT_TRUE(rock["first_uplift_time"].is_null()) << i;
  }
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
