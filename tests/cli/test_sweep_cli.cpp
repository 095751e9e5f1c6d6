// `plinth sweep / merge / fragility`: the sweep driver in memory (spec validation, resume,
// shards, thread-count independence, the Shenton map against theory) and the binary end to end.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <set>
#include <sstream>

#include "cli_helpers.hpp"
#include "closed_forms.hpp"
#include "plinth/spec/result_json.hpp"
#include "plinth/spec/spec.hpp"
#include "sweep_commands.hpp"
#include "plinth/report/sweep_plots.hpp"
#include "plinth/spec/sweep_run.hpp"
#include "plinth/spec/sweep_spec.hpp"

namespace plinth::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;
using namespace plinth::testing;

SweepSpec example_sweep() { return load_sweep_spec(kSource / "examples" / "sweep_mu_gamma.json"); }

// ---- the map against Shenton's theory ---------------------------------------------------------

TEST(SweepMap, ReproducesShentonsRegionsUnderUniformAcceleration) {
  // A constant base acceleration A g for 0.05 s, mu_k = mu_s (Shenton's setting; both on one
  // linked axis), three aspect ratios. Away from the boundaries (1e-3 in A or mu) the first
  // mode must be Shenton's exactly; tests/solver/test_shenton.cpp checks the solver itself,
  // this checks that the grid, the JSON paths and the map's columns carry it through.
  const json spec = json::parse(R"({
    "object": {"shape": "block", "width": 0.1, "height": 0.2, "mass": 1.0},
    "surface": {"mu_s": 0.3, "mu_k": 0.3},
    "motion": {"type": "inline", "dt": 0.05, "accel": [1.0, 1.0], "units": "g"},
    "options": {"stop_at_first_uplift": true, "after_motion": 0},
    "sweep": {"grid": [{"path": ["surface.mu_s", "surface.mu_k"], "from": 0.05, "to": 1.2, "steps": 24},
                       {"path": "motion.scale", "from": 0.05, "to": 1.5, "steps": 30},
                       {"path": "object.width", "values": [0.05, 0.1, 0.2]}],
              "map": "shenton"}})");
  const SweepSpec sweep = parse_sweep_spec(spec, ".");
  ASSERT_EQ(sweep.points, 24u * 30u * 3u);
  SweepRunOptions o;
  o.progress = false;
  const SweepTable table = run_sweep(sweep, o);
  const auto header = split_csv_line(table.header);
  auto col = [&](const std::string& name) { return std::find(header.begin(), header.end(), name) - header.begin(); };
  const auto mu_c = col("surface.mu_s"), a_c = col("motion.pga_g"), mode_c = col("first_mode"), w_c = col("object.width");
  int checked = 0;
  std::set<std::string> modes;
  for (const std::string& row : table.rows) {
    const auto f = split_csv_line(row);
    const double mu = std::stod(f[mu_c]), A = std::stod(f[a_c]), gamma = std::stod(f[w_c]) / 0.2;
    const double edge = std::min({std::abs(A - mu), std::abs(A - gamma), std::abs(mu - gamma),
                                  std::abs(A - shenton_slide_rock_boundary(gamma, mu))});
    if (edge < 1e-3) continue;
    const std::string expected = to_string(report::shenton_mode(gamma, mu, A));
    ASSERT_EQ(f[mode_c], expected) << "gamma=" << gamma << " mu=" << mu << " A=" << A;
    modes.insert(expected);
    ++checked;
  }
  EXPECT_GT(checked, 1800);
  EXPECT_EQ(modes, (std::set<std::string>{"rest", "slide", "rock", "slide_rock"}));  // all four regions covered

  TempDir dir;
  const auto files = report::write_sweep_plots(sweep, table, dir.path);
  ASSERT_EQ(files.size(), 3u);  // one Shenton plane per aspect ratio
  const std::string svg = read_file(files.front());
  EXPECT_THAT(svg, HasSubstr("<svg"));
  EXPECT_THAT(svg, HasSubstr("eq. 3.2"));
}

