// Body and surface: derived quantities against the closed forms of a uniform block
// (Housner 1963; seed sections 2.1-2.3) and an independent angular-momentum computation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "plinth/objects/body.hpp"

namespace plinth {
namespace {

// Derived quantities are a few flops from the inputs: agreement to ~1e-14 relative is
// rounding; 1e-12 leaves room without hiding a wrong formula.
constexpr double kRel = 1e-12;

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no exception>";
}

TEST(Body, BlockDerivedQuantitiesMatchClosedForms) {
  const double m = 45.0;
  const RigidBody body = make_body({0.32, 0.80, m});
  const double b = 0.16, h = 0.40;
  const double R = std::sqrt(b * b + h * h);
  const double alpha = std::atan(b / h);
  for (Corner c : {Corner::Left, Corner::Right}) {
    EXPECT_NEAR(half_width(body, c), b, kRel * b);
    EXPECT_NEAR(corner_radius(body, c), R, kRel * R);
    EXPECT_NEAR(corner_alpha(body, c), alpha, kRel * alpha);
    // Uniform block about a base corner: I_O = 4/3 m R^2.
    EXPECT_NEAR(inertia_about_corner(body, c), 4.0 / 3.0 * m * R * R, kRel * m * R * R);
    EXPECT_NEAR(frequency_parameter(body, c), std::sqrt(3.0 * kStandardGravity / (4.0 * R)), kRel * 10.0);
    const double s = std::sin(alpha);
    EXPECT_NEAR(housner_restitution(body, c), 1.0 - 1.5 * s * s, kRel);  // seed eq. 2.3
  }
  EXPECT_DOUBLE_EQ(body.top_height_m, 0.80);
  EXPECT_DOUBLE_EQ(body.cg_height_m, 0.40);
}

TEST(Body, GeneralBodyWithBlockPropertiesReducesToBlock) {
  const RigidBody block = make_body({0.5, 1.5, 12.0});
  RigidBody general;
  general.half_width_left_m = 0.25;
  general.half_width_right_m = 0.25;
  general.cg_height_m = 0.75;
  general.mass_kg = 12.0;
  general.inertia_cg_kgm2 = 12.0 * (0.5 * 0.5 + 1.5 * 1.5) / 12.0;  // m (w^2 + H^2) / 12
  general.top_height_m = 1.5;
  EXPECT_NO_THROW(validate(general));
  for (Corner c : {Corner::Left, Corner::Right}) {
    EXPECT_NEAR(corner_radius(general, c), corner_radius(block, c), kRel);
    EXPECT_NEAR(inertia_about_corner(general, c), inertia_about_corner(block, c), kRel * 10.0);
    EXPECT_NEAR(frequency_parameter(general, c), frequency_parameter(block, c), kRel * 10.0);
    EXPECT_NEAR(housner_restitution(general, c), housner_restitution(block, c), kRel);
  }
}

RigidBody asymmetric_body() {
  RigidBody body;
  body.half_width_left_m = 0.10;
  body.half_width_right_m = 0.30;
  body.cg_height_m = 0.50;
  body.mass_kg = 7.0;
  body.inertia_cg_kgm2 = 0.4;
  body.top_height_m = 0.9;
  return body;
}

TEST(Body, MirroredAsymmetricBodySwapsCorners) {
  const RigidBody body = asymmetric_body();
  RigidBody mirror = body;
  std::swap(mirror.half_width_left_m, mirror.half_width_right_m);
  EXPECT_NE(corner_alpha(body, Corner::Left), corner_alpha(body, Corner::Right));
  for (auto [c, other] : {std::pair{Corner::Left, Corner::Right}, std::pair{Corner::Right, Corner::Left}}) {
    EXPECT_DOUBLE_EQ(corner_radius(body, c), corner_radius(mirror, other));
    EXPECT_DOUBLE_EQ(corner_alpha(body, c), corner_alpha(mirror, other));
    EXPECT_DOUBLE_EQ(inertia_about_corner(body, c), inertia_about_corner(mirror, other));
    EXPECT_DOUBLE_EQ(frequency_parameter(body, c), frequency_parameter(mirror, other));
    EXPECT_DOUBLE_EQ(housner_restitution(body, c), housner_restitution(mirror, other));
  }
}

// Independent check of the header's formula: angular momentum about the new pivot is
// conserved through the impact (impulse acts there). Body at theta = 0 rotating at w about
// the left corner O; the right corner O' becomes the pivot.
TEST(Body, HousnerRatioEqualsAngularMomentumBalanceForAsymmetricBody) {
  const RigidBody body = asymmetric_body();
  const double m = body.mass_kg, IG = body.inertia_cg_kgm2;
  const double bl = body.half_width_left_m, br = body.half_width_right_m, h = body.cg_height_m;
  // Positions relative to the CG: O = (-bl, -h), O' = (br, -h).
  const double w = 1.0;
  // v_G = w x (G - O) with w out of plane: (-w * (G-O).y, w * (G-O).x) = (-w h, w bl).
  const double vx = -w * h, vy = w * bl;
  // H about O' = IG w + m (G - O') x v_G, G - O' = (-br, h).
  const double H = IG * w + m * ((-br) * vy - h * vx);
  const double I_new = IG + m * (br * br + h * h);
  EXPECT_NEAR(housner_restitution(body, Corner::Left), H / I_new / w, kRel);
}

TEST(Body, SquatBlockHousnerIsNegativeAndRestitutionClampsToZero) {
  // sin^2 alpha = 0.8 > 2/3: the formula is negative; the impact ends rocking instead.
  const RigidBody squat = make_body({2.0, 1.0, 1.0});
  EXPECT_LT(housner_restitution(squat, Corner::Left), 0.0);
  EXPECT_EQ(restitution(Surface{0.5, std::nullopt, std::nullopt}, squat, Corner::Left), 0.0);
}

TEST(Surface, DefaultsAreSeedKineticRatioAndHousner) {
  const RigidBody body = make_body({0.3, 1.0, 10.0});
  const Surface s{0.5, std::nullopt, std::nullopt};
  EXPECT_DOUBLE_EQ(kinetic_friction(s), 0.88 * 0.5);
  EXPECT_DOUBLE_EQ(restitution(s, body, Corner::Right), housner_restitution(body, Corner::Right));
  const Surface given{0.5, 0.3, 0.7};
  EXPECT_DOUBLE_EQ(kinetic_friction(given), 0.3);
  EXPECT_DOUBLE_EQ(restitution(given, body, Corner::Right), 0.7);
  EXPECT_NO_THROW(validate(given));
  EXPECT_NO_THROW(validate(Surface{0.0, std::nullopt, std::nullopt}));
}

TEST(Surface, InvalidValuesNameTheField) {
  EXPECT_EQ(error_of([] { validate(Surface{0.35, 0.5, std::nullopt}); }), std::string("mu_k 0.5 is larger than mu_s 0.35: kinetic friction must not exceed static friction"));
  EXPECT_NE(error_of([] { validate(Surface{-0.1, std::nullopt, std::nullopt}); }).find("mu_s -0.1"), std::string::npos);
  EXPECT_NE(error_of([] { validate(Surface{std::nan(""), std::nullopt, std::nullopt}); }).find("mu_s"), std::string::npos);
  EXPECT_NE(error_of([] { validate(Surface{0.3, -0.1, std::nullopt}); }).find("mu_k -0.1"), std::string::npos);
  EXPECT_NE(error_of([] { validate(Surface{0.3, std::nullopt, 1.2}); }).find("restitution 1.2"), std::string::npos);
  EXPECT_NE(error_of([] { validate(Surface{0.3, std::nullopt, -0.1}); }).find("[0, 1]"), std::string::npos);
}

TEST(Body, InvalidGeometryNamesTheField) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NE(error_of([] { make_body({0.0, 1.0, 1.0}); }).find("width_m 0"), std::string::npos);
  EXPECT_NE(error_of([] { make_body({0.3, -1.0, 1.0}); }).find("height_m -1"), std::string::npos);
  EXPECT_NE(error_of([] { make_body({0.3, 1.0, std::nan("")}); }).find("mass_kg"), std::string::npos);
  EXPECT_NE(error_of([&] { make_body({inf, 1.0, 1.0}); }).find("width_m"), std::string::npos);
  EXPECT_NE(error_of([] { make_body({1e200, 1e200, 1e200}); }).find("overflows"), std::string::npos);
  RigidBody body = asymmetric_body();
  body.top_height_m = 0.2;  // below the CG
  EXPECT_NE(error_of([&] { validate(body); }).find("top_height_m"), std::string::npos);
  body = asymmetric_body();
  body.inertia_cg_kgm2 = 0.0;
  EXPECT_NE(error_of([&] { validate(body); }).find("inertia_cg_kgm2"), std::string::npos);
  body = asymmetric_body();
  body.half_width_left_m = -0.1;  // CG outside the base
  EXPECT_NE(error_of([&] { validate(body); }).find("half_width_left_m"), std::string::npos);
}

}  // namespace
}  // namespace plinth
