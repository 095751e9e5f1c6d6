// Motion pairs and the object's two footprint axes in `plinth simulate`, `sweep`, `fragility`
// and `calibrate` through the built binary (docs/spec.md "Two horizontal components"): the
// governing orientation and axis with both axes' results, the planar run recovered at orientation
// 0, the orientation columns of sweep and fragility tables, and calibrate's refusal of a pair.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"

namespace plinth {
namespace {

using nlohmann::json;
using namespace plinth::testing;
namespace fs = std::filesystem;

// A rocking block (b/h 0.4, mu_s 0.6) and a pair of harmonics: 0.5 g along X, 0.45 g along Y.
const std::string kObject = R"("object": {"shape": "block", "width": 0.4, "height": 1.0, "mass": 50}, "surface": {"mu_s": 0.6})";
const std::string kFirst = R"({"type": "harmonic", "frequency": 2, "acceleration_amplitude": 0.5, "units": "g", "duration": 3})";
const std::string kSecond = R"({"type": "harmonic", "frequency": 1.5, "acceleration_amplitude": 0.45, "units": "g", "duration": 3})";
const std::string kPair = R"({"type": "pair", "name": "p", "components": [)" + kFirst + ", " + kSecond + "]}";

json simulate_json(const TempDir& dir, const std::string& body) {
  const auto spec = dir.write("s.json", "{" + body + "}");
  const RunResult r = run_plinth("simulate " + quote(spec.string()), dir.path);
  EXPECT_EQ(r.code, 0) << r.err;
  return r.code == 0 ? json::parse(r.out) : json::object();
}

std::vector<std::string> csv_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(OrientedCli, SimulateReportsTheGoverningOrientationAndBothAxes) {
  TempDir dir;
  const json j = simulate_json(dir, kObject + R"(, "motion": )" + kPair + R"(, "options": {"after_motion": 1})");
  ASSERT_TRUE(j.contains("orientation"));
  const json& o = j["orientation"];
  EXPECT_EQ(o["orientations"], 36);
  EXPECT_TRUE(o["swept"].get<bool>());
  const std::string axis = o["axis"];
  ASSERT_TRUE(axis == "width" || axis == "depth");
  const double psi = o["orientation_deg"];
  EXPECT_TRUE(psi >= 0 && psi < 180);
  // The summary is the governing axis's, and no other axis result is worse.
  EXPECT_EQ(j["max_theta_over_alpha"], o[axis]["max_theta_over_alpha"]);
  const std::string other = axis == "width" ? "depth" : "width";
  EXPECT_LE(o[other]["max_theta_over_alpha"].get<double>(), j["max_theta_over_alpha"].get<double>());
}

// At orientation 0 the width axis feels the first component exactly: its summary is the planar
// run of that component, value for value; at 90 the width axis feels the second one.
TEST(OrientedCli, SimulateAtAGivenOrientationIsThePlanarRunOfTheComponent) {
  TempDir dir;
  const json planar1 = simulate_json(dir, kObject + R"(, "motion": )" + kFirst + R"(, "options": {"after_motion": 1})");
  const json planar2 = simulate_json(dir, kObject + R"(, "motion": )" + kSecond + R"(, "options": {"after_motion": 1})");
  const json at0 = simulate_json(dir, kObject + R"(, "orientation": 0, "motion": )" + kPair + R"(, "options": {"after_motion": 1})");
  ASSERT_TRUE(at0.contains("orientation"));
  EXPECT_EQ(at0["orientation"]["orientations"], 1);
  EXPECT_FALSE(at0["orientation"]["swept"].get<bool>());
  for (const char* key : {"max_theta_over_alpha", "max_abs_slide", "impacts", "first_uplift_time"}) {
    EXPECT_EQ(at0["orientation"]["width"][key], planar1[key]) << key;
  }
  // The depth axis at 0 feels a_1 cos 90 + a_2 sin 90 = a_2 to ~6e-17 a_1: the same to 1e-6.
  const double d = at0["orientation"]["depth"]["max_theta_over_alpha"], p2 = planar2["max_theta_over_alpha"];
  EXPECT_NEAR(d, p2, 1e-6 * p2);
}

// A block's depth gives the depth axis its own b/h: a one-component motion at orientation 90
// lies along the depth axis (mirrored), so the run is the planar run of the deeper block.
TEST(OrientedCli, SimulateWithADepthRunsTheDepthProfile) {
  TempDir dir;
  const std::string deep = R"("object": {"shape": "block", "width": 0.4, "depth": 0.7, "height": 1.0, "mass": 50}, "surface": {"mu_s": 1.0})";
  const std::string wide = R"("object": {"shape": "block", "width": 0.7, "height": 1.0, "mass": 50}, "surface": {"mu_s": 1.0})";
  const std::string motion = R"(, "motion": {"type": "harmonic", "frequency": 2, "acceleration_amplitude": 0.8, "units": "g", "duration": 3}, "options": {"after_motion": 1})";
  const json planar = simulate_json(dir, wide + motion);
  const json at90 = simulate_json(dir, deep + R"(, "orientation": 90)" + motion);
  ASSERT_GT(planar["max_theta_over_alpha"].get<double>(), 1e-3);  // it rocks
  EXPECT_EQ(at90["orientation"]["axis"], "depth");
  // Mirror symmetry of the uniform block: equal to rounding (1e-9, as the solver's mirror test).
  const double a = at90["max_theta_over_alpha"], b = planar["max_theta_over_alpha"];
  EXPECT_NEAR(a, b, 1e-9 * b);
  // Without a pair, a depth or a placement the output has no orientation block.
  EXPECT_FALSE(planar.contains("orientation"));
}

TEST(OrientedCli, SimulateStreamsTheGoverningCasesHistory) {
  TempDir dir;
  const auto spec = dir.write("h.json", "{" + kObject + R"(, "motion": )" + kPair +
                                            R"(, "orientations": {"step": 30}, "options": {"after_motion": 1, "histories": ["theta"]}})");
  const fs::path csv = dir.path / "h.csv";
  const RunResult r = run_plinth("simulate " + quote(spec.string()) + " --histories " + quote(csv.string()), dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["orientation"]["orientations"], 6);
  const auto lines = csv_lines(read_file(csv));
  ASSERT_GT(lines.size(), 100u);
  EXPECT_EQ(lines[0], "t_s,theta_rad");  // columns with units (test_csv_units_cli.cpp)
  // The streamed theta reaches the reported peak (histories at the output grid: not above it).
  double peak = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) peak = std::max(peak, std::abs(std::stod(lines[i].substr(lines[i].find(',') + 1))));
  EXPECT_LE(peak, j["max_abs_theta"].get<double>() * (1 + 1e-12));
  EXPECT_GT(peak, 0.5 * j["max_abs_theta"].get<double>());
}

TEST(OrientedCli, SweepOfAPairHasTheOrientationColumnsAndSweepsThePlacement) {
  TempDir dir;
  const auto spec = dir.write("sw.json", "{" + kObject + R"(, "motion": )" + kPair + R"(, "options": {"after_motion": 1},
      "sweep": {"grid": {"surface.mu_s": [0.3, 0.6], "orientation": [0, 90]}, "outputs": ["max_theta_over_alpha"]}})");
  const fs::path csv = dir.path / "sw.csv";
  const RunResult r = run_plinth("sweep " + quote(spec.string()) + " --out-csv " + quote(csv.string()), dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto lines = csv_lines(read_file(csv));
  ASSERT_EQ(lines.size(), 1u + 4u);  // header, 4 rows (axes in key order)
  EXPECT_EQ(lines[0], "point,orientation,surface.mu_s,motion_index,motion,max_theta_over_alpha,orientation_deg,axis");
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::istringstream row(lines[i]);
    std::vector<std::string> f;
    for (std::string cell; std::getline(row, cell, ',');) f.push_back(cell);
    ASSERT_EQ(f.size(), 8u) << lines[i];
    EXPECT_EQ(f[6], f[1]) << "a given orientation is the one reported";
    EXPECT_TRUE(f[7] == "width" || f[7] == "depth");
  }
  // Orientation columns without a pair, a depth or a placement: refused, naming the field.
  const auto planar = dir.write("pl.json", "{" + kObject + R"(, "motion": )" + kFirst + R"(,
      "sweep": {"grid": {"surface.mu_s": [0.3]}, "outputs": ["axis"]}})");
  const RunResult bad = run_plinth("sweep " + quote(planar.string()) + " --out-csv " + quote((dir.path / "x.csv").string()), dir.path);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("plinth: error: sweep.outputs: \"axis\" needs an oriented run"), std::string::npos) << bad.err;
}