TEST(SweepMap, SeedEnlargedRegionEdge) {
  // Eq. 3.2's edge is A = gamma up to mu = gamma, where it meets A_sr (A_sr(gamma) = gamma).
  EXPECT_NEAR(shenton_slide_rock_boundary(0.5, 0.5), 0.5, 1e-15);
  EXPECT_EQ(seed_enlarged_slide_rock_edge(0.5, 0.2), 0.5);
  EXPECT_EQ(seed_enlarged_slide_rock_edge(0.5, 0.8), shenton_slide_rock_boundary(0.5, 0.8));
}

// ---- driver ------------------------------------------------------------------------------

TEST(SweepRun, FastOutputCellsEqualTheSummary) {
  // output_cell skips summary_json for the common keys; both must give the same text.
  const RigidBody body = make_body({0.2, 0.6, 10.0});
  const GroundMotion m{"pulse", {0.0, 0.3, 0.6, 3.0}, {0.0, 4.0, 0.0, 0.0}, {}};
  for (double mu : {0.1, 0.9}) {
    SimulationOptions o;
    o.after_motion_s = 1.0;
    const SimulationResult r = simulate(body, Surface{mu, std::nullopt, std::nullopt}, m, o);
    const nlohmann::ordered_json summary = summary_json(r, {});
    for (const auto& item : summary.items()) {
      std::vector<std::pair<std::string, nlohmann::ordered_json>> leaves;
      if (item.value().is_object()) {
        for (const auto& sub : item.value().items()) leaves.emplace_back(item.key() + "." + sub.key(), sub.value());
      } else {
        leaves.emplace_back(item.key(), item.value());
      }
      for (const auto& [key, v] : leaves) {
        std::string expected;
        if (v.is_boolean()) expected = v.get<bool>() ? "true" : "false";
        else if (v.is_number_float()) expected = value_cell(json(v.get<double>()));
        else if (v.is_number()) expected = v.dump();
        else if (v.is_string()) expected = split_csv_line(value_cell(json(v.get<std::string>()))).front();
        const std::string got = output_cell(key, r, {});
        EXPECT_EQ(v.is_string() ? split_csv_line(got).front() : got, expected) << key << " mu " << mu;
      }
    }
  }
}

TEST(SweepRun, TheTableDoesNotDependOnTheThreadCount) {
  const SweepSpec sweep = example_sweep();
  SweepRunOptions o;
  o.progress = false;
  o.threads = 1;
  const std::string one = sweep_csv(run_sweep(sweep, o));
  o.threads = 3;
  EXPECT_EQ(sweep_csv(run_sweep(sweep, o)), one);
  EXPECT_EQ(std::count(one.begin(), one.end(), '\n'), 2 + 24);
}

