// JSON spec layer: every error path names the JSON path; every motion type reaches its
// generator / reader with exactly the fields the spec gave (plumbing, not physics).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "plinth/objects/default_set.hpp"
#include "plinth/objects/generators.hpp"
#include "plinth/objects/motion_readers.hpp"
#include "plinth/spec/spec.hpp"
#include "test_support.hpp"

namespace plinth {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::StartsWith;

// Runs f, expects a SpecError whose message starts with `prefix` and contains `part`.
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

using plinth::testing::records_dir;

json block() { return {{"shape", "block"}, {"width", 0.2}, {"height", 0.6}, {"mass", 12.0}}; }

// A fresh folder per test, removed at the end.
struct TempDir {
  fs::path path;
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path = fs::temp_directory_path() / (std::string("plinth_spec_") + info->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path p = path / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }
};

std::vector<GroundMotion> motion_of(const json& m, const fs::path& base = ".") {
  return parse_motions(json{{"motion", m}}, base);
}

// --- JSON text and files ---------------------------------------------------------------

TEST(SpecJson, SyntaxErrorNamesLineAndColumn) {
  expect_spec_error([] { parse_json_text("{\n  \"a\": 1,\n  \"b\": ]\n}", "spec.json"); }, "spec.json: invalid JSON",
                    "line 3, column 8");
}

TEST(SpecJson, TruncatedAndEmptyTextAreErrors) {
  expect_spec_error([] { parse_json_text("{\"object\": {", "s.json"); }, "s.json: invalid JSON");
  expect_spec_error([] { parse_json_text("", "s.json"); }, "s.json: invalid JSON");
}

TEST(SpecJson, DuplicateKeyIsAnErrorWithItsPath) {
  expect_spec_error([] { parse_json_text(R"({"surface": {"mu_s": 0.3, "mu_s": 0.4}})", "s.json"); }, "surface.mu_s",
                    "duplicate key");
  expect_spec_error([] { parse_json_text(R"({"motions": [{}, {"a": 1, "a": 2}]})", "s.json"); }, "motions[1].a",
                    "duplicate key");
}

TEST(SpecJson, ValidTextParses) {
  const json j = parse_json_text(R"({"a": [1, {"b": 2}], "c": {"a": 3}})", "s.json");
  EXPECT_EQ(j["a"][1]["b"], 2);
  EXPECT_EQ(j["c"]["a"], 3);
}

TEST(SpecJson, MissingFileAndDirectoryAreErrors) {
  TempDir dir;
  expect_spec_error([&] { read_json_file(dir.path / "nope.json"); }, (dir.path / "nope.json").string(), "no such file");
  expect_spec_error([&] { read_json_file(dir.path); }, dir.path.string(), "is a directory");
  const fs::path p = dir.write("ok.json", R"({"x": 1})");
  EXPECT_EQ(read_json_file(p)["x"], 1);
}

// --- object ----------------------------------------------------------------------------

TEST(SpecBody, BlockGoesThroughMakeBody) {
  EXPECT_EQ(parse_body(block()), make_body(BlockGeometry{0.2, 0.6, 12.0}));
}

TEST(SpecBody, GeneralBodyWithRadiusOfGyrationAndDefaultTop) {
  const json j = {{"shape", "body"}, {"half_width_left", 0.1}, {"half_width_right", 0.15}, {"cg_height", 0.4},
                  {"mass", 20.0},    {"radius_of_gyration", 0.25}};
  const RigidBody b = parse_body(j);
  EXPECT_DOUBLE_EQ(b.half_width_left_m, 0.1);
  EXPECT_DOUBLE_EQ(b.half_width_right_m, 0.15);
  EXPECT_DOUBLE_EQ(b.cg_height_m, 0.4);
  EXPECT_DOUBLE_EQ(b.mass_kg, 20.0);
  EXPECT_DOUBLE_EQ(b.inertia_cg_kgm2, 20.0 * 0.25 * 0.25);
  EXPECT_DOUBLE_EQ(b.top_height_m, 0.8);

  json k = j;
  k.erase("radius_of_gyration");
  k["inertia"] = 1.5;
  k["top_height"] = 0.9;
  const RigidBody c = parse_body(k);
  EXPECT_DOUBLE_EQ(c.inertia_cg_kgm2, 1.5);
  EXPECT_DOUBLE_EQ(c.top_height_m, 0.9);

  k["radius_of_gyration"] = 0.2;
  expect_spec_error([&] { parse_body(k); }, "object: both", "exactly one");
  k.erase("radius_of_gyration");
  k.erase("inertia");
  expect_spec_error([&] { parse_body(k); }, "object: neither", "exactly one");
  k["inertia"] = 1.0;
  k["top_height"] = 0.2;
  expect_spec_error([&] { parse_body(k); }, "object.top_height", "below cg_height");
}

TEST(SpecBody, Errors) {
  expect_spec_error([] { parse_body(json::array()); }, "object: must be an object");
  expect_spec_error([] { parse_body(json{{"width", 1}}); }, "object.shape: is required");
  expect_spec_error([] { parse_body(json{{"shape", "cube"}}); }, "object.shape: unknown shape \"cube\"",
                    "\"block\", \"body\"");
  json j = block();
  j["widht"] = 0.2;
  expect_spec_error([&] { parse_body(j); }, "object.widht: unknown key", "\"width\"");
  j = block();
  j["width"] = "0.2";
  expect_spec_error([&] { parse_body(j); }, "object.width: must be a number, got a string");
  j["width"] = true;
  expect_spec_error([&] { parse_body(j); }, "object.width: must be a number, got a boolean");
  j["width"] = 0;
  expect_spec_error([&] { parse_body(j); }, "object.width: must be positive, got 0");
  j = block();
  j["mass"] = -1;
  expect_spec_error([&] { parse_body(j); }, "object.mass: must be positive, got -1");
  j = block();
  j.erase("height");
  expect_spec_error([&] { parse_body(j); }, "object.height: is required");
  expect_spec_error([] { parse_body(json{{"shape", "body"}, {"half_width_left", -0.1}}); },
                    "object.half_width_left: must be positive");
}

// --- surface ---------------------------------------------------------------------------

TEST(SpecSurface, Values) {
  const Surface s = parse_surface(json{{"mu_s", 0.35}, {"mu_k", 0.31}, {"restitution", 0.9}});
  EXPECT_DOUBLE_EQ(s.mu_s, 0.35);
  EXPECT_DOUBLE_EQ(*s.mu_k, 0.31);
  EXPECT_DOUBLE_EQ(*s.restitution, 0.9);
  const Surface d = parse_surface(json{{"mu_s", 0.4}, {"restitution", "housner"}});
  EXPECT_FALSE(d.mu_k.has_value());
  EXPECT_FALSE(d.restitution.has_value());
  EXPECT_FALSE(parse_surface(json{{"mu_s", 0.4}}).restitution.has_value());
  EXPECT_DOUBLE_EQ(parse_surface(json{{"mu_s", 0.0}}).mu_s, 0.0);  // frictionless is allowed
  EXPECT_DOUBLE_EQ(*parse_surface(json{{"mu_s", 0.3}, {"restitution", 0}}).restitution, 0.0);
  EXPECT_DOUBLE_EQ(*parse_surface(json{{"mu_s", 0.3}, {"restitution", 1}}).restitution, 1.0);
}

TEST(SpecSurface, Errors) {
  expect_spec_error([] { parse_surface(json{{"mu_s", 0.35}, {"mu_k", 0.5}}); },
                    "surface.mu_k: 0.5 is larger than mu_s 0.35");
  expect_spec_error([] { parse_surface(json{{"mu_s", -0.1}}); }, "surface.mu_s: must be zero or positive, got -0.1");
  expect_spec_error([] { parse_surface(json{{"mu_s", 0.3}, {"mu_k", -0.1}}); }, "surface.mu_k: must be zero or positive");
  expect_spec_error([] { parse_surface(json::object()); }, "surface.mu_s: is required");
  expect_spec_error([] { parse_surface(json{{"mu_s", "0.3"}}); }, "surface.mu_s: must be a number");
  expect_spec_error([] { parse_surface(json{{"mu_s", 0.3}, {"restitution", 1.2}}); },
                    "surface.restitution: must be in [0, 1] or \"housner\", got 1.2");
  expect_spec_error([] { parse_surface(json{{"mu_s", 0.3}, {"restitution", -0.1}}); },
                    "surface.restitution: must be in [0, 1]");
  expect_spec_error([] { parse_surface(json{{"mu_s", 0.3}, {"restitution", "housener"}}); },
                    "surface.restitution: unknown value \"housener\"", "\"housner\"");
  expect_spec_error([] { parse_surface(json{{"mu_s", 0.3}, {"restitution", true}}); },
                    "surface.restitution: must be a number in [0, 1] or \"housner\", got a boolean");
  expect_spec_error([] { parse_surface(json{{"mu_s", 0.3}, {"mus", 0.3}}); }, "surface.mus: unknown key",
                    "\"mu_s\", \"mu_k\", \"restitution\"");
  expect_spec_error([] { parse_surface(json(0.3)); }, "surface: must be an object {...}, got a number");
  // A number too large for a double names the key it was read for (nlohmann gives no position).
  expect_spec_error([] { parse_json_text(R"({"mu_s": 1e400})", "s.json"); }, "mu_s: invalid JSON in s.json", "1e400");
  expect_spec_error([] { parse_json_text(R"({"object": {"width": 1, "mass": -1e400}})", "s.json"); },
                    "object.mass: ", "1e400");
  expect_spec_error([] { parse_json_text(R"({"accel": [0, 1, 1e999]})", "s.json"); }, "accel[2]: ", "1e999");
}

// --- motion / motions ------------------------------------------------------------------

TEST(SpecMotions, ExactlyOneOfMotionAndMotions) {
  const json h = {{"type", "harmonic"}, {"frequency", 2.0}, {"displacement_amplitude", 0.001}, {"duration", 1.0}};
  expect_spec_error([&] { parse_motions(json{{"motion", h}, {"motions", json::array({h})}}, "."); }, "motion:",
                    "not both");
  expect_spec_error([] { parse_motions(json::object(), "."); }, "motions: is required");
  expect_spec_error([] { parse_motions(json{{"motions", json::array()}}, "."); }, "motions: is an empty list");
  expect_spec_error([] { parse_motions(json{{"motions", "defaults"}}, "."); }, "motions: unknown value \"defaults\"",
                    "\"default\"");
  expect_spec_error([] { parse_motions(json{{"motions", 3}}, "."); }, "motions: must be a list");
  expect_spec_error([&] { parse_motions(json{{"motion", json::array({h})}}, "."); }, "motion: must be one motion object");
  EXPECT_EQ(parse_motions(json{{"motion", h}}, ".").size(), 1u);
  EXPECT_EQ(parse_motions(json{{"motions", json::array({h, h})}}, ".").size(), 2u);
}

TEST(SpecMotions, RepeatedNamesGetTheirListIndex) {
  const json h = {{"type", "harmonic"}, {"frequency", 2.0}, {"displacement_amplitude", 0.001}, {"duration", 1.0}};
  json named = h;
  named["name"] = "table";
  const auto ms = parse_motions(json{{"motions", json::array({h, named, h})}}, ".");
  ASSERT_EQ(ms.size(), 3u);
  EXPECT_EQ(ms[0].name, "harmonic_2hz_0");
  EXPECT_EQ(ms[1].name, "table");
  EXPECT_EQ(ms[2].name, "harmonic_2hz_2");
}

TEST(SpecMotions, DefaultSetExpands) {
  EXPECT_EQ(parse_motions(json{{"motions", "default"}}, "."), default_seismic_set(0.3));
  EXPECT_EQ(parse_motions(json{{"motions", json::array({json{{"type", "default_set"}}})}}, "."),
            default_seismic_set(0.3));
  const auto half_g = parse_motions(
      json{{"motions", json::array({json{{"type", "default_set"}, {"pga", 0.5}, {"units", "g"}}})}}, ".");
  EXPECT_EQ(half_g, default_seismic_set(0.5));
  const auto si = motion_of(json{{"type", "default_set"}, {"pga", 0.5 * kStandardGravity}, {"units", "m/s2"}});
  const auto ref = default_seismic_set(0.5);
  ASSERT_EQ(si.size(), ref.size());
  for (std::size_t i = 0; i < si.size(); ++i) EXPECT_EQ(si[i].name, ref[i].name);
  expect_spec_error([] { motion_of(json{{"type", "default_set"}, {"pga", 0.5}}); }, "motion.units: is required");
  expect_spec_error([] { motion_of(json{{"type", "default_set"}, {"name", "x"}}); }, "motion.name: unknown key");
  expect_spec_error([] { motion_of(json{{"type", "default_set"}, {"pga", -1}, {"units", "g"}}); },
                    "motion.pga: must be positive");
}

TEST(SpecMotions, TypeErrors) {
  expect_spec_error([] { motion_of(json{{"frequency", 1}}); }, "motion.type: is required");
  expect_spec_error([] { motion_of(json{{"type", "sine"}}); }, "motion.type: unknown motion type \"sine\"",
                    "\"harmonic\"");
  expect_spec_error([] { motion_of(json{{"type", 3}}); }, "motion.type: must be a string");
  expect_spec_error([] { motion_of(json("harmonic")); }, "motion: must be an object");
}

TEST(SpecHarmonic, DisplacementAmplitudeGivesTwoPiFSquaredD) {
  const json j = {{"type", "harmonic"}, {"frequency", 1.0}, {"displacement_amplitude", 0.01}, {"duration", 2.0},
                  {"dt", 1.0 / 64.0}};
  const GroundMotion m = motion_of(j).front();
  HarmonicSpec h;
  h.frequency_hz = 1.0;
  h.displacement_amplitude_m = 0.01;
  h.duration_s = 2.0;
  h.dt_s = 1.0 / 64.0;
  EXPECT_EQ(m, make_harmonic(h));
  double peak = 0.0;
  for (double a : m.accel_h_mps2) peak = std::max(peak, std::abs(a));
  const double expected = std::pow(2.0 * std::numbers::pi * 1.0, 2) * 0.01;  // (2 pi f)^2 D
  EXPECT_NEAR(peak, expected, 1e-12 * expected);
}

TEST(SpecHarmonic, AllFieldsReachTheGenerator) {
  const json j = {{"type", "harmonic"}, {"name", "table"}, {"frequency", 9.2}, {"acceleration_amplitude", 0.5},
                  {"units", "g"},       {"duration", 5.0}, {"phase", 0.3},     {"ramp", 1.0},
                  {"start", 0.5},       {"dt", 0.001},     {"scale", 2.0}};
  const GroundMotion m = motion_of(j).front();
  HarmonicSpec h;
  h.frequency_hz = 9.2;
  h.acceleration_amplitude_mps2 = 0.5 * kStandardGravity;
  h.duration_s = 5.0;
  h.phase_rad = 0.3;
  h.ramp_s = 1.0;
  h.start_s = 0.5;
  h.dt_s = 0.001;
  GroundMotion ref = make_harmonic(h);
  for (double& a : ref.accel_h_mps2) a *= 2.0;
  ref.name = "table";
  EXPECT_EQ(m, ref);
}

TEST(SpecHarmonic, Errors) {
  const json base = {{"type", "harmonic"}, {"frequency", 2.0}, {"displacement_amplitude", 0.001}, {"duration", 1.0}};
  json j = base;
  j["frequency"] = -1;
  expect_spec_error([&] { parse_motions(json{{"motions", json::array({base, base, j})}}, "."); },
                    "motions[2].frequency: must be positive, got -1");
  j = base;
  j["acceleration_amplitude"] = 1.0;
  expect_spec_error([&] { motion_of(j); }, "motion: both", "exactly one");
  j.erase("displacement_amplitude");
  expect_spec_error([&] { motion_of(j); }, "motion.units: is required");
  j["units"] = "G";
  expect_spec_error([&] { motion_of(j); }, "motion.units: unknown units \"G\"", "\"g\", \"m/s2\", \"cm/s2\"");
  j = base;
  j.erase("displacement_amplitude");
  expect_spec_error([&] { motion_of(j); }, "motion: neither");
  j = base;
  j["units"] = "g";
  expect_spec_error([&] { motion_of(j); }, "motion.units: applies to \"acceleration_amplitude\" only");
  j = base;
  j.erase("duration");
  expect_spec_error([&] { motion_of(j); }, "motion.duration: is required");
  j = base;
  j["ramp"] = 0.6;
  expect_spec_error([&] { motion_of(j); }, "motion.ramp:", "duration / 2");
  j = base;
  j["amplitude"] = 1.0;
  expect_spec_error([&] { motion_of(j); }, "motion.amplitude: unknown key", "\"displacement_amplitude\"");
  j = base;
  j["dt"] = 1e-12;
  expect_spec_error([&] { motion_of(j); }, "motion:", "samples");
  j = base;
  j["scale"] = "2";
  expect_spec_error([&] { motion_of(j); }, "motion.scale: must be a number");
  j = base;
  j["name"] = 3;
  expect_spec_error([&] { motion_of(j); }, "motion.name: must be a string");
}

TEST(SpecPulse, EachShapeReachesTheGenerator) {
  const std::vector<std::pair<std::string, PulseShape>> shapes{{"one_sine", PulseShape::OneSine},
                                                               {"one_cosine", PulseShape::OneCosine},
                                                               {"half_sine", PulseShape::HalfSine},
                                                               {"rectangular", PulseShape::Rectangular},
                                                               {"ricker", PulseShape::Ricker}};
  for (const auto& [type, shape] : shapes) {
    SCOPED_TRACE(type);
    json j = {{"type", type}, {"amplitude", 150.0}, {"units", "cm/s2"}, {"start", 0.5}, {"total", 6.0}, {"dt", 0.001}};
    PulseSpec p;
    p.shape = shape;
    p.amplitude_mps2 = 1.5;
    p.start_s = 0.5;
    p.total_s = 6.0;
    p.dt_s = 0.001;
    if (shape == PulseShape::Rectangular) {
      j["duration"] = 0.8;
      p.duration_s = 0.8;
    } else {
      j["frequency"] = 2.0;
      p.frequency_hz = 2.0;
    }
    if (shape == PulseShape::OneSine || shape == PulseShape::OneCosine) {
      j["phase"] = 0.25;
      p.phase_rad = 0.25;
    }
    EXPECT_EQ(motion_of(j).front(), make_pulse(p));
  }
}

TEST(SpecPulse, Errors) {
  const json base = {{"type", "one_sine"}, {"amplitude", 0.3}, {"units", "g"}, {"frequency", 1.0}};
  json j = base;
  j["duration"] = 1.0;
  expect_spec_error([&] { motion_of(j); }, "motion: both of \"frequency\"");
  j = base;
  j.erase("units");
  expect_spec_error([&] { motion_of(j); }, "motion.units: is required with \"amplitude\"");
  j = base;
  j["type"] = "ricker";
  j["phase"] = 0.1;
  expect_spec_error([&] { motion_of(j); }, "motion.phase: unknown key");
  j = base;
  j["frequency"] = 0;
  expect_spec_error([&] { motion_of(j); }, "motion.frequency: must be positive, got 0");
  j = base;
  j["start"] = -1;
  expect_spec_error([&] { motion_of(j); }, "motion.start: must be zero or positive");
  j = base;
  j.erase("amplitude");
  expect_spec_error([&] { motion_of(j); }, "motion.amplitude: is required");
}

TEST(SpecKanaiTajimi, FieldsReachTheGenerator) {
  const json j = {{"type", "kanai_tajimi"}, {"omega_g", 12.0}, {"zeta_g", 0.5},        {"pga", 0.2},
                  {"units", "g"},           {"duration", 8.0}, {"dt", 0.01},            {"seed", 7},
                  {"enveloped", true},      {"rise", 1.0},     {"plateau_end", 5.0},    {"decay", 0.5}};
  KanaiTajimiSpec k;
  k.omega_g_rad_s = 12.0;
  k.zeta_g = 0.5;
  k.target_pga_mps2 = 0.2 * kStandardGravity;
  k.duration_s = 8.0;
  k.dt_s = 0.01;
  k.seed = 7;
  k.rise_s = 1.0;
  k.plateau_end_s = 5.0;
  k.decay_per_s = 0.5;
  EXPECT_EQ(motion_of(j).front(), make_kanai_tajimi(k));

  const json s = {{"type", "kanai_tajimi"}, {"s0", 0.01}, {"enveloped", false}, {"duration", 4.0}};
  KanaiTajimiSpec ks;
  ks.s0_m2_s3 = 0.01;
  ks.enveloped = false;
  ks.duration_s = 4.0;
  EXPECT_EQ(motion_of(s).front(), make_kanai_tajimi(ks));
}

TEST(SpecKanaiTajimi, Errors) {
  const json base = {{"type", "kanai_tajimi"}, {"pga", 0.2}, {"units", "g"}};
  json j = base;
  j["seed"] = -3;
  expect_spec_error([&] { motion_of(j); }, "motion.seed: must be a non-negative integer, got -3");
  j["seed"] = 1.5;
  expect_spec_error([&] { motion_of(j); }, "motion.seed: must be a non-negative integer");
  j = base;
  j["enveloped"] = "yes";
  expect_spec_error([&] { motion_of(j); }, "motion.enveloped: must be true or false, got a string");
  j = base;
  j["s0"] = 0.1;
  expect_spec_error([&] { motion_of(j); }, "motion: both of \"s0\"");
  j = base;
  j["rise"] = 6.0;
  j["plateau_end"] = 5.0;
  expect_spec_error([&] { motion_of(j); }, "motion.plateau_end:", "after the rise");
  j = base;
  j["zeta"] = 0.5;
  expect_spec_error([&] { motion_of(j); }, "motion.zeta: unknown key", "\"zeta_g\"");
}

TEST(SpecInline, UniformAndGivenTimes) {
  const GroundMotion u =
      motion_of(json{{"type", "inline"}, {"dt", 0.5}, {"start", 1.0}, {"accel", {0, 100, -50}}, {"units", "cm/s2"}})
          .front();
  EXPECT_EQ(u.time_s, (std::vector<double>{1.0, 1.5, 2.0}));
  EXPECT_EQ(u.accel_h_mps2, (std::vector<double>{0.0, 1.0, -0.5}));
  EXPECT_FALSE(u.has_vertical());
  EXPECT_EQ(u.name, "inline");

  const GroundMotion t = motion_of(json{{"type", "inline"},
                                        {"name", "steps"},
                                        {"time", {0, 0.1, 0.3}},
                                        {"accel", {0, 0.1, 0}},
                                        {"accel_v", {0, -0.2, 0}},
                                        {"units", "g"},
                                        {"scale", 2}})
                             .front();
  EXPECT_EQ(t.name, "steps");
  EXPECT_EQ(t.time_s, (std::vector<double>{0, 0.1, 0.3}));
  EXPECT_DOUBLE_EQ(t.accel_h_mps2[1], 0.2 * kStandardGravity);
  EXPECT_DOUBLE_EQ(t.accel_v_mps2[1], -0.4 * kStandardGravity);
}

TEST(SpecInline, Errors) {
  const json base = {{"type", "inline"}, {"dt", 0.01}, {"accel", {0, 1, 0}}, {"units", "m/s2"}};
  json j = base;
  j["accel"] = {0, "1", 0};
  expect_spec_error([&] { motion_of(j); }, "motion.accel[1]: must be a number, got a string");
  j["accel"] = {0};
  expect_spec_error([&] { motion_of(j); }, "motion.accel: needs at least 2 samples, got 1");
  j["accel"] = json::array();
  expect_spec_error([&] { motion_of(j); }, "motion.accel: needs at least 2 samples, got 0");
  j["accel"] = 1.0;
  expect_spec_error([&] { motion_of(j); }, "motion.accel: must be a list of numbers");
  j = base;
  j.erase("units");
  expect_spec_error([&] { motion_of(j); }, "motion.units: is required");
  j = base;
  j["time"] = {0, 1, 2};
  expect_spec_error([&] { motion_of(j); }, "motion: both of \"dt\"");
  j.erase("dt");
  j["time"] = {0, 1, 1};
  expect_spec_error([&] { motion_of(j); }, "motion.time[2]: 1 is not larger than the previous time 1");
  j["time"] = {0, 2, 1};
  expect_spec_error([&] { motion_of(j); }, "motion.time[2]:", "strictly increasing");
  j["time"] = {0, 1};
  expect_spec_error([&] { motion_of(j); }, "motion.time: has 2 samples but accel has 3");
  j = base;
  j["accel_v"] = {0, 1};
  expect_spec_error([&] { motion_of(j); }, "motion.accel_v: has 2 samples");
  j = base;
  j["dt"] = 0;
  expect_spec_error([&] { motion_of(j); }, "motion.dt: must be positive, got 0");
  j = base;
  j["acel"] = {1, 2};
  expect_spec_error([&] { motion_of(j); }, "motion.acel: unknown key", "\"accel\"");
}

TEST(SpecVertical, MergesOntoTheUnionOfSampleTimes) {
  const json j = {{"type", "inline"},
                  {"dt", 1.0},
                  {"accel", {0, 1, 0}},
                  {"units", "m/s2"},
                  {"vertical", {{"type", "inline"}, {"time", {0, 0.5, 2}}, {"accel", {0, 2, 0}}, {"units", "m/s2"}}}};
  const GroundMotion m = motion_of(j).front();
  EXPECT_EQ(m.time_s, (std::vector<double>{0, 0.5, 1, 2}));
  EXPECT_EQ(m.accel_h_mps2, (std::vector<double>{0, 0.5, 1, 0}));
  ASSERT_TRUE(m.has_vertical());
  EXPECT_DOUBLE_EQ(m.accel_v_mps2[1], 2.0);
  EXPECT_DOUBLE_EQ(m.accel_v_mps2[2], 4.0 / 3.0);  // 2 (2 - 1) / (2 - 0.5)
  EXPECT_DOUBLE_EQ(m.accel_v_mps2[3], 0.0);

  json same_grid = j;
  same_grid["vertical"] = {{"type", "inline"}, {"dt", 1.0}, {"accel", {0, -1, 0}}, {"units", "m/s2"}, {"scale", 3}};
  const GroundMotion s = motion_of(same_grid).front();
  EXPECT_EQ(s.time_s, (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(s.accel_v_mps2, (std::vector<double>{0, -3, 0}));

  json nested = same_grid;
  nested["vertical"]["vertical"] = same_grid["vertical"];
  expect_spec_error([&] { motion_of(nested); }, "motion.vertical.vertical: unknown key");
  json both = j;
  both["accel_v"] = {0, 0, 0};
  expect_spec_error([&] { motion_of(both); }, "motion.accel_v: give either");
  json set = j;
  set["vertical"] = {{"type", "default_set"}};
  expect_spec_error([&] { motion_of(set); }, "motion.vertical.type:", "cannot be used here");
}

TEST(SpecRecord, RelativePathResolvesAgainstBaseDir) {
  TempDir dir;
  dir.write("records/table.txt", "t a\n0 0\n0.01 0.5\n0.02 -0.25\n0.03 0\n");
  const fs::path specs = dir.path / "specs";
  fs::create_directories(specs);
  const json j = {{"type", "record"}, {"path", "../records/table.txt"}, {"format", "two_column"}, {"units", "g"},
                  {"scale", 2.0}};
  const GroundMotion m = motion_of(j, specs).front();
  EXPECT_EQ(m.name, "table");
  ASSERT_EQ(m.size(), 4u);
  EXPECT_DOUBLE_EQ(m.accel_h_mps2[1], 2.0 * 0.5 * kStandardGravity);

  RecordReadOptions opts;
  opts.format = RecordFormat::TwoColumn;
  opts.units = AccelUnits::G;
  GroundMotion ref = read_record(dir.path / "records/table.txt", opts);
  for (double& a : ref.accel_h_mps2) a *= 2.0;
  EXPECT_EQ(m.accel_h_mps2, ref.accel_h_mps2);
  EXPECT_EQ(m.time_s, ref.time_s);

  // The same file by absolute path, from any base.
  json abs = j;
  abs["path"] = (dir.path / "records/table.txt").string();
  EXPECT_EQ(motion_of(abs, "/nonexistent").front(), m);
}

TEST(SpecRecord, Errors) {
  TempDir dir;
  dir.write("bad.txt", "0 0\n0.01 nan\n");
  dir.write("ok.txt", "0 0\n0.01 1\n");
  const json base = {{"type", "record"}, {"path", "ok.txt"}, {"units", "m/s2"}};
  json j = base;
  j["path"] = "missing.AT2";
  expect_spec_error([&] { motion_of(j, dir.path); }, "motion.path:", "no such file");
  j["path"] = ".";
  expect_spec_error([&] { motion_of(j, dir.path); }, "motion.path:", "is a directory");
  j["path"] = "bad.txt";
  expect_spec_error([&] { motion_of(j, dir.path); }, "motion.path: ");
  j["path"] = "";
  expect_spec_error([&] { motion_of(j, dir.path); }, "motion.path: must not be empty");
  j = base;
  j["format"] = "csv";
  expect_spec_error([&] { motion_of(j, dir.path); }, "motion.format: unknown format \"csv\"", "\"two_column\"");
  j = base;
  j.erase("units");
  expect_spec_error([&] { motion_of(j, dir.path); }, "motion.path: ");  // the reader needs units here
  j = base;
  j["column"] = 0;
  expect_spec_error([&] { motion_of(j, dir.path); }, "motion.column:");
  j = base;
  j["unit"] = "g";
  expect_spec_error([&] { motion_of(j, dir.path); }, "motion.unit: unknown key", "\"units\"");
  EXPECT_EQ(motion_of(base, dir.path).front().size(), 2u);
}

TEST(SpecRecord, RealAt2FileFromTheSharedSet) {
  const auto records = records_dir();
  if (!records) GTEST_SKIP() << "shared records folder not found";
  const json j = {{"type", "record"}, {"path", "at2/RSN763_LOMAP_GIL067.AT2"}, {"units", "g"}};
  const GroundMotion m = motion_of(j, *records).front();
  EXPECT_EQ(m, read_peer_at2(*records / "at2/RSN763_LOMAP_GIL067.AT2"));
  EXPECT_EQ(m.size(), 7999u);
}

TEST(SpecJsonFields, Helpers) {
  using namespace json_fields;
  EXPECT_EQ(join("", "a"), "a");
  EXPECT_EQ(join("a", "b"), "a.b");
  const json j = {{"n", 2.5}, {"b", true}, {"s", "x"}};
  EXPECT_DOUBLE_EQ(get_number(j, "n", "p"), 2.5);
  EXPECT_DOUBLE_EQ(get_number_or(j, "m", "p", 7.0), 7.0);
  EXPECT_DOUBLE_EQ(get_positive(j, "n", "p"), 2.5);
  EXPECT_TRUE(get_bool_or(j, "b", "p", false));
  EXPECT_FALSE(get_bool_or(j, "c", "p", false));
  EXPECT_EQ(get_string(j, "s", "p"), "x");
  expect_spec_error([&] { get_bool_or(j, "n", "p", false); }, "p.n: must be true or false, got a number");
  expect_spec_error([&] { get_string(j, "n", "p"); }, "p.n: must be a string");
  expect_spec_error([&] { get_number(j, "s", "p"); }, "p.s: must be a number, got a string");
  expect_spec_error([&] { reject_unknown_keys(j, "p", {"n", "b"}); }, "p.s: unknown key", "\"n\", \"b\"");
  expect_spec_error([] { require_object(json::array(), "q"); }, "q: must be an object {...}, got a list");
}

}  // namespace
}  // namespace plinth
