// `plinth recommend` end to end through the built binary: the JSON result, spec errors with
// their JSON paths, atomic outputs, the embedded pad catalogue, and the HTML report rendered in
// headless Chromium (skipped when /usr/bin/chromium is absent).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <regex>

#include "cli_helpers.hpp"
#include "plinth/spec/spec.hpp"
#include "plinth/spec/provenance.hpp"
#include "plinth/spec/recommend_spec.hpp"

namespace plinth {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace plinth::testing;

// `plinth recommend <args>`, its streams captured in `scratch`.
RunResult recommend(const std::string& args, const fs::path& scratch) { return run_plinth("recommend " + args, scratch); }

// A quick spec: a b/h = 0.4 block under a 0.5 g harmonic and a rectangular pulse, under the rigid
// criterion (Shenton's window; the safeguard criterion would close the harmonic).
const char* kQuickSpec = R"({
  "object": {"shape": "block", "width": 0.2, "height": 0.5, "mass": 10},
  "criterion": "rigid",
  "clearance": 0.1,
  "motions": [{"type": "harmonic", "acceleration_amplitude": 0.5, "units": "g", "frequency": 2, "duration": 3},
              {"type": "inline", "dt": 0.4, "accel": [0.3, 0.3], "units": "g", "name": "step"}],
  "pad": {"scatter": 0.1},
  "options": {"sensitivity": false, "after_motion": 3}
})";