TEST(SweepRun, ResumeAfterAnInterruptionGivesTheSameTable) {
  TempDir dir;
  const SweepSpec sweep = example_sweep();
  SweepRunOptions o;
  o.progress = false;
  o.threads = 2;
  o.csv = dir.path / "rows.csv";
  const SweepTable full = run_sweep(sweep, o);
  const std::string reference = read_file(*o.csv);
  // On disk: the header-first CSV, and the identity line's content in the sidecar.
  ASSERT_EQ(reference, csv_part(sweep_csv(full)));
  ASSERT_TRUE(reference.starts_with("point,"));
  ASSERT_EQ(read_table_text(*o.csv), sweep_csv(full));
  // An interrupted run: the file cut mid-line, rows in completion order (shuffled here).
  auto lines = split_csv_line("");  // reuse as a vector<string>
  lines.clear();
  std::istringstream in(reference);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::string cut = lines[0] + "\n";
  for (std::size_t i = lines.size() - 1; i >= 1 && cut.size() < reference.size() / 2; --i) cut += lines[i] + "\n";
  cut += lines[5].substr(0, lines[5].size() / 2);  // a row cut short by the interruption
  write_file(*o.csv, cut);
  o.resume = true;
  const SweepTable resumed = run_sweep(sweep, o);
  EXPECT_GT(resumed.computed, 0u);
  EXPECT_LT(resumed.computed, 24u);
  EXPECT_EQ(read_file(*o.csv), reference);
  // Resuming a finished table computes nothing.
  EXPECT_EQ(run_sweep(sweep, o).computed, 0u);
  // The earlier one-file layout (identity line first) is read, and rewritten header-first.
  write_file(*o.csv, sweep_csv(full).substr(0, sweep_csv(full).size() / 2));
  fs::remove(meta_path(*o.csv));
  EXPECT_GT(run_sweep(sweep, o).computed, 0u);
  EXPECT_EQ(read_file(*o.csv), reference);
  EXPECT_TRUE(fs::exists(meta_path(*o.csv)));
  // Another spec's CSV is refused, in either layout; so is a CSV whose sidecar is gone.
  const std::string sidecar = read_file(meta_path(*o.csv));
  json other = json::parse(sidecar);
  other["spec_hash"] = "0000000000000000";
  write_file(meta_path(*o.csv), other.dump());
  EXPECT_THROW(run_sweep(sweep, o), SpecError);
  fs::remove(meta_path(*o.csv));
  EXPECT_THROW(run_sweep(sweep, o), SpecError);
  write_file(*o.csv, "# plinth sweep points=24 rows=24 spec=0000000000000000\n");
  EXPECT_THROW(run_sweep(sweep, o), std::runtime_error);
}

TEST(SweepRun, TheSidecarHoldsTheIdentityAndTheProvenanceAndIsCheckedOnReading) {
  TempDir dir;
  SweepRunOptions o;
  o.progress = false;
  o.csv = dir.path / "rows.csv";
  o.shard = Shard{1, 3};
  const SweepTable t = run_sweep(example_sweep(), o);
  const json meta = json::parse(read_file(meta_path(*o.csv)));
  EXPECT_EQ(meta["kind"], "sweep");
  EXPECT_EQ(meta["points"], 24);
  EXPECT_EQ(meta["rows"], 24);
  EXPECT_EQ(meta["shard"], "1/3");
  EXPECT_EQ(meta["spec_hash"], example_sweep().hash);
  for (const char* key : {"plinth_version", "plinth_commit", "date"}) EXPECT_TRUE(meta[key].is_string()) << key;
  EXPECT_EQ(identity_from_meta_json(meta.dump(), "m"), t.meta);
  // Sidecars plinth cannot have written: refused as input (SpecError, exit 2) naming the file.
  for (const std::string& bad : {std::string("[]"), std::string("{"), std::string(R"({"kind": "sweep"})"),
                                 std::string(R"({"kind": "table", "points": 1, "rows": 1, "spec_hash": "a"})"),
                                 std::string(R"({"kind": "sweep", "points": -1, "rows": 1, "spec_hash": "a"})"),
                                 std::string(R"({"kind": "sweep", "points": 1, "rows": 1, "spec_hash": "a b"})"),
                                 std::string(R"({"kind": "sweep", "points": 1, "rows": 1, "spec_hash": "a", "shard": "1/2\n"})")}) {
    try {
      identity_from_meta_json(bad, "x.csv.meta.json");
      ADD_FAILURE() << bad;
    } catch (const SpecError& e) {
      EXPECT_THAT(e.what(), HasSubstr("x.csv.meta.json: ")) << bad;
    }
  }
}

