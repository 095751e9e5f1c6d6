// `plinth schema KIND` and the spec keys "$schema" and "plinth_version". The
// schema's agreement with the parsers is checked with python3-jsonschema (test_schema.py).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"
#include "plinth/spec/spec.hpp"
#include "plinth/spec/spec_keys.hpp"
#include "plinth/spec/schema.hpp"
#include "plinth/spec/spec_tables.hpp"
#include "plinth/spec/spec_version.hpp"

namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using namespace plinth::testing;
using nlohmann::json;

const std::string kSpec = R"({
  "object": {"shape": "block", "width": 0.2, "height": 0.6, "mass": 10},
  "surface": {"mu_s": 0.5},
  "motion": {"type": "harmonic", "frequency": 2, "acceleration_amplitude": 0.1, "units": "g", "duration": 1})";

TEST(CliSchema, EveryKindPrintsADraft202012Schema) {
  for (const std::string& kind : plinth::cli::schema_kinds()) {
    const RunResult r = run_plinth("schema " + kind);
    ASSERT_EQ(r.code, 0) << kind << ": " << r.err;
    const json s = json::parse(r.out);
    EXPECT_EQ(s.at("$schema"), "https://json-schema.org/draft/2020-12/schema");
    EXPECT_EQ(s.at("additionalProperties"), false);
    EXPECT_TRUE(s.at("properties").contains("plinth_version")) << kind;
  }
  EXPECT_EQ(json::parse(run_plinth("schema").out), json::parse(run_plinth("schema simulate").out));
  const RunResult bad = run_plinth("schema simulation");
  EXPECT_EQ(bad.code, 2);
  EXPECT_THAT(bad.err, HasSubstr("simulation"));
}

TEST(CliSchema, PropertiesAreTheParsersTables) {
  const json s = plinth::cli::spec_schema("simulate");
  // The keys of the top level and of the surface are exactly the tables' (and so the parser's).
  std::vector<std::string> top, surface;
  for (const auto& item : s.at("properties").items()) top.push_back(item.key());
  for (const auto& item : s.at("$defs").at("surface").at("properties").items()) surface.push_back(item.key());
  auto sorted = [](std::vector<std::string> v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  EXPECT_EQ(top, sorted(plinth::spec_keys::names(plinth::cli::spec_tables::simulate_keys())));
  EXPECT_EQ(surface, sorted(plinth::spec_keys::names(plinth::spec_keys::surface_keys())));
  // A range comes from the same entry the parser checks with.
  const json width = s.at("$defs").at("block").at("properties").at("width");
  EXPECT_EQ(width.at("minimum"), 1e-3);
  EXPECT_EQ(width.at("maximum"), 1e3);
  const json rtol = s.at("$defs").at("options").at("properties").at("rtol");
  EXPECT_EQ(rtol.at("exclusiveMinimum"), 0);
  EXPECT_EQ(rtol.at("exclusiveMaximum"), 1);
  EXPECT_THROW(plinth::cli::spec_schema("bogus"), std::invalid_argument);
}

TEST(CliSchema, ParserMessagesComeFromTheTables) {
  TempDir dir;
  const json spec = json::parse(kSpec + "}");
  json wide = spec;
  wide["object"]["width"] = 2e3;
  RunResult r = run_plinth("simulate " + quote(dir.write("w.json", wide.dump()).string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("object.width: 2000 m is outside the accepted range [0.001, 1000] m"));
  json typo = spec;
  typo["surface"]["mu"] = 1;
  r = run_plinth("simulate " + quote(dir.write("t.json", typo.dump()).string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("surface.mu: unknown key; accepted keys here: \"mu_s\", \"mu_k\", \"restitution\""));
}

TEST(CliSpecVersion, NewerMajorOrMinorIsAnErrorOlderIsAccepted) {
  using plinth::cli::check_plinth_version;
  const auto with = [](const json& v) { return json{{"plinth_version", v}}; };
  EXPECT_NO_THROW(check_plinth_version(json::object(), "0.1.0"));
  EXPECT_NO_THROW(check_plinth_version(with("0.1"), "0.1.0"));
  EXPECT_NO_THROW(check_plinth_version(with("0.1.7"), "0.1.0"));  // a patch never changes the format
  EXPECT_NO_THROW(check_plinth_version(with("0.9"), "1.0.0"));
  EXPECT_NO_THROW(check_plinth_version(with("1.2"), "1.10.0"));  // numbers, not text order
  for (const char* newer : {"0.2", "1.0", "0.10.0"}) {
    try {
      check_plinth_version(with(newer), "0.1.0");
      ADD_FAILURE() << newer << " accepted";
    } catch (const plinth::SpecError& e) {
      EXPECT_EQ(e.path(), "plinth_version");
      EXPECT_THAT(e.what(), HasSubstr("newer than this plinth 0.1.0"));
    }
  }
  for (const json& bad : {json("0"), json("v0.1"), json("0.1."), json("0.1.2.3"), json(0.1), json("")}) {
    EXPECT_THROW(check_plinth_version(with(bad), "0.1.0"), plinth::SpecError) << bad.dump();
  }
}

TEST(CliSpecVersion, EveryCommandChecksIt) {
  TempDir dir;
  const std::string newer = kSpec + R"(, "plinth_version": "99.0", "$schema": "simulate.schema.json"})";
  const RunResult r = run_plinth("simulate " + quote(dir.write("s.json", newer).string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, StartsWith("plinth: error: plinth_version: the spec is written for plinth 99.0"));
  const std::string same = kSpec + R"(, "plinth_version": "0.1", "$schema": "simulate.schema.json"})";
  EXPECT_EQ(run_plinth("simulate " + quote(dir.write("t.json", same).string())).code, 0);
  const std::string rec = R"({"object": {"shape": "block", "width": 0.2, "height": 0.6, "mass": 10},
    "clearance": 0.1, "motions": "default", "plinth_version": "0.2"})";
  const RunResult rr = run_plinth("recommend " + quote(dir.write("r.json", rec).string()));
  EXPECT_EQ(rr.code, 2);
  EXPECT_THAT(rr.err, HasSubstr("plinth_version: the spec is written for plinth 0.2"));
}

}  // namespace
