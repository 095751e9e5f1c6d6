// Grid values as a user types them: a linear grid's values are the short
// decimals (0.3, not 0.30000000000000004) where that is what the interpolation meant, exact
// values stay exact; whole ends with a whole step give an integer grid that integer fields
// accept (motion.seed); and fragility --out-csv alone prints nothing on stdout.
#include <gtest/gtest.h>

#include <string>

#include "cli_helpers.hpp"
#include "plinth/spec/sweep_spec.hpp"

namespace plinth::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace plinth::testing;

json spec_with_grid(const json& grid) {
  return json{{"object", {{"shape", "block"}, {"width", 0.2}, {"height", 0.5}, {"mass", 10}}},
              {"surface", {{"mu_s", 0.5}}},
              {"motion", {{"type", "kanai_tajimi"}, {"pga", 0.3}, {"units", "g"}, {"duration", 2}, {"seed", 1}}},
              {"sweep", {{"grid", grid}, {"outputs", {"max_theta_over_alpha"}}}}};
}

TEST(GridValues, LinearGridsPrintTheDecimalsOneWouldType) {
  const SweepSpec s = parse_sweep_spec(spec_with_grid({{"surface.mu_s", {{"from", 0.1}, {"to", 0.8}, {"steps", 8}}}}), ".");
  ASSERT_EQ(s.axes.size(), 1u);
  ASSERT_EQ(s.axes[0].values.size(), 8u);
  const char* typed[] = {"0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7", "0.8"};
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(s.axes[0].values[i].dump(), typed[i]);
    EXPECT_EQ(s.axes[0].cells[i], typed[i]);
  }
  // 0 to 1 in 4 steps: thirds need every digit; they stay the interpolated doubles.
  const SweepSpec t = parse_sweep_spec(spec_with_grid({{"surface.mu_s", {{"from", 0.0}, {"to", 1.0}, {"steps", 4}}}}), ".");
  EXPECT_EQ(t.axes[0].values[1].get<double>(), 1.0 / 3.0);
  EXPECT_EQ(t.axes[0].values[2].get<double>(), 2.0 / 3.0);
  // A log grid is left exactly as computed (its values are not decimals anyone types).
  const SweepSpec l =
      parse_sweep_spec(spec_with_grid({{"surface.mu_s", {{"from", 0.1}, {"to", 1.0}, {"steps", 3}, {"spacing", "log"}}}}),
                       ".");
  EXPECT_EQ(l.axes[0].values[1].get<double>(), std::exp(std::log(0.1) + 0.5 * (std::log(1.0) - std::log(0.1))));
}

TEST(GridValues, WholeEndsAndStepGiveAnIntegerGridForIntegerFields) {
  // The grid: refused before ("1.0 is not an integer") since every value was a double.
  const SweepSpec s = parse_sweep_spec(spec_with_grid({{"motion.seed", {{"from", 1}, {"to", 100}, {"steps", 100}}}}), ".");
  ASSERT_EQ(s.axes[0].values.size(), 100u);
  for (int i = 0; i < 100; ++i) {
    EXPECT_TRUE(s.axes[0].values[static_cast<std::size_t>(i)].is_number_integer());
    EXPECT_EQ(s.axes[0].values[static_cast<std::size_t>(i)].get<int>(), i + 1);
  }
  EXPECT_EQ(s.axes[0].cells[41], "42");
  // A whole range with a fractional step stays a decimal grid: 1, 1.5, 2.
  const SweepSpec h = parse_sweep_spec(spec_with_grid({{"surface.mu_s", {{"from", 1}, {"to", 2}, {"steps", 3}}}}), ".");
  EXPECT_EQ(h.axes[0].values[1].dump(), "1.5");
}

TEST(GridValues, FragilityOutCsvAloneKeepsStdoutEmptyAndLevelsReadAsTyped) {
  TempDir dir;
  json spec = json::parse(read_file(kSource / "examples/fragility_default.json"));
  spec.erase("motions");  // one short record: this is about the outputs, not the curves
  spec["motion"] = {{"type", "kanai_tajimi"}, {"pga", 0.3}, {"units", "g"}, {"duration", 4}, {"seed", 2}};
  const fs::path p = dir.write("f.json", spec.dump());
  const fs::path csv = dir.path / "f.csv";
  const RunResult r = run_plinth("fragility " + quote(p.string()) + " --out-csv " + quote(csv.string()), dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out.substr(0, 200);  // an --out* file: no JSON on stdout
  EXPECT_TRUE(fs::exists(csv));
  // Without output files the JSON is on stdout, its levels as typed: 0.1 to 0.8 in steps of 0.1.
  const RunResult j = run_plinth("fragility " + quote(p.string()), dir.path);
  ASSERT_EQ(j.code, 0) << j.err;
  EXPECT_EQ(json::parse(j.out)["levels"].dump(), "[0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8]");
}

}  // namespace
}  // namespace plinth::cli