TEST(SweepRun, ShardsMergeIntoTheSerialTable) {
  const SweepSpec sweep = example_sweep();
  SweepRunOptions o;
  o.progress = false;
  const std::string serial = sweep_csv(run_sweep(sweep, o));
  std::vector<std::pair<std::string, std::string>> parts;
  for (int i = 0; i < 3; ++i) {
    o.shard = Shard{i, 3};
    parts.emplace_back("shard" + std::to_string(i), sweep_csv(run_sweep(sweep, o)));
    EXPECT_THAT(parts.back().second, HasSubstr("shard=" + std::to_string(i) + "/3"));
  }
  std::swap(parts[0], parts[2]);  // order of the files does not matter
  EXPECT_EQ(merge_sweep_csv(parts), serial);
  EXPECT_EQ(sweep_json(merge_sweep_csv(parts)), sweep_json(serial));
  auto missing = parts;
  missing.pop_back();
  try {
    merge_sweep_csv(missing);
    ADD_FAILURE() << "a missing shard must fail";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("rows are missing"));
  }
  auto twice = parts;
  twice.push_back(parts[1]);
  EXPECT_THROW(merge_sweep_csv(twice), std::runtime_error);
}

// Found by fuzz_resume: a header that ends at "motion_index" has no room for the motion and
// output columns; it must be refused as input (SpecError, exit 2), not overrun.
TEST(SweepRun, AHeaderWithoutTheMotionColumnIsRefused) {
  const std::string csv = "# plinth sweep points=1 rows=1 spec=0123456789abcdef\npoint,surface.mu_s,motion_index\n";
  EXPECT_THROW(sweep_json(csv), plinth::SpecError);
  EXPECT_THROW(merge_sweep_csv({{"a.csv", csv}}), plinth::SpecError);
}

TEST(SweepSpecs, InvalidPathsAndEmptyRangesFailWithTheirName) {
  json base = json::parse(read_file(kSource / "examples" / "sweep_mu_gamma.json"));
  base["sweep"].erase("plots");  // they name the example's axes
  auto error_of = [&](const json& grid) {
    json spec = base;
    spec["sweep"]["grid"] = grid;
    try {
      parse_sweep_spec(spec, kSource / "examples");
    } catch (const SpecError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error_of({{"surface.mu", {{"values", {0.1}}}}}), HasSubstr("surface.mu: unknown key"));
  EXPECT_THAT(error_of({{"surface.mu_s.x", {{"values", {0.1}}}}}), HasSubstr("surface.mu_s is a value"));
  EXPECT_THAT(error_of({{"objekt.width", {{"values", {0.1}}}}}), HasSubstr("objekt"));
  EXPECT_THAT(error_of({{"motions[2].scale", {{"values", {0.1}}}}}), HasSubstr("motions"));
  EXPECT_THAT(error_of({{"surface..mu_s", {{"values", {0.1}}}}}), HasSubstr("not a field path"));
  EXPECT_THAT(error_of({{"surface.mu_s", {{"from", 0.1}, {"to", 0.5}, {"steps", 0}}}}),
              HasSubstr("sweep.grid.surface.mu_s.steps"));
  EXPECT_THAT(error_of({{"surface.mu_s", {{"values", json::array()}}}}), HasSubstr("empty range"));
  EXPECT_THAT(error_of({{"surface.mu_s", json::array()}}), HasSubstr("sweep.grid.surface.mu_s: is an empty range"));
  // A value that is invalid at one point names the point.
  EXPECT_THAT(error_of({{"surface.mu_s", {{"values", {0.3, -1.0}}}}}), HasSubstr("point 1 (surface.mu_s=-1)"));
  json bad_output = base;
  bad_output["sweep"]["outputs"] = {"max_theta"};
  EXPECT_THROW(parse_sweep_spec(bad_output, "."), SpecError);
  bad_output["sweep"]["outputs"] = {"time_in_mode"};
  EXPECT_THROW(parse_sweep_spec(bad_output, "."), SpecError);
}

TEST(SweepSpecs, PointsReReadOnlyTheirSectionsYetEqualAWholeParse) {
  // Without motion axes a point re-reads only the sections its axes set (object, surface,
  // options, initial) into the parsed base; each must equal a whole parse of its point JSON.
  // The height axis moves the "top" point the options derive from the body.
  const json spec = json::parse(R"({
    "object": {"shape": "block", "width": 0.3, "height": 1.0, "mass": 20.0},
    "surface": {"mu_s": 0.5, "mu_k": 0.4},
    "motion": {"type": "one_sine", "amplitude": 0.4, "units": "g", "frequency": 2.0},
    "options": {"after_motion": 1.0, "histories": ["theta", "top_acceleration"], "history_dt": 0.05},
    "initial": {"theta": 0.01},
    "sweep": {"grid": [{"path": "object.height", "values": [0.8, 1.5]},
                       {"path": ["surface.mu_s", "surface.mu_k"], "values": [0.15, 0.6]},
                       {"path": "options.rtol", "values": [1e-6, 1e-9]},
                       {"path": "initial.x_dot", "values": [0.0, 0.05]}],
              "outputs": ["first_mode", "max_theta_over_alpha", "max_abs_slide"]}})");
  json height_only = spec;  // the options are then re-read only because the body changed
  height_only["sweep"]["grid"] = json::array({spec["sweep"]["grid"][0]});
  for (const json& s : {spec, height_only}) {
    const SweepSpec sweep = parse_sweep_spec(s, ".");
    ASSERT_EQ(sweep.points, s["sweep"]["grid"].size() == 4 ? 16u : 2u);
    for (std::size_t p = 0; p < sweep.points; ++p) {
      const SimulateSpec whole = parse_simulate_spec(point_json(sweep, p), ".");
      const SimulateSpec& read = sweep.point_specs[p];
      const SimulationResult a = simulate(whole.body, whole.surface, whole.motions[0], whole.options);
      const SimulationResult b = simulate(read.body, read.surface, sweep.motions[0], read.options);
      EXPECT_EQ(summary_json(b, read.options.points).dump(), summary_json(a, whole.options.points).dump()) << p;
      EXPECT_EQ(b.history.names, a.history.names) << p;
      EXPECT_EQ(b.history.columns, a.history.columns) << p;
    }
  }
  // A combination that only the cross-section checks catch still fails with its point.
  json bad = spec;
  bad["sweep"]["grid"] = json::array({{{"path", "options.overturn_angle"}, {"values", {0.5, 0.0078125}}}});
  try {
    parse_sweep_spec(bad, ".");
    ADD_FAILURE() << "no error";
  } catch (const SpecError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("point 1 (options.overturn_angle=0.0078125): initial.theta"));
  }
}

