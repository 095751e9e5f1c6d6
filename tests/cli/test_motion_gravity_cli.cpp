// `plinth motion info` and `motion spectrum` in the run's g ("one g per run"): a
// spec's options.gravity converts its motions given in g and divides pga_g and Sa (g), as
// simulate, sweep and recommend do; a record file on its own stays in standard g.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"

namespace plinth {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace plinth::testing;

constexpr double kStandardG = 9.80665;

// A spec with one motion of peak 1.62 m/s^2 (given in m/s^2) and one of 0.5 g, under `gravity`
// (none: the default).
fs::path write_spec(const TempDir& dir, const std::string& name, const json& gravity) {
  json spec = json::parse(R"({
    "object": {"shape": "block", "width": 0.2, "height": 0.6, "mass": 12}, "surface": {"mu_s": 0.3},
    "motions": [{"type": "inline", "name": "si", "dt": 0.01, "units": "m/s2", "accel": [0.0, 1.62, -0.4, 0.0]},
                {"type": "harmonic", "name": "in_g", "frequency": 2, "acceleration_amplitude": 0.5, "units": "g",
                 "duration": 2.0, "dt": 0.005}]})");
  if (!gravity.is_null()) spec["options"] = {{"gravity", gravity}};
  return dir.write(name, spec.dump());
}

json info(const fs::path& spec) {
  const RunResult r = run_plinth("motion info " + quote(spec.string()));
  EXPECT_EQ(r.code, 0) << r.err;
  return json::parse(r.out);
}

TEST(MotionGravity, InfoGivesPgaInTheRunsG) {
  TempDir dir;
  for (const json& g : {json(), json(1.62), json(9.81)}) {
    const double gv = g.is_null() ? kStandardG : g.get<double>();
    const json j = info(write_spec(dir, "s.json", g));
    const json& si = j["motions"][0];
    const json& in_g = j["motions"][1];
    // Given in m/s^2: the peak stays 1.62 m/s^2; in the run's g it is 1.62 / g (1 at the Moon's g).
    EXPECT_DOUBLE_EQ(si["pga"].get<double>(), 1.62);
    EXPECT_DOUBLE_EQ(si["pga_g"].get<double>(), 1.62 / gv) << gv;
    // Given in g: 0.5 g is 0.5 x the run's g in m/s^2, and reads back as 0.5 g. The peak of the
    // sampled sine is its amplitude to 1e-12 (samples at the crests: 2 Hz at 200 Hz).
    EXPECT_NEAR(in_g["pga"].get<double>(), 0.5 * gv, 1e-12 * gv) << gv;
    EXPECT_NEAR(in_g["pga_g"].get<double>(), 0.5, 1e-12) << gv;
  }
  EXPECT_DOUBLE_EQ(info(write_spec(dir, "moon.json", 1.62))["motions"][0]["pga_g"].get<double>(), 1.0);
}

// Sa in g of the m/s^2 motion scales as 1/g (the spectrum in m/s^2 does not depend on g); the
// motion given in g has the same Sa in g at every g (its m/s^2 values scale with g).
TEST(MotionGravity, SpectrumIsInTheRunsG) {
  TempDir dir;
  auto columns = [&](const json& g) {
    const fs::path spec = write_spec(dir, "s.json", g);
    const RunResult r = run_plinth("motion spectrum " + quote(spec.string()) + " --points 5");
    EXPECT_EQ(r.code, 0) << r.err;
    std::vector<std::vector<double>> rows;
    std::istringstream in(r.out);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "period_s,si_g,in_g_g,mean_g");
    while (std::getline(in, line)) {
      std::vector<double> row;
      std::istringstream cells(line);
      std::string cell;
      while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
      rows.push_back(row);
    }
    return rows;
  };
  const auto standard = columns(json()), moon = columns(1.62);
  ASSERT_EQ(standard.size(), 5u);
  ASSERT_EQ(moon.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    // Printed with 10 digits: a relative 1e-9.
    EXPECT_NEAR(moon[i][1], standard[i][1] * kStandardG / 1.62, 1e-9 * moon[i][1]) << i;
    EXPECT_NEAR(moon[i][2], standard[i][2], 1e-9 * standard[i][2]) << i;
  }
}

// A record file on its own has no spec: its values in g convert with standard g.
TEST(MotionGravity, ARecordFileAloneUsesStandardG) {
  const fs::path at2 = fs::path(PLINTH_RECORDS_DIR) / "at2" / "RSN1633_MANJIL_ABBAR--L.AT2";
  if (!fs::exists(at2)) GTEST_SKIP() << "no records folder";
  const RunResult r = run_plinth("motion info " + quote(at2.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["pga_g"].get<double>(), j["pga"].get<double>() / kStandardG);
}

}  // namespace
}  // namespace plinth
