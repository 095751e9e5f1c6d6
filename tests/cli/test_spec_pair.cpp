// The "pair" motion and the object's "depth" / "depth_profile" JSON (plinth/spec/spec.hpp,
// docs/spec.md): pairs from two record files and generated with a stated correlation, a floor
// over both components, the depth axis, and errors that name the JSON path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "plinth/objects/motion_pair.hpp"
#include "plinth/spec/spec.hpp"
#include "test_support.hpp"

namespace plinth {
namespace {

using nlohmann::json;

TEST(MotionPair, SpecPairFromTwoRecordFiles) {
  const auto dir = testing::records_dir();
  if (!dir) GTEST_SKIP() << "no records folder";
  const json spec = {{"motion",
                      {{"type", "pair"},
                       {"name", "gilroy"},
                       {"components",
                        {{{"type", "record"}, {"path", (*dir / "at2/RSN763_LOMAP_GIL067.AT2").string()}, {"units", "g"}},
                         {{"type", "record"}, {"path", (*dir / "at2/RSN763_LOMAP_GIL337.AT2").string()}, {"units", "g"}}}}}}};
  const auto ms = parse_motions(spec, ".");
  ASSERT_EQ(ms.size(), 1u);
  const GroundMotion& m = ms[0];
  EXPECT_EQ(m.name, "gilroy");
  ASSERT_TRUE(m.is_pair());
  EXPECT_EQ(m.size(), 7999u);  // MANIFEST.csv: npts of both files
  double p1 = 0, p2 = 0;
  for (std::size_t k = 0; k < m.size(); ++k) {
    p1 = std::max(p1, std::abs(m.accel_h_mps2[k]));
    p2 = std::max(p2, std::abs(m.accel_h2_mps2[k]));
  }
  // MANIFEST.csv: PGA 0.3585 g and 0.3266 g (printed to 4 digits).
  EXPECT_NEAR(p1 / kStandardGravity, 0.3585, 5e-5);
  EXPECT_NEAR(p2 / kStandardGravity, 0.3266, 5e-5);
  // RotD100 is at least either component's peak and at most their vector sum.
  EXPECT_GE(rotd100_pga(m), std::max(p1, p2));
  EXPECT_LE(rotd100_pga(m), std::hypot(p1, p2));
}

// Two independent generated components (different seeds) mixed to a stated correlation: the
// sample correlation of 8000 samples of filtered noise (a few hundred independent values)
// lies within 0.1 of it.
TEST(MotionPair, GeneratedPairWithAStatedCorrelation) {
  const json spec = json::parse(R"({"motion": {"type": "pair", "correlation": 0.8, "components": [
      {"type": "kanai_tajimi", "s0": 0.01, "duration": 40, "seed": 1, "enveloped": false},
      {"type": "kanai_tajimi", "s0": 0.01, "duration": 40, "seed": 2, "enveloped": false}]}})");
  const GroundMotion m = parse_motions(spec, ".").at(0);
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t k = 0; k < m.size(); ++k) {
    sxy += m.accel_h_mps2[k] * m.accel_h2_mps2[k];
    sxx += m.accel_h_mps2[k] * m.accel_h_mps2[k];
    syy += m.accel_h2_mps2[k] * m.accel_h2_mps2[k];
  }
  EXPECT_NEAR(sxy / std::sqrt(sxx * syy), 0.8, 0.1);
}

// The building filters each component; the pair's second component equals the floor motion of
// that component alone.
TEST(MotionPair, FloorFiltersBothComponents) {
  const std::string floor = R"("floor": {"z_over_h": 1, "building_period": 0.4, "tail": 1})";
  const json pair = json::parse(R"({"motion": {"type": "pair", "components": [
      {"type": "harmonic", "frequency": 2, "acceleration_amplitude": 0.1, "units": "g", "duration": 4},
      {"type": "harmonic", "frequency": 3, "acceleration_amplitude": 0.2, "units": "g", "duration": 4}], )" + floor + "}}");
  const json second = json::parse(R"({"motion": {"type": "harmonic", "frequency": 3, "acceleration_amplitude": 0.2,
      "units": "g", "duration": 4, )" + floor + "}}");
  const GroundMotion p = parse_motions(pair, ".").at(0), s = parse_motions(second, ".").at(0);
  ASSERT_TRUE(p.is_pair());
  ASSERT_EQ(p.time_s, s.time_s);
  for (std::size_t k = 0; k < s.size(); ++k) EXPECT_NEAR(p.accel_h2_mps2[k], s.accel_h_mps2[k], 1e-12);
}

