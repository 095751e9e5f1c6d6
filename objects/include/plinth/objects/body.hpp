#pragma once
// What is simulated: the rigid body and the surface it stands on.
// Conventions (docs/physics.md): SI units, x to the right, y up, theta clockwise positive,
// so theta > 0 is rotation about the right base corner.

#include <array>
#include <optional>
#include <string>

#include "plinth/objects/enum_names.hpp"

namespace plinth {

inline constexpr double kStandardGravity = 9.80665;  // m/s^2, used to convert g to m/s^2

enum class Corner { Left, Right };
inline constexpr std::array<EnumName<Corner>, 2> kCornerNames{{{Corner::Left, "left"}, {Corner::Right, "right"}}};
constexpr const auto& enum_names(Corner) { return kCornerNames; }
inline const char* to_string(Corner c) { return name_in(kCornerNames, c); }

// A uniform rectangular block, as in the seed paper: full width 2b, full height 2h.
struct BlockGeometry {
  double width_m = 0.0;   // 2b
  double height_m = 0.0;  // 2h
  double mass_kg = 0.0;
};

// A planar rigid body standing on two base corners. The block is a special case
// (make_body(BlockGeometry)); the solver only knows this type.
struct RigidBody {
  double half_width_left_m = 0.0;   // b_l: horizontal distance from the CG to the left corner
  double half_width_right_m = 0.0;  // b_r: horizontal distance from the CG to the right corner
  double cg_height_m = 0.0;         // h: height of the CG above the base
  double mass_kg = 0.0;             // m
  double inertia_cg_kgm2 = 0.0;     // I_G: moment of inertia about the CG (out of plane)
  double top_height_m = 0.0;        // height of the top face above the base (accelerometer point)

  bool operator==(const RigidBody&) const = default;
};

// Builds the body of a uniform block: b = width/2, h = height/2, I_G = m (b^2 + h^2) / 3.
// Throws std::invalid_argument for non-positive or non-finite sizes.
RigidBody make_body(const BlockGeometry& block);

// Throws std::invalid_argument naming the offending field when the body is not physical.
void validate(const RigidBody& body);

// Derived quantities (free functions, never cached). Each corner has its own R, alpha, I_O.
double half_width(const RigidBody& body, Corner c);          // b_c
double corner_radius(const RigidBody& body, Corner c);       // R_c = sqrt(b_c^2 + h^2)
double corner_alpha(const RigidBody& body, Corner c);        // alpha_c = atan(b_c / h)
double inertia_about_corner(const RigidBody& body, Corner c);  // I_O = I_G + m R_c^2
// Frequency parameter p = sqrt(m g R / I_O) (rad/s); for a block p = sqrt(3 g / (4 R)).
double frequency_parameter(const RigidBody& body, Corner c, double g = kStandardGravity);
// Angular-velocity ratio of a rocking impact that ends rotation about `from` and starts it
// about the other corner, from conservation of angular momentum about the new pivot
// (Housner 1963): e = (I_G + m (h^2 - b_l b_r)) / (I_G + m R_new^2).
// For a uniform block this is e = 1 - 1.5 sin^2(alpha) (seed eq. 2.3).
double housner_restitution(const RigidBody& body, Corner from);

// The base surface (pad) under the body.
struct Surface {
  double mu_s = 0.0;                  // static friction coefficient: decides whether it sticks
  std::optional<double> mu_k;         // kinetic friction while slipping; default 0.88 mu_s (seed)
  std::optional<double> restitution;  // angular-velocity ratio e at impacts; default Housner's

  bool operator==(const Surface&) const = default;
};

inline constexpr double kDefaultKineticRatio = 0.88;  // seed section 4: mu_k = 0.88 mu_s

double kinetic_friction(const Surface& s);  // mu_k, or the default ratio times mu_s
// e for an impact that ends rotation about `from`: the surface's value, else Housner's
// (clamped to 0 when the formula goes negative, for very squat bodies: sin^2 alpha > 2/3).
double restitution(const Surface& s, const RigidBody& body, Corner from);
// Throws std::invalid_argument: mu < 0, mu_k > mu_s, e outside [0, 1], non-finite values.
void validate(const Surface& s);

}  // namespace plinth