// ---- rocking spectra in the terms of the closed forms ---------------------------------------

TEST(SweepSpectrum, RatioAxesReachTheOneSineOverturningThreshold) {
  // A block of b = 0.1, h = 1 (as in test_pulses.cpp), linearised rocking, one-sine pulse at
  // omega_p / p = 4: 1 % below the closed-form amplitude it does not overturn without an impact,
  // 1 % above it does (the solver meets the closed form to 1e-4 there).
  const RigidBody body = make_body({0.2, 2.0, 1.0});
  const double alpha = corner_alpha(body, Corner::Right), p = frequency_parameter(body, Corner::Right);
  const double ratio = 4.0, w = ratio * p;
  const double exact = one_sine_no_impact_threshold(alpha, p, w) / (kStandardGravity * std::tan(alpha));
  json spec = json::parse(R"({
    "object": {"shape": "block", "width": 0.2, "height": 2.0, "mass": 1.0},
    "surface": {"mu_s": 2.0, "mu_k": 2.0, "restitution": 0.9},
    "motion": {"type": "one_sine", "amplitude": 0.1, "units": "g", "duration": 1.0},
    "options": {"rocking": "linearized", "rtol": 1e-10, "atol": 1e-12, "after_motion": 0.5},
    "sweep": {"grid": [{"path": "motion.frequency_ratio", "values": [4.0]},
                       {"path": "motion.amplitude_ratio", "values": []}],
              "outputs": ["overturned", "impacts", "max_theta_over_alpha"],
              "plots": [{"x": "motion.frequency_ratio", "y": "max_theta_over_alpha", "series": "motion.amplitude_ratio"}]}})");
  spec["motion"]["dt"] = 2 * M_PI / w / 2000;
  spec["sweep"]["grid"][1]["values"] = {0.99 * exact, 1.01 * exact};
  const SweepSpec sweep = parse_sweep_spec(spec, ".");
  // The ratio becomes the frequency (Hz) and the amplitude (g) of the point's motion.
  const json point = point_json(sweep, 1);
  EXPECT_NEAR(point["motion"]["frequency"].get<double>() * 2 * M_PI, w, 1e-12 * w);
  EXPECT_NEAR(point["motion"]["amplitude"].get<double>(), 1.01 * exact * std::tan(alpha), 1e-15);
  EXPECT_FALSE(point["motion"].contains("duration"));
  SweepRunOptions o;
  o.progress = false;
  const SweepTable table = run_sweep(sweep, o);
  ASSERT_EQ(table.rows.size(), 2u);
  const auto below = split_csv_line(table.rows[0]), above = split_csv_line(table.rows[1]);
  EXPECT_FALSE(below[5] == "true" && below[6] == "0") << table.rows[0];
  EXPECT_EQ(above[5], "true") << table.rows[1];
  EXPECT_EQ(above[6], "0") << table.rows[1];
  const auto figures = report::sweep_figures(sweep, table);
  ASSERT_EQ(figures.size(), 1u);
  EXPECT_THAT(figures[0].second.axes.x_label, HasSubstr("omega_p / p"));
  // A plain field of the same motion cannot vary as well.
  spec["sweep"]["grid"].push_back({{"path", "motion.frequency"}, {"values", {1.0}}});
  EXPECT_THROW(parse_sweep_spec(spec, "."), SpecError);
}

