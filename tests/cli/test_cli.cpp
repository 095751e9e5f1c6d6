// The plinth executable end to end (through the built binary), plus the cli library's spec
// options and output formatting. Physics belongs to the solver tests; these check plumbing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "plinth/spec/result_json.hpp"
#include "plinth/spec/run_files.hpp"
#include "plinth/spec/spec.hpp"
#include "cli_helpers.hpp"
#include "plinth/spec/spec_options.hpp"
#include "test_support.hpp"

namespace plinth {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using namespace plinth::testing;

const std::vector<std::string> kSummaryKeys{
    "max_abs_theta",  "max_theta_over_alpha", "overturned",      "overturn_time",     "max_abs_slide",
    "max_slide_right", "max_slide_left", "residual_slide", "slide_path",           "impacts",         "time_in_mode",      "first_mode",
    "first_slip_time", "first_uplift_time",   "peak_abs_acceleration", "peak_point_acceleration", "energy",
    "tolerances",     "termination",          "message",         "end_time"};

void expect_summary(const json& s) {
  for (const auto& k : kSummaryKeys) EXPECT_TRUE(s.contains(k)) << "missing " << k;
  for (const auto& k : {"rest", "slide", "rock", "slide_rock", "flight"}) EXPECT_TRUE(s["time_in_mode"].contains(k)) << k;
  for (const auto& k : {"input", "friction", "impact", "final", "initial", "balance_error"}) {
    EXPECT_TRUE(s["energy"].contains(k)) << k;
  }
  for (const auto& k : {"rtol", "atol", "event_tol", "zeno_tail", "rocking", "steps", "rejected_steps",
                        "rhs_evaluations"}) {
    EXPECT_TRUE(s["tolerances"].contains(k)) << k;
  }
  EXPECT_TRUE(s["overturned"].is_boolean());
  EXPECT_TRUE(s["termination"].is_string());
}

// --- the binary ------------------------------------------------------------------------

TEST(CliBinary, Version) {
  const RunResult r = run_plinth("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_TRUE(std::regex_match(r.out, std::regex("plinth [0-9]+\\.[0-9]+\\.[0-9]+\n"))) << r.out;
}

TEST(CliBinary, UsageErrorsExitTwo) {
  RunResult r = run_plinth("");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, StartsWith("plinth: error: "));
  r = run_plinth("simulate --bogus x.json");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, StartsWith("plinth: error: "));
  r = run_plinth("frobnicate");
  EXPECT_EQ(r.code, 2);
}

// Examples that read real records reach them through ../../shared/records relative to
// examples/; in a checkout without that sibling folder they cannot run.
bool records_reachable(const fs::path& example) {
  return read_file(example).find("shared/records") == std::string::npos ||
         fs::exists(kSource / ".." / "shared" / "records" / "MANIFEST.csv");
}

TEST(CliBinary, SimulateEveryExample) {
  for (const auto& entry : fs::directory_iterator(kSource / "examples")) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().string());
    // Only simulate specs: the other commands' examples have keys simulate rejects and are
    // run by their own tests.
    bool simulate_spec = true;
    const json example = json::parse(read_file(entry.path()));
    for (const auto& [key, value] : example.items())
      simulate_spec &= key == "object" || key == "surface" || key == "motion" || key == "motions" ||
                       key == "options" || key == "initial" || key == "description" || key == "orientation" ||
                       key == "orientations";
    if (!simulate_spec) continue;
    if (!records_reachable(entry.path())) continue;
    const RunResult r = run_plinth("simulate " + quote(entry.path().string()));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const json out = json::parse(r.out);
    const json spec = json::parse(read_file(entry.path()));
    if (spec.contains("motions")) {
      ASSERT_TRUE(out["motions"].is_array());
      ASSERT_FALSE(out["motions"].empty());
      for (const auto& m : out["motions"]) {
        EXPECT_TRUE(m["name"].is_string());
        expect_summary(m);
      }
    } else {
      expect_summary(out);
      const bool events = spec.contains("options") && spec["options"].value("events", false);
      EXPECT_EQ(out.contains("events"), events);
    }
  }
}