TEST(OrientedCli, FragilityRunsOfAPairNameTheGoverningOrientation) {
  TempDir dir;
  const auto spec = dir.write("fr.json", "{" + kObject + R"(, "motions": [)" + kPair + R"(], "orientations": {"step": 45},
      "options": {"after_motion": 1},
      "fragility": {"measure": "pga", "levels": [0.2, 0.6], "units": "g", "limit_states": [{"kind": "uplift"}]}})");
  const fs::path runs = dir.path / "runs.csv";
  const RunResult r = run_plinth("fragility " + quote(spec.string()) + " --runs-csv " + quote(runs.string()) + " --out-json " +
                                     quote((dir.path / "f.json").string()),
                                 dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto lines = csv_lines(read_file(runs));
  ASSERT_EQ(lines.size(), 1u + 2u);
  EXPECT_EQ(lines[0], "point,level,motion_index,motion,scale,max_theta_over_alpha,max_abs_slide_m,max_slide_right_m,"
                      "max_slide_left_m,uplift,overturned,orientation_deg,axis");
  // The first component's PGA is 0.5 g: at 0.2 g (RotD100 about 0.2 g) b/h = 0.4 holds; at 0.6 g it lifts.
  EXPECT_NE(lines[1].find(",false,false,"), std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find(",true,"), std::string::npos) << lines[2];
  // Resuming the finished table reads the orientation cells back.
  const RunResult again = run_plinth("fragility " + quote(spec.string()) + " --runs-csv " + quote(runs.string()) + " --resume",
                                     dir.path);
  EXPECT_EQ(again.code, 0) << again.err;
}