// ---- fragility: streamed, resumed, sharded --------------------------------------------------

TEST(FragilityRuns, ResumeAndShardsPlusMergeEqualTheSerialRun) {
  TempDir dir;
  const fs::path spec_path = kSource / "examples" / "fragility_default.json";
  json text = read_json_file(spec_path);
  text["fragility"]["levels"] = {0.3, 0.8};  // 16 runs: enough to resume and shard, fast under ASan
  const FragilitySpec spec = parse_fragility_spec(text, kSource / "examples");
  const std::vector<double> im = record_intensities(spec.sim.motions, spec.options.measure);
  SweepRunOptions o;
  o.progress = false;
  o.threads = 2;
  o.csv = dir.path / "runs.csv";
  const SweepTable serial = run_rows(fragility_job(spec, im), o);
  const std::string reference = read_file(*o.csv);
  const std::string reference_json = fragility_json(spec, fragility_from_table(spec, im, serial)).dump();
  ASSERT_EQ(std::count(reference.begin(), reference.end(), '\n'), 1 + 16);  // header first, no metadata line

  // Interrupted: a third of the runs in completion order, the last one cut short.
  std::vector<std::string> lines;
  std::istringstream in(reference);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::string cut = lines[0] + "\n";
  for (std::size_t i = 16; i >= 11; --i) cut += lines[i] + "\n";
  cut += lines[6].substr(0, 20);
  write_file(*o.csv, cut);
  o.resume = true;
  const SweepTable resumed = run_rows(fragility_job(spec, im), o);
  EXPECT_EQ(resumed.computed, 16u - 6u);
  EXPECT_EQ(read_file(*o.csv), reference);
  EXPECT_EQ(fragility_json(spec, fragility_from_table(spec, im, resumed)).dump(), reference_json);

  // Shards split the records; their merge is the serial table and gives the serial analysis.
  std::vector<std::pair<std::string, std::string>> parts;
  o.resume = false;
  for (int i = 0; i < 3; ++i) {
    o.shard = Shard{i, 3};
    o.csv = dir.path / ("runs" + std::to_string(i) + ".csv");
    run_rows(fragility_job(spec, im), o);
    parts.emplace_back(o.csv->string(), read_table_text(*o.csv));
  }
  const std::string merged = merge_sweep_csv(parts);
  EXPECT_EQ(csv_part(merged), reference);
  EXPECT_EQ(sweep_json(merged).begin().key(), "fragility");
}

