// JSON of the floor and site parts of a motion spec (objects/spec.hpp, docs/spec.md): the
// hazard default, floors on a motion and on a set, and errors that name the JSON path.
#include <gtest/gtest.h>

#include <cmath>

#include "plinth/spec/spec.hpp"
#include "plinth/objects/spectra.hpp"

namespace plinth {
namespace {

using nlohmann::json;

MotionSet parse(const std::string& text) { return parse_motion_set(json::parse(text), "."); }

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const SpecError& e) {
    return e.what();
  }
  return "";
}

TEST(SpecSite, HazardDefaultGivesSevenCompatibleRecordsWithNoFiles) {
  const MotionSet set = parse(R"({"motions": {"site": {"code": "EC8", "ag_g": 0.25, "ground_type": "C"}}})");
  ASSERT_EQ(set.motions.size(), 7u);
  ASSERT_TRUE(set.site);
  EXPECT_EQ(set.site->method, "synthetic");
  EXPECT_TRUE(set.site->compliance.passes_90);
  EXPECT_EQ(set.site->target.ec8.ground_type, 'C');
  EXPECT_NEAR(set.site->compliance.design_pga_mps2, 0.25 * 1.15 * kStandardGravity, 1e-12);
  EXPECT_EQ(set.motions[6].name, "site_7");
  EXPECT_TRUE(set.floors.empty());
  // The same spec through parse_motions (what simulate and recommend call) gives the same
  // records (two of them here, to keep the test short: record i depends only on seed + i).
  const auto two = parse_motions(
      json::parse(R"({"motions": {"site": {"code": "EC8", "ag_g": 0.25, "ground_type": "C", "records": 2}}})"), ".");
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[1], set.motions[1]);
}

TEST(SpecSite, FloorOnASetAndOnAMotion) {
  const MotionSet set = parse(R"({"motions": {"list": "default",
      "floor": {"height": 6, "building_height": 12, "building_period": 0.5, "modes": 2, "tail": 2}}})");
  ASSERT_EQ(set.motions.size(), 8u);
  ASSERT_EQ(set.floors.size(), 8u);
  for (std::size_t i = 0; i < set.motions.size(); ++i) {
    EXPECT_EQ(set.motions[i].name, set.floors[i].motion + "@floor");
    EXPECT_DOUBLE_EQ(set.floors[i].z_over_h, 0.5);
    EXPECT_DOUBLE_EQ(set.floors[i].asce7_16_factor, 2.0);
  }
  const MotionSet one = parse(R"({"motion": {"type": "harmonic", "frequency": 2, "acceleration_amplitude": 0.1,
      "units": "g", "duration": 10, "floor": {"z_over_h": 1, "modes": [{"period": 0.5, "damping": 0.02},
      {"period": 0.17, "participation": -0.4}], "support": {"period": 0.1}}}})");
  ASSERT_EQ(one.floors.size(), 1u);
  EXPECT_DOUBLE_EQ(one.floors[0].building_period_s, 0.5);
  EXPECT_DOUBLE_EQ(one.floors[0].component_period_s, 0.1);
  EXPECT_GT(one.floors[0].amplification, 1.5);
}

TEST(SpecSite, ScalingRealRecordsReportsFactorsAndCompliance) {
  const MotionSet set = parse(R"({"motions": {"site": {"code": "ASCE7", "S_DS": 1.0, "S_D1": 0.6, "T_L": 8,
      "band": {"min": 0.1, "max": 2.0, "points": 30},
      "scale_records": [{"type": "kanai_tajimi", "pga": 0.2, "units": "g", "seed": 3},
                        {"type": "kanai_tajimi", "pga": 0.2, "units": "g", "seed": 4, "omega_g": 8}]}}})");
  ASSERT_TRUE(set.site);
  EXPECT_EQ(set.site->method, "scaled");
  ASSERT_EQ(set.site->scale_factors.size(), 2u);
  // Each scaled record has zero mean log misfit: its log spectrum averages the target's.
  const auto periods = log_spaced_periods(0.1, 2.0, 30);
  for (const auto& m : set.motions) {
    double sum = 0;
    for (double T : periods) {
      TargetSpectrum t = set.site->target;
      sum += std::log(spectral_acceleration(m, T) / target_sa(t, T));
    }
    EXPECT_NEAR(sum / periods.size(), 0.0, 1e-12) << m.name;
  }
  EXPECT_EQ(set.site->compliance.passes_90, set.site->compliance.min_ratio >= 0.9);
}