TEST(MotionPair, BlockDepthAndBodyDepthProfile) {
  const BodyAxes block = parse_body_axes(json::parse(R"({"shape": "block", "width": 0.2, "depth": 0.4, "height": 0.8, "mass": 10})"));
  ASSERT_TRUE(block.depth);
  EXPECT_DOUBLE_EQ(block.width.half_width_left_m, 0.1);
  EXPECT_DOUBLE_EQ(block.depth->half_width_left_m, 0.2);
  EXPECT_DOUBLE_EQ(block.depth->cg_height_m, 0.4);
  EXPECT_DOUBLE_EQ(block.depth->inertia_cg_kgm2, 10 * (0.04 + 0.16) / 3);  // m (b^2 + h^2) / 3 about the other axis
  EXPECT_FALSE(parse_body_axes(json::parse(R"({"shape": "block", "width": 0.2, "height": 0.8, "mass": 10})")).depth);
  const BodyAxes body = parse_body_axes(json::parse(R"({"shape": "body", "half_width_left": 0.1, "half_width_right": 0.1,
      "cg_height": 0.3, "mass": 5, "radius_of_gyration": 0.2,
      "depth_profile": {"half_width_left": 0.05, "half_width_right": 0.15, "radius_of_gyration": 0.25}})"));
  ASSERT_TRUE(body.depth);
  EXPECT_DOUBLE_EQ(body.depth->half_width_right_m, 0.15);
  EXPECT_DOUBLE_EQ(body.depth->cg_height_m, 0.3);
  EXPECT_NEAR(body.depth->inertia_cg_kgm2, 5 * 0.0625, 1e-15);
}

std::string error_of(const std::string& text, bool body = false) {
  try {
    if (body) {
      parse_body_axes(json::parse(text));
    } else {
      parse_motions(json::parse(text), ".");
    }
  } catch (const SpecError& e) {
    return e.what();
  }
  return "";
}

TEST(MotionPair, ErrorsNameTheJsonPath) {
  EXPECT_EQ(error_of(R"({"motion": {"type": "pair", "components": [{"type": "harmonic", "frequency": 2,
      "acceleration_amplitude": 0.1, "units": "g"}]}})").rfind("motion.components: is required", 0), 0u);
  EXPECT_EQ(error_of(R"({"motion": {"type": "pair", "correlation": 2, "components": [
      {"type": "inline", "dt": 0.1, "accel": [0, 1, 0], "units": "g"},
      {"type": "inline", "dt": 0.1, "accel": [0, 1, 0], "units": "g"}]}})").rfind("motion.correlation: 2 is outside", 0), 0u);
  EXPECT_EQ(error_of(R"({"motion": {"type": "pair", "components": [
      {"type": "inline", "dt": 0.1, "accel": [0, 1, 0], "units": "g"},
      {"type": "inline", "dt": 0.1, "accel": [0, 1, 0], "units": "g",
       "vertical": {"type": "inline", "dt": 0.1, "accel": [0, 1, 0], "units": "g"}}]}})").rfind("motion.components[1]: has a vertical", 0), 0u);
  EXPECT_EQ(error_of(R"({"shape": "block", "width": 0.2, "depth": -1, "height": 0.8, "mass": 10})", true).rfind("object.depth:", 0), 0u);
  EXPECT_EQ(error_of(R"({"shape": "block", "width": 0.2, "depth_profile": {}, "height": 0.8, "mass": 10})", true)
                .rfind("object.depth_profile: belongs to", 0), 0u);
}

}  // namespace
}  // namespace plinth