TEST(FragilityRuns, SlideClearanceByDirection) {
  FragilityRun run;
  run.max_slide_right = 0.03;
  run.max_slide_left = 0.01;
  EXPECT_TRUE(exceeds(run, {"edge", LimitKind::Slide, 0.02}));
  EXPECT_TRUE(exceeds(run, {"edge", LimitKind::Slide, 0.05, 0.005}));  // the left one is exceeded
  EXPECT_FALSE(exceeds(run, {"edge", LimitKind::Slide, 0.05, 0.02}));
  json spec = json::parse(read_file(kSource / "examples" / "fragility_default.json"));
  spec["fragility"]["limit_states"] = {{{"kind", "slide"}, {"clearance", {{"left", 0.02}, {"right", 0.1}}}}};
  const FragilitySpec f = parse_fragility_spec(spec, kSource / "examples");
  ASSERT_EQ(f.options.limit_states.size(), 1u);
  EXPECT_EQ(f.options.limit_states[0].threshold, 0.1);
  EXPECT_EQ(f.options.limit_states[0].threshold_left, 0.02);
  spec["fragility"]["limit_states"][0]["clearance"] = {{"left", 0.02}};
  EXPECT_THROW(parse_fragility_spec(spec, kSource / "examples"), SpecError);
}

// ---- the binary ----------------------------------------------------------------------------

// --progress draws on stderr although it is not a terminal (a log gets a line a second after
// the reporter's 1 s delay), and changes no output byte. 750 rows of a 40 s harmonic take 1.4 s
// in Release on one thread here; the line is only required when the run outlasted the delay.
TEST(SweepBinary, ProgressOnRequestWhenStderrIsNotATerminal) {
  TempDir dir;
  const fs::path spec = dir.write("long.json", R"({"object": {"shape": "block", "width": 0.1, "height": 0.2, "mass": 5.0},
 "surface": {"mu_s": 0.3},
 "motion": {"type": "harmonic", "displacement_amplitude": 0.0015, "frequency": 9.2, "duration": 40.0, "ramp": 0.2},
 "sweep": {"grid": {"surface.mu_s": {"from": 0.1, "to": 0.8, "steps": 250}, "object.width": {"values": [0.05, 0.1, 0.2]}}}})");
  const auto t0 = std::chrono::steady_clock::now();
  RunResult r = run_plinth("sweep " + spec.string() + " --threads 1 --progress --out-csv " + (dir.path / "p.csv").string(), dir.path);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(r.code, 0) << r.err;
  if (seconds > 1.2) {
    EXPECT_THAT(r.err, HasSubstr("sweep: rows ")) << seconds << " s";
  }
  r = run_plinth("sweep " + spec.string() + " --threads 1 --out-csv " + (dir.path / "q.csv").string(), dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(read_file(dir.path / "p.csv"), read_file(dir.path / "q.csv"));
}