TEST(SpecSite, ErrorsNameTheJsonPath) {
  EXPECT_EQ(error_of(R"({"motions": {"site": {"code": "EC8", "ag_g": 0.25, "ground_type": "F"}}})"),
            "motions.site.ground_type: \"F\" is not an EN 1998-1 ground type; accepted: \"A\" ... \"E\"");
  EXPECT_EQ(error_of(R"({"motions": {"site": {"code": "EC9", "ag_g": 0.25}}})"),
            "motions.site.code: unknown code \"EC9\"; accepted: \"EC8\", \"ASCE7\", \"table\"");
  EXPECT_EQ(error_of(R"({"motions": {"site": {"code": "ASCE7", "S_DS": 1.0, "S_D1": 0.6}}})"),
            "motions.site.T_L: is required (a number)");
  EXPECT_EQ(error_of(R"({"motions": {"site": {"code": "EC8", "ag_g": 0.25, "ground_type": "C", "band": {"max": 6}}}})"),
            "motions.site.band.max: EN 1998-1 defines the elastic spectrum up to 4 s, got 6");
  EXPECT_EQ(error_of(R"({"motions": {"site": {"code": "table", "table": [[0, 0.3], [1, 0.5]]}}})"),
            "motions.site.units: is required with \"table\"; accepted: \"g\", \"m/s2\", \"cm/s2\"");
  EXPECT_EQ(error_of(R"({"motions": {"list": "default", "floor": {"z_over_h": 1.5, "building_period": 0.5}}})"),
            "motions.floor.z_over_h: must be in [0, 1] (0 = ground floor, 1 = roof), got 1.5");
  EXPECT_EQ(error_of(R"({"motions": {"list": "default", "floor": {"z_over_h": 0.5}}})"),
            "motions.floor.building_period: is required (T_1 of the building, s), or list \"modes\"");
  EXPECT_EQ(error_of(R"({"motions": {"site": {}, "list": []}})"),
            "motions: both of \"site\" (a hazard-defined set) and \"list\" (motion objects or \"default\") given; give exactly one");
  EXPECT_EQ(error_of(R"({"motions": {"list": [{"type": "default_set", "floor": {"z_over_h": 0.5, "building_period": 0.5}}],
      "floor": {"z_over_h": 0.5, "building_period": 0.5}}})").substr(0, 14), "motions.floor:");
  EXPECT_EQ(error_of(R"({"motions": {"lists": []}})").substr(0, 14), "motions.lists:");
  EXPECT_EQ(error_of(R"({"motions": {"site": {"code": "EC8", "ag_g": 0.25, "ground_type": "C", "records": 0}}})"),
            "motions.site.records: must be a whole number in [1, 100]");
}

// Fragility levels in a_g (docs/sweep.md "measure": "ag") scale the set by level / a_g: exact
// only if the set made at another a_g is this one scaled. The spectral matching and the
// baseline correction are homogeneous in the target, so the two agree to rounding (1e-9 of the PGA).
TEST(SpecSite, HazardSetScalesExactlyWithAg) {
  const auto a = parse_motions(json::parse(R"({"motions": {"site": {"code": "EC8", "ag_g": 0.25, "ground_type": "C", "records": 2}}})"), ".");
  const auto b = parse_motions(json::parse(R"({"motions": {"site": {"code": "EC8", "ag_g": 0.1, "ground_type": "C", "records": 2}}})"), ".");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].size(), b[i].size());
    double pga = 0.0, diff = 0.0;
    for (std::size_t k = 0; k < a[i].size(); ++k) {
      pga = std::max(pga, std::abs(a[i].accel_h_mps2[k]));
      diff = std::max(diff, std::abs(a[i].accel_h_mps2[k] * 0.4 - b[i].accel_h_mps2[k]));
    }
    EXPECT_LT(diff, 1e-9 * pga) << i;
  }
}

}  // namespace
}  // namespace plinth