TEST(OrientedCli, CalibrateRefusesAPairNamingTheMotion) {
  TempDir dir;
  fs::copy(kSource / "examples/data", dir.path / "data");
  json spec = json::parse(read_file(kSource / "examples/calibrate_seed_cp.json"));
  spec["motion"] = json::parse(kPair);
  const auto path = dir.write("cal.json", spec.dump());
  const RunResult r = run_plinth("calibrate " + quote(path.string()), dir.path);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("plinth: error: motion: a \"pair\" (two horizontal components) cannot be calibrated"), std::string::npos)
      << r.err;
}

// A site set of pairs: `motion info` reports both components' compliance, and `simulate` runs
// every pair on both axes.
TEST(OrientedCli, SitePairsFromTheHazardDefault) {
  TempDir dir;
  const std::string motions = R"("motions": {"site": {"code": "EC8", "ag_g": 0.25, "ground_type": "C", "records": 2,
      "pairs": {"correlation": 0.3}}})";
  const auto info_spec = dir.write("i.json", "{" + motions + "}");
  const RunResult info = run_plinth("motion info " + quote(info_spec.string()), dir.path);
  ASSERT_EQ(info.code, 0) << info.err;
  const json i = json::parse(info.out);
  ASSERT_TRUE(i["site"].contains("second_components")) << info.out;
  EXPECT_GT(i["site"]["second_components"]["mean_over_target_min"].get<double>(), 0.5);
  ASSERT_EQ(i["motions"].size(), 2u);
  EXPECT_TRUE(i["motions"][0].contains("rotd100_pga_g"));
  const json s = simulate_json(dir, kObject + ", " + motions + R"(, "orientations": {"step": 45}, "options": {"after_motion": 0.5})");
  ASSERT_EQ(s["motions"].size(), 2u);
  for (const auto& m : s["motions"]) EXPECT_EQ(m["orientation"]["orientations"], 4);
  // recommend's site_checks and report carry both components' compliance, the same numbers as
  // motion info's (one set, one computation: compared exactly).
  const auto rec_spec = dir.write("r.json", R"({"object": {"shape": "block", "width": 0.4, "height": 1.0, "mass": 50},
      "clearance": 0.1, )" + motions + R"(, "orientations": {"step": 45},
      "options": {"sensitivity": false, "after_motion": 0.5}})");
  const RunResult rec = run_plinth("recommend " + quote(rec_spec.string()) + " --out " + quote((dir.path / "out.json").string()) +
                                       " --report " + quote((dir.path / "r.html").string()),
                                   dir.path);
  ASSERT_EQ(rec.code, 0) << rec.err;
  const json rj = json::parse(read_file(dir.path / "out.json"));
  const json& second = rj["site_checks"]["site"]["second_components"];
  ASSERT_TRUE(second.is_object()) << rj["site_checks"].dump();
  EXPECT_EQ(second["mean_over_target_min"], i["site"]["second_components"]["mean_over_target_min"]);
  EXPECT_EQ(second["passes_90_percent_rule"], i["site"]["second_components"]["passes_90_percent_rule"]);
  EXPECT_EQ(rj["site_checks"]["site"]["mean_over_target_min"], i["site"]["mean_over_target_min"]);
  EXPECT_NE(read_file(dir.path / "r.html").find("The second components: mean spectrum"), std::string::npos);
  const auto bad = dir.write("b.json", R"({"motions": {"site": {"code": "EC8", "ag_g": 0.25, "ground_type": "C",
      "pairs": {"correlation": 2}}}})");
  const RunResult r = run_plinth("motion info " + quote(bad.string()), dir.path);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("plinth: error: motions.site.pairs.correlation: 2 is outside [-1, 1]"), std::string::npos) << r.err;
}