TEST(CliBinary, EveryOtherExampleRunsWithItsCommand) {
  // The examples of recommend, calibrate, sweep and fragility, each through its own command,
  // recognised by the key that only that command accepts; each must exit 0 with JSON.
  int ran = 0;
  for (const auto& entry : fs::directory_iterator(kSource / "examples")) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().string());
    const json example = json::parse(read_file(entry.path()));
    std::string command;
    if (example.contains("clearance")) command = "recommend";
    if (example.contains("measured")) command = "calibrate";
    if (example.contains("sweep")) command = "sweep";
    if (example.contains("fragility")) command = "fragility";
    if (command.empty()) continue;
    if (!records_reachable(entry.path())) continue;
    const RunResult r = run_plinth(command + " " + quote(entry.path().string()) + (command == "calibrate" ? "" : " --threads 2"));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(json::accept(r.out)) << command;
    ++ran;
  }
  EXPECT_GE(ran, 9);
}

TEST(CliBinary, OutAndHistoriesWriteFiles) {
  TempDir dir;
  const fs::path out = dir.path / "summary.json", csv = dir.path / "h.csv";
  const RunResult r = run_plinth("simulate " + quote((kSource / "examples/seed_rocking_bp1.json").string()) + " --out " +
                       quote(out.string()) + " --histories " + quote(csv.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "");  // the summary went to the file
  const json s = json::parse(read_file(out));
  expect_summary(s);
  EXPECT_TRUE(s["peak_point_acceleration"].contains("top"));  // added by "top_acceleration"
  ASSERT_TRUE(s.contains("events"));
  for (const auto& k : {"time", "kind", "mode_before", "mode_after", "pivot_before", "pivot_after", "state"}) {
    EXPECT_TRUE(s["events"][0].contains(k)) << k;
  }
  std::istringstream lines(read_file(csv));
  std::string header, row;
  std::getline(lines, header);
  EXPECT_THAT(header, StartsWith("t_s,"));  // columns with units
  for (const auto& col : {"theta", "x", "mode", "top"}) EXPECT_THAT(header, HasSubstr(col));
  ASSERT_TRUE(std::getline(lines, row));
  EXPECT_EQ(std::count(row.begin(), row.end(), ','), std::count(header.begin(), header.end(), ','));
  EXPECT_FALSE(fs::exists(out.string() + ".tmp"));
  EXPECT_FALSE(fs::exists(csv.string() + ".tmp"));
}

TEST(CliBinary, SeveralMotionsShareOneHistoryFileWithAMotionColumn) {
  TempDir dir;
  const fs::path spec = dir.write("two.json", R"({
    "object": {"shape": "block", "width": 0.2, "height": 0.6, "mass": 12},
    "surface": {"mu_s": 0.3},
    "motions": [
      {"type": "harmonic", "name": "a", "frequency": 2, "acceleration_amplitude": 0.1, "units": "g", "duration": 1},
      {"type": "harmonic", "name": "b", "frequency": 3, "acceleration_amplitude": 0.1, "units": "g", "duration": 1}],
    "options": {"histories": ["theta", "x"], "after_motion": 0}})");
  const fs::path csv = dir.path / "h.csv";
  const RunResult r = run_plinth("simulate " + quote(spec.string()) + " --histories " + quote(csv.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const json out = json::parse(r.out);
  ASSERT_EQ(out["motions"].size(), 2u);
  EXPECT_EQ(out["motions"][0]["name"], "a");
  EXPECT_EQ(out["motions"][1]["name"], "b");
  const std::string text = read_file(csv);
  EXPECT_THAT(text, StartsWith("motion,t_s,"));
  EXPECT_THAT(text, HasSubstr("\na,"));
  EXPECT_THAT(text, HasSubstr("\nb,"));
}

TEST(CliBinary, BadSpecExitsTwoNamesThePathAndWritesNothing) {
  TempDir dir;
  const fs::path spec = dir.write("bad.json", R"({
    "object": {"shape": "block", "width": 0.2, "height": 0.6, "mass": 12},
    "surface": {"mu_s": 0.35, "mu_k": 0.5},
    "motion": {"type": "harmonic", "frequency": 2, "displacement_amplitude": 0.001, "duration": 1}})");
  const fs::path out = dir.path / "out.json", csv = dir.path / "h.csv";
  const RunResult r = run_plinth("simulate " + quote(spec.string()) + " --out " + quote(out.string()) + " --histories " +
                       quote(csv.string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "plinth: error: surface.mu_k: 0.5 is larger than mu_s 0.35; kinetic friction must not exceed "
                   "static friction\n");
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(csv));
  EXPECT_FALSE(fs::exists(out.string() + ".tmp"));
}

TEST(CliBinary, InputErrorsExitTwoWithOneLine) {
  TempDir dir;
  const auto check = [&](const std::string& args, const std::string& part) {
    SCOPED_TRACE(args);
    const RunResult r = run_plinth(args);
    EXPECT_EQ(r.code, 2);
    EXPECT_THAT(r.err, StartsWith("plinth: error: "));
    EXPECT_THAT(r.err, HasSubstr(part));
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  };
  check("simulate " + quote(dir.write("syntax.json", "{\n \"object\": ,\n}").string()), "line 2");
  check("simulate " + quote((dir.path / "missing.json").string()), "no such file");
  check("simulate " + quote(dir.path.string()), "is a directory");
  check("simulate " + quote(dir.write("typo.json", R"({"objects": {}})").string()), "objects: unknown key");
  check("simulate " + quote(dir.write("rec.json", R"({
    "object": {"shape": "block", "width": 0.2, "height": 0.6, "mass": 12}, "surface": {"mu_s": 0.3},
    "motions": [{"type": "record", "path": "nope.AT2"}]})").string()),
        "motions[0].path: ");
  const fs::path nan_rec = dir.write("nan.txt", "0 0\n0.01 nan\n0.02 0\n");
  check("motion info " + quote(nan_rec.string()) + " --units g", "record.path: ");
  check("motion info " + quote(nan_rec.string()), "record.path: ");  // two-column files need units
}

TEST(CliBinary, AMissingOutputFolderExitsTwoBeforeTheRunAndLeavesNoFile) {
  TempDir dir;
  const fs::path csv = dir.path / "h.csv";
  const RunResult r = run_plinth("simulate " + quote((kSource / "examples/free_rocking.json").string()) + " --histories " +
                       quote(csv.string()) + " --out " + quote((dir.path / "no/such/dir/out.json").string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, StartsWith("plinth: error: --out "));
  EXPECT_THAT(r.err, HasSubstr("does not exist"));
  EXPECT_FALSE(fs::exists(csv));
  EXPECT_FALSE(fs::exists(csv.string() + ".tmp"));
}

TEST(CliBinary, AFailedWriteExitsOneWithTheReasonAndLeavesNoFile) {
  // /dev/full accepts the open and fails the write (ENOSPC), as a full disk does.
  if (!fs::is_character_file("/dev/full")) GTEST_SKIP() << "no /dev/full";
  TempDir dir;
  const fs::path csv = dir.path / "h.csv";
  const RunResult r = run_plinth("simulate " + quote((kSource / "examples/free_rocking.json").string()) + " --histories " +
                       quote(csv.string()) + " --out /dev/full");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, StartsWith("plinth: error: /dev/full: cannot write: "));
  EXPECT_THAT(r.err, HasSubstr("No space left"));
  EXPECT_FALSE(fs::exists(csv));
  EXPECT_FALSE(fs::exists(csv.string() + ".tmp"));
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST(CliBinary, MotionInfoOnARealAt2Record) {
  const auto records = records_dir();
  if (!records) GTEST_SKIP() << "shared records folder not found";
  const RunResult r = run_plinth("motion info " + quote((*records / "at2/RSN763_LOMAP_GIL067.AT2").string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["name"], "RSN763_LOMAP_GIL067");
  EXPECT_EQ(j["samples"], 7999);
  EXPECT_NEAR(j["duration"].get<double>(), 39.99, 1e-9);
  EXPECT_NEAR(j["pga_g"].get<double>(), 0.3585, 5e-4);  // MANIFEST.csv
  EXPECT_NEAR(j["pga"].get<double>(), j["pga_g"].get<double>() * kStandardGravity, 1e-12);
  for (const auto& k : {"pga_time", "pgv", "pgd", "arias_intensity", "significant_duration"}) {
    EXPECT_TRUE(j[k].is_number()) << k;
  }
  // Explicit units agree with the header; the wrong ones are an input error.
  EXPECT_EQ(run_plinth("motion info " + quote((*records / "at2/RSN763_LOMAP_GIL067.AT2").string()) + " --units g").code, 0);
  EXPECT_EQ(run_plinth("motion info " + quote((*records / "at2/RSN763_LOMAP_GIL067.AT2").string()) + " --units m/s2").code,
            2);
}

TEST(CliBinary, MotionInfoOnASpec) {
  RunResult r = run_plinth("motion info " + quote((kSource / "examples/default_set.json").string()));
  ASSERT_EQ(r.code, 0) << r.err;
  json j = json::parse(r.out);
  ASSERT_TRUE(j["motions"].is_array());
  EXPECT_EQ(j["motions"].size(), 8u);
  for (const auto& m : j["motions"]) EXPECT_NEAR(m["pga_g"].get<double>(), 0.3, 1e-9);
  r = run_plinth("motion info " + quote((kSource / "examples/seed_rocking_bp1.json").string()));
  ASSERT_EQ(r.code, 0) << r.err;
  j = json::parse(r.out);
  // 1.5 mm at 9.2 Hz: (2 pi f)^2 D.
  const double a = std::pow(2.0 * M_PI * 9.2, 2) * 0.0015;
  EXPECT_NEAR(j["pga"].get<double>(), a, 1e-9 * a);
  EXPECT_EQ(j["name"], "table_9.2hz");
}

// --- spec options (library) ------------------------------------------------------------

template <class F>
void expect_spec_error(F&& f, const std::string& prefix, const std::string& part = "") {
  try {
    f();
    ADD_FAILURE() << "expected SpecError starting with \"" << prefix << "\"";
  } catch (const SpecError& e) {
    EXPECT_THAT(std::string(e.what()), StartsWith(prefix));
    EXPECT_THAT(std::string(e.what()), HasSubstr(part));
  }
}

RigidBody body() { return make_body(BlockGeometry{0.2, 0.6, 12.0}); }

TEST(CliSpecOptions, EveryOptionReachesSimulationOptions) {
  const json j = {{"rtol", 1e-6},
                  {"atol", 1e-9},
                  {"event_tol", 1e-8},
                  {"max_events", 1000},
                  {"rocking", "linearized"},
                  {"gravity", 9.81},
                  {"overturn_angle", 1.0},
                  {"stop_on_overturn", false},
                  {"stop_at_first_uplift", true},
                  {"after_motion", 2.0},
                  {"zeno_tail", 1e-5},
                  {"events", true},
                  {"points", {{{"name", "nose"}, {"x", 0.05}, {"y", 0.5}}}},
                  {"histories", {"theta", "mode", "top_acceleration", "nose_acceleration", "ground_acceleration"}},
                  {"history_dt", 0.01}};
  const SimulationOptions o = cli::parse_simulation_options(j, body());
  EXPECT_EQ(o.rtol, 1e-6);
  EXPECT_EQ(o.atol, 1e-9);
  EXPECT_EQ(o.event_tol_s, 1e-8);
  EXPECT_EQ(o.max_events, 1000);
  EXPECT_EQ(o.rocking, RockingModel::Linearized);
  EXPECT_EQ(o.gravity_mps2, 9.81);
  EXPECT_EQ(o.overturn_angle_rad, 1.0);
  EXPECT_FALSE(o.stop_on_overturn);
  EXPECT_TRUE(o.stop_at_first_uplift);
  EXPECT_EQ(o.after_motion_s, 2.0);
  EXPECT_EQ(o.zeno_tail_s, 1e-5);
  EXPECT_TRUE(o.record_events);
  EXPECT_EQ(o.history_dt_s, 0.01);
  ASSERT_EQ(o.points.size(), 2u);
  EXPECT_EQ(o.points[0].name, "nose");
  EXPECT_EQ(o.points[1].name, "top");
  EXPECT_DOUBLE_EQ(o.points[1].x_m, 0.0);
  EXPECT_DOUBLE_EQ(o.points[1].y_m, 0.6);  // top_height of the block
  ASSERT_EQ(o.histories.size(), 5u);
  EXPECT_EQ(o.histories[0].channel, Channel::Theta);
  EXPECT_EQ(o.histories[1].channel, Channel::Mode);
  EXPECT_EQ(o.histories[2].channel, Channel::PointAcceleration);
  EXPECT_EQ(o.histories[2].point, 1);
  EXPECT_EQ(o.histories[3].point, 0);
  EXPECT_EQ(o.histories[4].channel, Channel::GroundAcceleration);

  const SimulationOptions d = cli::parse_simulation_options(json::object(), body());
  EXPECT_EQ(d.rtol, SimulationOptions{}.rtol);
  EXPECT_TRUE(d.points.empty());
}

TEST(CliSpecOptions, Errors) {
  const RigidBody b = body();
  expect_spec_error([&] { cli::parse_simulation_options(json{{"rtool", 1e-6}}, b); }, "options.rtool: unknown key",
                    "\"rtol\"");
  expect_spec_error([&] { cli::parse_simulation_options(json{{"rtol", 0}}, b); }, "options.rtol: must be positive");
  expect_spec_error([&] { cli::parse_simulation_options(json{{"rtol", "1e-6"}}, b); }, "options.rtol: must be a number");
  expect_spec_error([&] { cli::parse_simulation_options(json{{"max_events", 1.5}}, b); },
                    "options.max_events: must be a positive whole number");
  expect_spec_error([&] { cli::parse_simulation_options(json{{"rocking", "linear"}}, b); },
                    "options.rocking: unknown value \"linear\"", "\"linearized\"");
  expect_spec_error([&] { cli::parse_simulation_options(json{{"events", 1}}, b); },
                    "options.events: must be true or false");
  expect_spec_error([&] { cli::parse_simulation_options(json{{"after_motion", -1}}, b); },
                    "options.after_motion: must be zero or positive");
  expect_spec_error([&] { cli::parse_simulation_options(json{{"histories", {"theta", "phi"}}}, b); },
                    "options.histories[1]: unknown channel \"phi\"", "\"top_acceleration\"");
  expect_spec_error([&] { cli::parse_simulation_options(json{{"histories", {"x", "x"}}}, b); },
                    "options.histories[1]: \"x\" is requested twice");
  expect_spec_error([&] { cli::parse_simulation_options(json{{"histories", "theta"}}, b); },
                    "options.histories: must be a list");
  expect_spec_error([&] { cli::parse_simulation_options(json{{"points", {{{"name", "cg"}, {"x", 0}, {"y", 0}}}}}, b); },
                    "options.points[0].name: \"cg\" is reserved");
  expect_spec_error(
      [&] {
        cli::parse_simulation_options(
            json{{"points", {{{"name", "p"}, {"x", 0}, {"y", 0}}, {{"name", "p"}, {"x", 0}, {"y", 1}}}}}, b);
      },
      "options.points[1].name: \"p\" is used by an earlier point");
  expect_spec_error([&] { cli::parse_simulation_options(json{{"points", {{{"name", "p"}, {"x", 0}}}}}, b); },
                    "options.points[0].y: is required");
  expect_spec_error([&] { cli::parse_simulation_options(json::array(), b); }, "options: must be an object");
}

TEST(CliSpecOptions, InitialStateAndTopLevel) {
  const InitialState s = cli::parse_initial_state(json{{"theta", 0.1}, {"theta_dot", -0.2}, {"x", 0.01}, {"x_dot", 0.3}});
  EXPECT_EQ(s.theta, 0.1);
  EXPECT_EQ(s.theta_dot, -0.2);
  EXPECT_EQ(s.x, 0.01);
  EXPECT_EQ(s.x_dot, 0.3);
  expect_spec_error([] { cli::parse_initial_state(json{{"tilt", 0.1}}); }, "initial.tilt: unknown key", "\"theta\"");

  json spec = {{"object", {{"shape", "block"}, {"width", 0.2}, {"height", 0.6}, {"mass", 12.0}}},
               {"surface", {{"mu_s", 0.4}}},
               {"motion", {{"type", "inline"}, {"dt", 0.1}, {"accel", {0, 0}}, {"units", "g"}}},
               {"initial", {{"theta", 0.05}}},
               {"description", "a test"}};
  const cli::SimulateSpec ok = cli::parse_simulate_spec(spec, ".");
  EXPECT_EQ(ok.options.initial.theta, 0.05);
  EXPECT_EQ(ok.motions.size(), 1u);
  EXPECT_FALSE(ok.motion_list);
  EXPECT_EQ(ok.body, body());

  json bad = spec;
  bad["descripton"] = "x";
  expect_spec_error([&] { cli::parse_simulate_spec(bad, "."); }, "descripton: unknown key", "\"description\"");
  bad = spec;
  bad["description"] = 3;
  expect_spec_error([&] { cli::parse_simulate_spec(bad, "."); }, "description: must be a string");
  bad = spec;
  bad.erase("surface");
  expect_spec_error([&] { cli::parse_simulate_spec(bad, "."); }, "surface: is required");
  bad = spec;
  bad["initial"]["theta"] = 2.0;
  expect_spec_error([&] { cli::parse_simulate_spec(bad, "."); }, "initial.theta:", "overturn_angle");
  expect_spec_error([&] { cli::parse_simulate_spec(json::array(), "."); }, "a spec must be a JSON object");
}

// --- output (library) ------------------------------------------------------------------

TEST(CliOutput, SummaryHasExactlyTheKeysAndNullForNever) {
  SimulationResult r;
  r.first_mode = Mode::SlideRock;
  r.termination = Termination::EventCapReached;
  r.peak_point_acceleration_mps2 = {1.5};
  r.tolerances.rocking = RockingModel::Linearized;
  const auto j = cli::summary_json(r, {BodyPoint{"top", 0.0, 0.6}});
  std::vector<std::string> keys;
  for (const auto& item : j.items()) keys.push_back(item.key());
  EXPECT_EQ(keys, kSummaryKeys);  // also in this order
  EXPECT_TRUE(j["overturn_time"].is_null());
  EXPECT_TRUE(j["first_slip_time"].is_null());
  EXPECT_TRUE(j["first_uplift_time"].is_null());
  EXPECT_EQ(j["first_mode"], "slide_rock");
  EXPECT_EQ(j["termination"], "event_cap_reached");
  EXPECT_EQ(j["tolerances"]["rocking"], "linearized");
  EXPECT_EQ(j["peak_point_acceleration"]["top"], 1.5);

  r.overturned = true;
  r.overturn_time_s = 3.25;
  r.first_uplift_time_s = 1.0;
  Event e;
  e.time_s = 1.0;
  e.kind = EventKind::Uplift;
  e.before = Mode::Rest;
  e.after = Mode::Rock;
  e.pivot_after = Corner::Left;
  e.state.theta_dot = -0.5;
  r.events = {e};
  EXPECT_FALSE(cli::summary_json(r, {}).contains("events"));
  const auto k = cli::summary_json(r, {}, true);
  EXPECT_EQ(k["overturn_time"], 3.25);
  EXPECT_EQ(k["first_uplift_time"], 1.0);
  ASSERT_EQ(k["events"].size(), 1u);
  EXPECT_EQ(k["events"][0]["kind"], "uplift");
  EXPECT_EQ(k["events"][0]["mode_before"], "rest");
  EXPECT_EQ(k["events"][0]["mode_after"], "rock");
  EXPECT_EQ(k["events"][0]["pivot_after"], "left");
  EXPECT_EQ(k["events"][0]["state"]["theta_dot"], -0.5);
}

TEST(CliOutput, HistoryCsvRoundTripsDoubles) {
  History h;
  h.names = {"t", "theta"};
  h.columns = {{0.0, 0.1}, {1.0 / 3.0, -2.5e-300}};
  const std::string csv = cli::history_csv(h);
  EXPECT_EQ(csv, "t_s,theta_rad\n0,0.33333333333333331\n0.10000000000000001,-2.5e-300\n");
  std::istringstream in(csv.substr(csv.find('\n') + 1));
  std::string a, b;
  std::getline(in, a, ',');
  std::getline(in, b);
  EXPECT_EQ(std::stod(b), 1.0 / 3.0);

  const std::string many = cli::histories_csv({"x,y", "b"}, {h, h});
  EXPECT_THAT(many, StartsWith("motion,t_s,theta_rad\n\"x,y\",0,"));
  EXPECT_THAT(many, HasSubstr("\nb,0.10000000000000001,"));
  EXPECT_EQ(cli::history_csv(History{}), "\n");
}

TEST(CliOutput, AtomicWriteLeavesNothingOnFailure) {
  TempDir dir;
  const fs::path a = dir.path / "a.txt";
  EXPECT_THROW(cli::write_files_atomically({{a, "one"}, {dir.path / "no/such/b.txt", "two"}}), std::runtime_error);
  EXPECT_FALSE(fs::exists(a));
  EXPECT_FALSE(fs::exists(a.string() + ".tmp"));
  cli::write_files_atomically({{a, "one"}});
  EXPECT_EQ(read_file(a), "one");
}

}  // namespace
}  // namespace plinth