TEST(SweepBinary, SweepShardMergeResumeAndJson) {
  TempDir dir;
  const std::string spec = "'" + (kSource / "examples" / "sweep_mu_gamma.json").string() + "'";
  const fs::path d = dir.path;
  RunResult r = run_plinth("sweep " + spec + " --out-csv " + (d / "s.csv").string() + " --out-json " +
                         (d / "s.json").string() + " --plots " + (d / "plots").string() + " --threads 2",
                     d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // no progress bar when stderr is not a terminal
  EXPECT_TRUE(fs::exists(d / "plots" / "rocking_vs_mu.svg"));
  const json j = json::parse(read_file(d / "s.json"));
  ASSERT_EQ(j["rows"].size(), 24u);
  EXPECT_EQ(j["rows"][0]["point"], 0);
  EXPECT_TRUE(j["rows"][0]["outputs"]["overturned"].is_boolean());
  for (int i = 0; i < 2; ++i) {
    r = run_plinth("sweep " + spec + " --shard " + std::to_string(i) + "/2 --out-csv " +
                       (d / ("p" + std::to_string(i) + ".csv")).string(),
                   d);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  r = run_plinth("merge " + (d / "p1.csv").string() + " " + (d / "p0.csv").string() + " --out " + (d / "m.csv").string() +
                     " --out-json " + (d / "m.json").string(),
                 d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_file(d / "m.csv"), read_file(d / "s.csv"));
  EXPECT_EQ(read_file(d / "m.json"), read_file(d / "s.json"));
  r = run_plinth("merge " + (d / "p1.csv").string() + " --out " + (d / "x.csv").string(), d);
  EXPECT_EQ(r.code, 2);  // an input error (a shard missing)
  EXPECT_THAT(r.err, HasSubstr("missing"));
  // Resume: cut the finished CSV in the middle of a line and continue.
  const std::string full = read_file(d / "s.csv");
  write_file(d / "s.csv", full.substr(0, full.size() * 2 / 3));
  r = run_plinth("sweep " + spec + " --resume --out-csv " + (d / "s.csv").string(), d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_file(d / "s.csv"), full);
  // JSON to stdout when no file is asked for.
  r = run_plinth("sweep " + spec + " --threads 1", d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, read_file(d / "s.json"));
}

TEST(SweepBinary, ShentonMapExampleWritesItsPlane) {
  TempDir dir;
  const RunResult r = run_plinth("sweep '" + (kSource / "examples" / "map_shenton.json").string() + "' --out-csv " +
                                         (dir.path / "map.csv").string() + " --plots " + (dir.path / "plots").string(),
                                     dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir.path / "plots" / "shenton_gamma_0.5.svg"));
  const std::string csv = read_file(dir.path / "map.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 60 * 60);  // header first, metadata in the sidecar
}

TEST(SweepBinary, InvalidSweepFailsBeforeAnyWork) {
  TempDir dir;
  json spec = json::parse(read_file(kSource / "examples" / "sweep_mu_gamma.json"));
  spec["sweep"].erase("plots");
  spec["sweep"]["grid"] = {{"surface.mu_s", {{"values", {0.1, 0.2}}}}, {"object.widht", {{"values", {0.1}}}}};
  write_file(dir.path / "bad.json", spec.dump());
  RunResult r = run_plinth("sweep " + (dir.path / "bad.json").string() + " --out-csv " + (dir.path / "o.csv").string(), dir.path);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("object.widht"));
  EXPECT_FALSE(fs::exists(dir.path / "o.csv"));  // nothing written, nothing run
  r = run_plinth("sweep " + (kSource / "examples" / "sweep_mu_gamma.json").string() + " --shard 2/2", dir.path);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("--shard"));
}

TEST(SweepBinary, FragilityOfTheDefaultSet) {
  TempDir dir;
  const fs::path d = dir.path;
  const RunResult r = run_plinth("fragility '" + (kSource / "examples" / "fragility_default.json").string() + "' --out-csv " +
                               (d / "f.csv").string() + " --out-json " + (d / "f.json").string() + " --plots " +
                               (d / "plots").string(),
                           d);
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(read_file(d / "f.json"));
  ASSERT_EQ(j["levels"].size(), 8u);
  ASSERT_EQ(j["records"].size(), 8u);
  ASSERT_EQ(j["limit_states"].size(), 4u);
  const auto& uplift = j["limit_states"][0]["fraction"];
  const auto& overturn = j["limit_states"][2]["fraction"];
  for (std::size_t l = 0; l < 8; ++l) {
    EXPECT_GE(uplift[l].get<double>(), overturn[l].get<double>());  // overturning needs uplift
  }
  // Below the uplift acceleration g b/h = 0.33 g nothing can rock.
  EXPECT_EQ(uplift[0].get<double>(), 0.0);
  EXPECT_EQ(uplift[2].get<double>(), 0.0);
  EXPECT_EQ(j["runs"].size(), 64u);
  EXPECT_TRUE(fs::exists(d / "plots" / "fragility.svg"));
  const std::string csv = read_file(d / "f.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 9);
}

}  // namespace
}  // namespace plinth::cli