// A pair's sweep measure motion.pga_g and recommend's scale_to use the peak over every direction
// (RotD100): 0.3 g sin and 0.4 g cos in quadrature (2 Hz, 64 samples a period, so the peaks are
// samples) give 0.4 g, the same pair turned by 30 degrees too (to 1e-12: the rotation's
// rounding), and a pair with a zero second component the one-component value exactly; scale_to
// 0.2 g brings every pair's direction-independent peak to 0.2 g (1e-12).
TEST(OrientedCli, APairsMeasureAndScaleToAreDirectionIndependent) {
  TempDir dir;
  const double turn = 30.0 * 3.14159265358979323846 / 180.0;
  std::ostringstream x, y, xr, yr, z;
  for (int k = 0; k <= 256; ++k) {
    const double t = k / 128.0, a1 = 0.3 * std::sin(4 * 3.14159265358979323846 * t),
                 a2 = 0.4 * std::cos(4 * 3.14159265358979323846 * t);
    char line[160];
    auto put = [&](std::ostringstream& o, double a) {
      std::snprintf(line, sizeof line, "%.17g %.17g\n", t, a);
      o << line;
    };
    put(x, a1);
    put(y, a2);
    put(xr, a1 * std::cos(turn) - a2 * std::sin(turn));
    put(yr, a1 * std::sin(turn) + a2 * std::cos(turn));
    put(z, 0.0);
  }
  for (const auto& [name, text] : {std::pair{"x.txt", &x}, {"y.txt", &y}, {"xr.txt", &xr}, {"yr.txt", &yr}, {"z.txt", &z}}) {
    dir.write(name, text->str());
  }
  auto rec = [&](const std::string& f) {
    return R"({"type": "record", "path": ")" + (dir.path / f).string() + R"(", "units": "g"})";
  };
  auto pair = [&](const std::string& n, const std::string& a, const std::string& b) {
    return R"({"type": "pair", "name": ")" + n + R"(", "components": [)" + rec(a) + ", " + rec(b) + "]}";
  };
  const std::string motions = R"("motions": [)" + pair("xy", "x.txt", "y.txt") + ", " + pair("turned", "xr.txt", "yr.txt") +
                              ", " + pair("x0", "x.txt", "z.txt") + ", " + rec("x.txt") + "]";
  const auto spec = dir.write("m.json", "{" + kObject + ", " + motions + R"(, "orientations": {"step": 45},
      "options": {"after_motion": 0.5}, "sweep": {"grid": {"surface.mu_s": [0.6]}, "outputs": ["motion.pga_g", "motion.pgv"]}})");
  const fs::path csv = dir.path / "m.csv";
  const RunResult r = run_plinth("sweep " + quote(spec.string()) + " --out-csv " + quote(csv.string()), dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto lines = csv_lines(read_file(csv));
  ASSERT_EQ(lines.size(), 5u) << read_file(csv);
  auto field = [](const std::string& line, std::size_t n) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    return n < f.size() ? f[n] : std::string();
  };
  std::size_t col = 0;
  while (!field(lines[0], col).empty() && field(lines[0], col).find("pga_g") == std::string::npos) ++col;
  ASSERT_FALSE(field(lines[0], col).empty()) << lines[0];
  std::vector<double> pga;
  for (std::size_t i = 1; i < lines.size(); ++i) pga.push_back(std::stod(field(lines[i], col)));
  EXPECT_NEAR(pga[0], 0.4, 1e-12);
  EXPECT_NEAR(pga[1], pga[0], 1e-12);
  EXPECT_EQ(pga[2], pga[3]);
  EXPECT_NEAR(pga[3], 0.3, 1e-12);
  // The PGV too is the peak over every direction (rotd100_pgv): the same for the turned pair (to
  // round-off of the turned samples), and the one-component value when the second is zero.
  ASSERT_NE(field(lines[0], col + 1).find("pgv"), std::string::npos) << lines[0];
  std::vector<double> pgv;
  for (std::size_t i = 1; i < lines.size(); ++i) pgv.push_back(std::stod(field(lines[i], col + 1)));
  EXPECT_GE(pgv[0], pgv[2] * (1 - 1e-12));  // never below a component's
  EXPECT_NEAR(pgv[1], pgv[0], 1e-12 * pgv[0]);
  EXPECT_EQ(pgv[2], pgv[3]);

  const auto rspec = dir.write("r.json", R"({"object": {"shape": "block", "width": 0.4, "height": 1.0, "mass": 50},
      "clearance": 0.1, )" + motions + R"(, "scale_to": {"pga": 0.2, "units": "g"}, "orientations": {"step": 45},
      "options": {"sensitivity": false, "after_motion": 0.5}})");
  const RunResult rr = run_plinth("recommend " + quote(rspec.string()), dir.path);
  ASSERT_EQ(rr.code, 0) << rr.err;
  const json j = json::parse(rr.out);
  ASSERT_EQ(j["per_motion"].size(), 4u);
  for (const auto& m : j["per_motion"]) EXPECT_NEAR(m["pga_g"].get<double>(), 0.2, 1e-12) << m["name"];
}

}  // namespace
}  // namespace plinth