TEST(RecommendCli, QuickSpecGivesTheShentonWindowAsJson) {
  TempDir dir;
  const fs::path spec = dir.write("spec.json", kQuickSpec);
  const RunResult r = recommend(quote(spec.string()), dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  for (const char* key : {"feasible", "recommended_mu_s", "mu_s_window", "governing", "pads", "per_motion",
                          "sensitivity", "reason", "tolerances", "simulations"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  ASSERT_TRUE(j["feasible"].get<bool>());
  // Rocking bound: b/h / (1 + scatter) = 0.4 / 1.1 to mu_tol = 1e-3.
  EXPECT_NEAR(j["mu_s_window"][1].get<double>(), 0.4 / 1.1, 1.5e-3);
  EXPECT_EQ(j["governing"]["upper"]["limit"], "uplift");
  EXPECT_EQ(j["governing"]["upper"]["motion"], "harmonic_2hz");
  EXPECT_TRUE(j["governing"]["upper"]["confirmed"].get<bool>());
  EXPECT_TRUE(j["reason"].is_null());
  EXPECT_EQ(j["per_motion"].size(), 2u);
  EXPECT_TRUE(j["per_motion"][0]["harmonic"].get<bool>());
  EXPECT_FALSE(j["per_motion"][1]["harmonic"].get<bool>());
  EXPECT_DOUBLE_EQ(j["tolerances"]["mu_tol"].get<double>(), 1e-3);
  const double mu = j["recommended_mu_s"].get<double>();
  EXPECT_GT(mu, j["mu_s_window"][0].get<double>());
  EXPECT_LT(mu, j["mu_s_window"][1].get<double>());
}

TEST(RecommendCli, SpecErrorsNameTheirJsonPath) {
  TempDir dir;
  struct Case {
    std::string patch_key;
    json value;
    std::string path;
  };
  const std::vector<Case> cases{
      {"pad", json{{"scatter", 0.7}}, "pad.scatter"},
      {"pad", json{{"mu_k_ratio", {{"min", 0.9}, {"max", 0.8}}}}, "pad.mu_k_ratio.min"},
      {"pad", json{{"requirement", "most"}}, "pad.requirement"},
      {"clearance", json{{"left", 0.1}, {"rigth", 0.1}}, "clearance.rigth"},
      {"limits", json{{"max_acceleration", 0.3}}, "limits.units"},
      {"catalogue", json{{"add", json::array({json{{"name", "x"}, {"mu_s_min", 0.5}, {"mu_s_max", 0.4}}})}},
       "catalogue.add[0].mu_s_min"},
      {"scale_to", json{{"pga", 0.3}}, "scale_to.units"},
      {"base_plate", json{{"max_half_width", 0.05}}, "base_plate.max_half_width"},
      {"options", json{{"polish", "newton"}}, "options.polish"},
      {"criterion", json("elastic"), "criterion"},
      {"criterion", json{{"safety_factor", 0.9}}, "criterion.safety_factor"},
      {"criterion", json{{"footprint_loss", {{"fraction", 0.95}}}}, "criterion.footprint_loss.fraction"},
      {"criterion", json{{"footprint_loss", 0.2}}, "criterion.footprint_loss"},
      {"criterion", json{{"name", "rigid"}, {"safety_factor", 1.5}}, "criterion.safety_factor"},
      {"colour", json("red"), "colour"},
  };
  for (const auto& c : cases) {
    json spec = json::parse(kQuickSpec);
    spec[c.patch_key] = c.value;
    const fs::path p = dir.write("bad.json", spec.dump());
    const RunResult r = recommend(quote(p.string()) + " --out " + quote((dir.path / "out.json").string()), dir.path);
    EXPECT_EQ(r.code, 2) << c.path << ": " << r.err;
    EXPECT_NE(r.err.find("error: " + c.path + ":"), std::string::npos) << "expected path " << c.path << " in: " << r.err;
    EXPECT_FALSE(fs::exists(dir.path / "out.json")) << c.path;
  }
}

TEST(RecommendCli, BuiltinCatalogueIsEmbeddedAndCanBeReplaced) {
  const std::vector<PadMaterial> pads = cli::builtin_pad_catalogue();
  ASSERT_GE(pads.size(), 10u);
  for (const auto& p : pads) {
    EXPECT_GT(p.mu_s_min, 0.0) << p.name;
    EXPECT_LE(p.mu_s_min, p.mu_s_max) << p.name;
    EXPECT_FALSE(p.source.empty()) << p.name;  // every entry says where it comes from
  }
  // The seed's Table 1 support 1 is in it with its measured range.
  const auto it = std::find_if(pads.begin(), pads.end(), [](const PadMaterial& p) { return p.name == "seed_support_1"; });
  ASSERT_NE(it, pads.end());
  EXPECT_DOUBLE_EQ(it->mu_s_min, 0.30);

  json spec = json::parse(kQuickSpec);
  spec["catalogue"] = {{"replace", json::array({json{{"name", "mine"}, {"mu_s_min", 0.3}, {"mu_s_max", 0.31}}})}};
  const cli::RecommendSpec s = cli::parse_recommend_spec(spec, ".");
  ASSERT_EQ(s.problem.catalogue.size(), 1u);
  EXPECT_EQ(s.problem.catalogue[0].name, "mine");
  spec["catalogue"] = {{"add", json::array({json{{"name", "mine"}, {"mu_s_min", 0.3}, {"mu_s_max", 0.31}}})}};
  EXPECT_EQ(cli::parse_recommend_spec(spec, ".").problem.catalogue.size(), pads.size() + 1);
}

TEST(RecommendCli, ScaleToSetsEveryMotionsPga) {
  json spec = json::parse(kQuickSpec);
  spec["scale_to"] = {{"pga", 0.25}, {"units", "g"}};
  const cli::RecommendSpec s = cli::parse_recommend_spec(spec, ".");
  for (const auto& m : s.problem.motions) {
    double pga = 0.0;
    for (double a : m.accel_h_mps2) pga = std::max(pga, std::abs(a));
    EXPECT_NEAR(pga, 0.25 * kStandardGravity, 1e-12) << m.name;
  }
}

TEST(RecommendCli, InfeasibleSpecSaysWhyAndWhatWouldOpenIt) {
  TempDir dir;
  json spec = json::parse(kQuickSpec);
  spec["clearance"] = 0.001;
  spec["motions"] = json::array({json{{"type", "harmonic"}, {"acceleration_amplitude", 0.5}, {"units", "g"},
                                      {"frequency", 1.0}, {"duration", 4}}});
  const fs::path p = dir.write("spec.json", spec.dump());
  const fs::path out = dir.path / "result.json";
  const RunResult r = recommend(quote(p.string()) + " --out " + quote(out.string()), dir.path);
  ASSERT_EQ(r.code, 0) << r.err;  // an empty window is an answer, not an error
  EXPECT_TRUE(r.out.empty());
  const json j = json::parse(read_file(out));
  EXPECT_FALSE(j["feasible"].get<bool>());
  EXPECT_TRUE(j["mu_s_window"].is_null());
  ASSERT_TRUE(j["reason"].is_string());
  EXPECT_NE(j["reason"].get<std::string>().find("clearance"), std::string::npos);
  EXPECT_GT(j["clearance_needed"].get<double>(), 0.001);
  EXPECT_FALSE(j["remedies"].empty());
  EXPECT_EQ(j["governing"]["upper"]["limit"], "uplift");
}

TEST(RecommendCli, DefaultExampleRunsWithNoFiles) {
  TempDir dir;
  const RunResult r = recommend(quote((kSource / "examples/recommend_default.json").string()) + " --progress", dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["per_motion"].size(), 8u);  // the built-in set
  EXPECT_EQ(j["sensitivity"].size(), 10u);
  // The marble figure (b/h = 0.275) under the set at 0.3 g: D = 0.3 > b/(1.3 h) = 0.2115, so under
  // the safeguard criterion friction alone cannot do it; the answer is the plate, sized
  // 1.3 x 0.3 x 1.1 x 0.4 m = 0.1716 m (the +10 % rows), rounded up to the 1 mm tolerance.
  EXPECT_FALSE(j["feasible"].get<bool>());
  EXPECT_EQ(j["criterion"], "safeguard");
  EXPECT_EQ(j["governing"]["upper"]["limit"], "safeguard");
  ASSERT_TRUE(j["safeguard_plate"].is_object());
  EXPECT_NEAR(j["safeguard_plate"]["half_width"].get<double>(), 0.1716, 1e-3 + 1e-9);
  EXPECT_TRUE(j["safeguard_plate"]["window"]["feasible"].get<bool>());
  EXPECT_EQ(j["remedies"].size(), 3u);
  // The rigid model's best case is still reported (at the default 20 % scatter it is empty too:
  // its window was 0.216-0.249 at 10 %, narrower than the scatter).
  EXPECT_TRUE(j["rigid_window"].contains("feasible"));
  EXPECT_NE(r.err.find("warning [above_safeguard_limit]"), std::string::npos) << r.err;
  // --progress: one updating line on stderr once the run has taken a second, nothing before.
  // wall_time is measured inside recommend(), so 0.9-1.1 s is left undecided (process start-up).
  const double wall = j["wall_time"].get<double>();
  if (wall > 1.1) {
    EXPECT_NE(r.err.find("recommend: "), std::string::npos) << "wall " << wall << " s, stderr: " << r.err;
  } else if (wall < 0.9) {
    EXPECT_EQ(r.err.find("recommend: "), std::string::npos) << "wall " << wall << " s, stderr: " << r.err;
  }
}

TEST(RecommendCli, BasePlateIsChosenAndReportedWithItsObjective) {
  // A b/h = 0.2 block under a 0.3 g step: no window without a plate; with cost_weight 0 the plate
  // at b_p = A h = 0.15 m stops it lifting at any friction (tests/optimizer/test_recommend.cpp
  // "RecommendBasePlate" derives the numbers).
  TempDir dir;
  const json spec = json::parse(R"({
    "object": {"shape": "block", "width": 0.2, "height": 1.0, "mass": 10},
    "criterion": "rigid",
    "clearance": 0.15,
    "motions": [{"type": "inline", "dt": 0.3, "accel": [0.3, 0.3], "units": "g", "name": "step"}],
    "pad": {"scatter": 0.1, "mu_k_ratio": {"min": 0.8, "max": 0.95}},
    "base_plate": {"min_half_width": 0.1, "max_half_width": 0.3, "cost_weight": 0},
    "options": {"sensitivity": false, "after_motion": 5, "curve_points": 4}
  })");
  const fs::path p = dir.write("spec.json", spec.dump());
  const fs::path report = dir.path / "report.html";
  const RunResult r = recommend(quote(p.string()) + " --report " + quote(report.string()), dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_TRUE(j["feasible"].get<bool>());
  const json& bp = j["base_plate"];
  ASSERT_TRUE(bp.is_object());
  EXPECT_NEAR(bp["half_width"].get<double>(), 0.15, 2.5e-3);  // base_plate_tol 1 mm + the jump's bracket
  EXPECT_DOUBLE_EQ(j["base_plate_half_width"].get<double>(), bp["half_width"].get<double>());
  EXPECT_DOUBLE_EQ(bp["total_width"].get<double>(), 2 * bp["half_width"].get<double>());
  EXPECT_LT(bp["narrowest_feasible_half_width"].get<double>(), bp["half_width"].get<double>() - 0.03);
  const json& o = bp["objective"];
  for (const char* key : {"value", "margin", "plate_cost", "cost_weight", "normalised_width"}) {
    EXPECT_TRUE(o.contains(key)) << key;
  }
  EXPECT_DOUBLE_EQ(o["value"].get<double>(), o["margin"].get<double>() - o["plate_cost"].get<double>());
  const double lo = j["mu_s_window"][0].get<double>(), hi = j["mu_s_window"][1].get<double>();
  EXPECT_NEAR(o["margin"].get<double>(), 1 - std::sqrt(lo / hi), 1e-12);
  EXPECT_EQ(j["problem"]["base_plate"]["max_half_width"].get<double>(), 0.3);
  EXPECT_NE(j["message"].get<std::string>().find("base plate of half-width"), std::string::npos);
  for (const auto& m : j["per_motion"]) EXPECT_TRUE(m["at_reference"]["passes"].get<bool>());
  const std::string html = read_file(report);
  EXPECT_NE(html.find("<h2>Base plate</h2>"), std::string::npos);
  EXPECT_NE(html.find("Mount it on a base plate"), std::string::npos);
}

TEST(RecommendCli, ReportIsDrawnInHeadlessChromium) {
  const fs::path chromium = "/usr/bin/chromium";
  if (!fs::exists(chromium)) GTEST_SKIP() << "chromium is not installed";
  TempDir dir;
  json spec = json::parse(kQuickSpec);
  spec["options"]["curve_points"] = 8;  // a light plot is enough to check the drawing
  const fs::path p = dir.write("spec.json", spec.dump());
  const fs::path report = dir.path / "report.html";
  const RunResult r = recommend(quote(p.string()) + " --out " + quote((dir.path / "r.json").string()) + " --report " +
                              quote(report.string()),
                          dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string html = read_file(report);
  // Self-contained: nothing fetched (the SVG namespace URI is a name, not a fetch).
  for (const char* fetch : {"src=", "href=", "<link", "<script", "url(http"}) {
    EXPECT_EQ(html.find(fetch), std::string::npos) << fetch;
  }

  const fs::path profile = dir.path / "profile";
  const RunResult c = run_shell(quote(chromium.string()) +
                              " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                              " --disable-background-networking --disable-component-update --disable-sync"
                              " --user-data-dir=" + quote(profile.string()) + " --dump-dom " + quote("file://" + report.string()),
                          dir.path);
  ASSERT_EQ(c.code, 0) << c.err;
  const std::string& dom = c.out;
  auto count = [&](const std::string& re) {
    const std::regex rx(re);
    return std::distance(std::sregex_iterator(dom.begin(), dom.end(), rx), std::sregex_iterator());
  };
  // Two friction plots and two time-history plots, each with its lines drawn.
  EXPECT_GE(count("<svg[ >]"), 4);
  // 2 motions x 2 friction plots + clearance line + 2 + 1 history lines.
  EXPECT_GE(count("<polyline"), 8);
  EXPECT_NE(dom.find("Use a pad with static friction"), std::string::npos);
  EXPECT_NE(dom.find("<code>rigid_criterion</code>"), std::string::npos);  // warnings at the top
  EXPECT_NE(dom.find("feasible window"), std::string::npos);  // the shaded band's legend
}

TEST(RecommendCli, WarningsAreInTheJsonOnStderrAndStrictMakesThemExitCode2) {
  TempDir dir;
  const fs::path p = dir.write("spec.json", kQuickSpec);  // criterion "rigid": a warning
  const fs::path out = dir.path / "r.json";
  const RunResult r = recommend(quote(p.string()) + " --out " + quote(out.string()), dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(read_file(out));
  ASSERT_TRUE(j["warnings"].is_array());
  std::vector<std::string> codes;
  for (const auto& w : j["warnings"]) {
    codes.push_back(w["code"].get<std::string>());
    EXPECT_TRUE(w["message"].is_string());
    EXPECT_TRUE(w.contains("motion") && w.contains("field"));
  }
  EXPECT_NE(std::find(codes.begin(), codes.end(), "rigid_criterion"), codes.end());
  // The 0.5 g harmonic is above b/(1.3 h) = 0.31: the criteria disagree, on that motion.
  bool harmonic_named = false;
  for (const auto& w : j["warnings"]) {
    harmonic_named |= w["code"] == "above_safeguard_limit" && w["motion"] == "harmonic_2hz";
  }
  EXPECT_TRUE(harmonic_named) << j["warnings"].dump();
  EXPECT_NE(r.err.find("plinth: warning [rigid_criterion]"), std::string::npos) << r.err;
  EXPECT_TRUE(j["rigid_window"]["feasible"].get<bool>());
  EXPECT_EQ(j["safeguard"]["applied"], false);

  const RunResult strict = recommend(quote(p.string()) + " --strict --out " + quote(out.string()), dir.path);
  EXPECT_EQ(strict.code, 2) << strict.err;
  EXPECT_TRUE(fs::exists(out));  // the answer is still written

  // A spec with no warning: the step alone (D = 0.3 < 0.31) on a roomy shelf, safeguard criterion.
  json quiet = json::parse(kQuickSpec);
  quiet.erase("criterion");
  quiet["motions"] = json::array({quiet["motions"][1]});
  quiet["clearance"] = 0.2;
  const fs::path q = dir.write("quiet.json", quiet.dump());
  const RunResult ok = recommend(quote(q.string()) + " --strict", dir.path);
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_TRUE(json::parse(ok.out)["warnings"].empty()) << ok.out;
  EXPECT_EQ(ok.err.find("warning"), std::string::npos) << ok.err;
}

TEST(RecommendCli, VaseAnswerDoesNotMoveWithTheSearchRange) {
  // examples/recommend_vase.json: nothing lifts the squat vase (D = 0.3 < b/(1.3 h) = 0.615), so
  // the window's top is pad.mu_s.max. The geometric mean with it gave 0.51, 0.72 and 1.13 for
  // max = 1, 2 and 5; the rule (lowest friction with 20 % margin above the worst sensitivity
  // row's mu_lo) gives one answer. Each bound is bracketed to mu_tol on a scan grid that depends
  // on the range, so the answers agree to mu_tol / 0.8.
  TempDir dir;
  json spec = json::parse(read_file(kSource / "examples/recommend_vase.json"));
  std::vector<double> answers;
  for (const double top : {1.0, 2.0, 5.0}) {
    spec["pad"]["mu_s"] = {{"min", 0.05}, {"max", top}};
    const fs::path p = dir.write("vase.json", spec.dump());
    const RunResult r = recommend(quote(p.string()), dir.path);
    ASSERT_EQ(r.code, 0) << r.err;
    const json j = json::parse(r.out);
    ASSERT_TRUE(j["feasible"].get<bool>()) << j["message"];
    EXPECT_EQ(j["governing"]["upper"]["limit"], "search_bound");
    EXPECT_TRUE(j["robust"].get<bool>());
    answers.push_back(j["recommended_mu_s"].get<double>());
  }
  for (double a : answers) EXPECT_NEAR(a, answers[0], 1e-3 / 0.8) << a;
}


// ---- the curator's report ----

double deg(double mu) { return std::atan(mu) * 180.0 / std::numbers::pi; }

TEST(RecommendReport, OpensWithWhatToDoThenRanksPadsWithTheTiltAngles) {
  TempDir dir;
  const fs::path spec = dir.write("spec.json", kQuickSpec);
  const fs::path report = dir.path / "r.html", out = dir.path / "r.json";
  const RunResult r = recommend(quote(spec.string()) + " --out " + quote(out.string()) + " --report " +
                                    quote(report.string()),
                                dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());  // --out given: nothing on stdout
  const json j = json::parse(read_file(out));
  const std::string html = read_file(report);
  // The first section after the title is "What to do", with its three parts, before everything.
  const auto first_h2 = html.find("<h2");
  ASSERT_NE(first_h2, std::string::npos);
  EXPECT_EQ(html.compare(first_h2, 18, "<h2>What to do</h2"), 0) << html.substr(first_h2, 40);
  EXPECT_LT(html.find("<section id=\"what-to-do\""), first_h2);
  const auto todo_end = html.find("</section>");
  for (const char* part : {"What to put under it.", "Why.", "How sure."}) {
    const auto at = html.find(part);
    EXPECT_LT(at, todo_end) << part;
  }
  EXPECT_LT(todo_end, html.find("<h2 id=\"pads\">"));
  EXPECT_LT(html.find("<h2 id=\"pads\">"), html.find("<h2>Response against friction</h2>"));

  // The acceptance test: atan of the window's ends, in degrees, in the JSON and the report, to 0.01 deg.
  ASSERT_TRUE(j["feasible"].get<bool>());
  const double lo = j["mu_s_window"][0].get<double>(), hi = j["mu_s_window"][1].get<double>();
  const json& t = j["acceptance_test"];
  ASSERT_TRUE(t.is_object()) << j.dump();
  EXPECT_NEAR(t["angle_deg"][0].get<double>(), deg(lo), 0.01);
  EXPECT_NEAR(t["angle_deg"][1].get<double>(), deg(hi), 0.01);
  EXPECT_GE(t["repeats"].get<int>(), 3);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(html, m, std::regex("class=\"angle-lo\">([0-9.]+)<")));
  EXPECT_NEAR(std::stod(m[1]), deg(lo), 0.01);
  ASSERT_TRUE(std::regex_search(html, m, std::regex("class=\"angle-hi\">([0-9.]+)<")));
  EXPECT_NEAR(std::stod(m[1]), deg(hi), 0.01);

  // Ranked: every purchasable pad, fitting ones first, then by overlap (falling), then by gap
  // (rising); each entry's overlap and fit recomputed from its range and the window.
  const json& ranked = j["pads_ranked"];
  std::size_t purchasable = 0;
  for (const auto& p : cli::builtin_pad_catalogue()) purchasable += p.purchasable ? 1 : 0;
  ASSERT_EQ(ranked.size(), purchasable);
  for (std::size_t i = 0; i < ranked.size(); ++i) {
    const json& p = ranked[i];
    EXPECT_EQ(p["name"].get<std::string>().rfind("seed_support", 0), std::string::npos) << p;
    const double a = p["mu_s_min"].get<double>(), b = p["mu_s_max"].get<double>();
    EXPECT_EQ(p["fits"].get<bool>(), a >= lo && b <= hi) << p;
    const double overlap = b > a ? std::clamp((std::min(b, hi) - std::max(a, lo)) / (b - a), 0.0, 1.0) : (a >= lo && b <= hi);
    EXPECT_NEAR(p["overlap_fraction"].get<double>(), overlap, 1e-12) << p;
    if (i == 0) continue;
    const json& q = ranked[i - 1];
    EXPECT_GE(q["fits"].get<bool>(), p["fits"].get<bool>());
    if (q["fits"] == p["fits"]) {
      EXPECT_GE(q["overlap_fraction"].get<double>(), p["overlap_fraction"].get<double>());
      if (q["overlap_fraction"] == p["overlap_fraction"]) {
        EXPECT_LE(q["gap"].get<double>(), p["gap"].get<double>());
      }
    }
  }
  // The report shows the nearest pads even when none fits wholly, and says test supports are left out.
  EXPECT_NE(html.find("test-only catalogue entries"), std::string::npos);
  EXPECT_NE(html.find(ranked[0]["name"].get<std::string>()), std::string::npos);
}

TEST(RecommendReport, TestOnlyPadsAreNeverRecommended) {
  TempDir dir;
  json spec = json::parse(kQuickSpec);
  const fs::path p0 = dir.write("spec.json", spec.dump());
  const json first = json::parse(recommend(quote(p0.string()), dir.path).out);
  ASSERT_TRUE(first["feasible"].get<bool>());
  const double lo = first["mu_s_window"][0].get<double>(), hi = first["mu_s_window"][1].get<double>();
  // A test support exactly inside the window, and a pad one can buy well above it.
  spec["catalogue"] = {{"replace", json::array({json{{"name", "test_rig"}, {"mu_s_min", 0.5 * (lo + hi)},
                                                     {"mu_s_max", 0.5 * (lo + hi)}, {"purchasable", false}},
                                                json{{"name", "buyable"}, {"mu_s_min", 2 * hi}, {"mu_s_max", 3 * hi}}})}};
  const fs::path p = dir.write("spec2.json", spec.dump());
  const fs::path report = dir.path / "r.html";
  const RunResult r = recommend(quote(p.string()) + " --report " + quote(report.string()), dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_TRUE(j["pads"].empty()) << j["pads"];
  ASSERT_EQ(j["pads_ranked"].size(), 1u);
  EXPECT_EQ(j["pads_ranked"][0]["name"], "buyable");
  EXPECT_FALSE(j["pads_ranked"][0]["fits"].get<bool>());
  EXPECT_NEAR(j["pads_ranked"][0]["gap"].get<double>(), 1.0, 1e-12);  // 2 hi / hi - 1
  const std::string html = read_file(report);
  EXPECT_EQ(html.find("test_rig"), std::string::npos);
  EXPECT_NE(html.find("No catalogue pad is sure to fit; the nearest are buyable"), std::string::npos);
  // A bad flag names its path.
  spec["catalogue"]["replace"][0]["purchasable"] = "no";
  const fs::path bad = dir.write("bad.json", spec.dump());
  const RunResult e = recommend(quote(bad.string()), dir.path);
  EXPECT_EQ(e.code, 2);
  EXPECT_NE(e.err.find("catalogue.replace[0].purchasable"), std::string::npos) << e.err;
  // The built-in catalogue marks exactly the seed's five supports as test-only.
  int test_only = 0;
  for (const auto& pad : cli::builtin_pad_catalogue()) {
    EXPECT_EQ(pad.purchasable, pad.name.rfind("seed_support_", 0) != 0) << pad.name;
    test_only += pad.purchasable ? 0 : 1;
  }
  EXPECT_EQ(test_only, 5);
}

TEST(RecommendReport, Sha256MatchesTheStandardVectors) {
  // FIPS 180-4 / NIST examples: "", "abc", and the 56-byte message whose padding spills into a
  // second block.
  EXPECT_EQ(cli::sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(cli::sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(cli::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(cli::sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

std::optional<fs::path> records_dir() {
  const char* candidates[] = {std::getenv("PLINTH_RECORDS_DIR"), PLINTH_RECORDS_DIR, "/work/shared/records"};
  for (const char* c : candidates) {
    if (c && fs::is_regular_file(fs::path(c) / "MANIFEST.csv")) return fs::path(c);
  }
  return std::nullopt;
}

TEST(RecommendReport, ConservationRecordHashesEveryFileAndKeepsTheInputsAsTyped) {
  const auto records = records_dir();
  if (!records) GTEST_SKIP() << "no records folder";
  TempDir dir;
  const fs::path at2 = *records / "at2/RSN763_LOMAP_GIL067.AT2";
  json spec = json::parse(kQuickSpec);
  spec["description"] = "Marble bust, inv. 1234";
  spec["object"] = {{"shape", "block"}, {"width", 0.2}, {"height", 0.5}, {"mass", 10}};
  spec["motions"] = json::array({spec["motions"][1], json{{"type", "record"}, {"path", at2.string()}, {"units", "g"}}});
  spec["options"]["curve_points"] = 4;
  const fs::path p = dir.write("bust.json", spec.dump(2));
  const fs::path report = dir.path / "r.html", out = dir.path / "r.json";
  const RunResult r = recommend(quote(p.string()) + " --out " + quote(out.string()) + " --report " + quote(report.string()),
                                dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const json c = json::parse(read_file(out))["conservation_record"];
  EXPECT_EQ(c["description"], "Marble bust, inv. 1234");
  EXPECT_EQ(c["object"], spec["object"]);  // as typed: the width and height, not half-widths
  EXPECT_EQ(c["clearance"], spec["clearance"]);
  EXPECT_EQ(c["spec_file"], p.string());
  EXPECT_EQ(c["criterion"]["name"], "rigid");
  for (const char* key : {"plinth_version", "plinth_commit", "date"}) EXPECT_TRUE(c[key].is_string()) << key;
  // The spec and the record, each hashed as coreutils' sha256sum hashes it.
  ASSERT_EQ(c["files"].size(), 2u);
  const std::string html = read_file(report);
  for (std::size_t i = 0; i < 2; ++i) {
    const fs::path f = c["files"][i]["path"].get<std::string>();
    EXPECT_TRUE(fs::equivalent(f, i == 0 ? p : at2)) << f;
    const RunResult sum = run_shell("sha256sum " + quote(f.string()), dir.path);
    ASSERT_EQ(sum.code, 0);
    EXPECT_EQ(c["files"][i]["sha256"].get<std::string>(), sum.out.substr(0, 64)) << f;
    EXPECT_EQ(c["files"][i]["bytes"].get<std::uintmax_t>(), fs::file_size(f));
    EXPECT_NE(html.find(sum.out.substr(0, 64)), std::string::npos);
  }
  EXPECT_NE(html.find("Record for the conservation file"), std::string::npos);
  EXPECT_NE(html.find("Marble bust, inv. 1234"), std::string::npos);
  EXPECT_NE(html.find("object.width (as typed)"), std::string::npos);
  EXPECT_NE(html.find("@media print"), std::string::npos);
  EXPECT_NE(html.find("size:A4"), std::string::npos);
}

TEST(RecommendReport, PerMotionCsvAndJsonOnStdoutOnlyWithoutOutFiles) {
  TempDir dir;
  const fs::path p = dir.write("spec.json", kQuickSpec);
  const fs::path csv = dir.path / "m.csv";
  const RunResult r = recommend(quote(p.string()) + " --out-csv " + quote(csv.string()), dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;  // an --out* file is given: nothing on stdout
  const json j = json::parse(recommend(quote(p.string()), dir.path).out);
  std::istringstream in(read_file(csv));
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("motion,pga_g,demand_ratio,", 0), 0u) << header;  // header first, units in names
  std::vector<std::string> rows;
  while (std::getline(in, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), j["per_motion"].size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto comma = rows[i].find(',');
    EXPECT_EQ(rows[i].substr(0, comma), j["per_motion"][i]["name"].get<std::string>());
    // The shortest round-trip decimal: reads back to exactly the JSON's double.
    const auto next = rows[i].find(',', comma + 1);
    EXPECT_EQ(std::stod(rows[i].substr(comma + 1, next - comma - 1)), j["per_motion"][i]["pga_g"].get<double>());
  }
}


TEST(RecommendReport, SiteAndFloorChecksStandBesideTheAnswer) {
  // examples/recommend_site_floor.json: seven EC8-compatible records on the third of five floors.
  TempDir dir;
  const fs::path spec = kSource / "examples/recommend_site_floor.json";
  const fs::path out = dir.path / "r.json", report = dir.path / "r.html";
  const RunResult r = recommend(quote(spec.string()) + " --out " + quote(out.string()) + " --report " +
                                    quote(report.string()),
                                dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(read_file(out));
  const json& sc = j["site_checks"];
  ASSERT_TRUE(sc["site"].is_object()) << sc;
  // The same compliance as `plinth motion info` reports for the spec.
  const RunResult info = run_plinth("motion info " + quote(spec.string()), dir.path);
  ASSERT_EQ(info.code, 0) << info.err;
  const json mi = json::parse(info.out);
  EXPECT_EQ(sc["site"]["passes_90_percent_rule"], mi["site"]["passes_90_percent_rule"]);
  EXPECT_EQ(sc["site"]["mean_over_target_min"], mi["site"]["mean_over_target_min"]);
  // One floor check per motion; what the object stands on is the floor motion, so the floor's
  // peak is the per-motion PGA the answer used (same double: the same motion).
  ASSERT_EQ(sc["floors"].size(), j["per_motion"].size());
  const double limit = j["safeguard"]["limit_demand_ratio"].get<double>();
  for (std::size_t i = 0; i < sc["floors"].size(); ++i) {
    const json& f = sc["floors"][i];
    EXPECT_EQ(f["motion"].get<std::string>() + "@floor", j["per_motion"][i]["name"].get<std::string>());
    EXPECT_NEAR(f["floor_pfa_g"].get<double>(), j["per_motion"][i]["pga_g"].get<double>(), 1e-12);
    EXPECT_EQ(f["code_above_safeguard_limit"].get<bool>(), f["code_demand_ratio"].get<double>() > limit);
  }
  EXPECT_NE(read_file(report).find("<h2 id=\"site\">Site hazard and floor</h2>"), std::string::npos);
  // A spec without site or floor has neither.
  const fs::path q = dir.write("q.json", kQuickSpec);
  const json plain = json::parse(recommend(quote(q.string()), dir.path).out);
  EXPECT_TRUE(plain["site_checks"]["site"].is_null());
  EXPECT_TRUE(plain["site_checks"]["floors"].empty());
}

}  // namespace
}  // namespace plinth
