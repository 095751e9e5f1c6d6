#include "plinth/objects/body.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "plinth/objects/number_text.hpp"

namespace plinth {
namespace {

// A positive, finite length/mass/inertia; `accepted` tells the user what to give instead.
void require_positive(double v, const char* field, const char* accepted) {
  if (!std::isfinite(v) || v <= 0.0)
    throw std::invalid_argument(std::string(field) + " " + number_text(v, Significant{10}) + " is not accepted: " + accepted);
}

}  // namespace

RigidBody make_body(const BlockGeometry& block) {
  require_positive(block.width_m, "width_m", "give the full base width, a finite number > 0 in m");
  require_positive(block.height_m, "height_m", "give the full height, a finite number > 0 in m");
  require_positive(block.mass_kg, "mass_kg", "give a finite mass > 0 in kg");
  const double b = 0.5 * block.width_m;
  const double h = 0.5 * block.height_m;
  RigidBody body;
  body.half_width_left_m = b;
  body.half_width_right_m = b;
  body.cg_height_m = h;
  body.mass_kg = block.mass_kg;
  // Uniform rectangle: I_G = m ((2b)^2 + (2h)^2) / 12 = m (b^2 + h^2) / 3.
  body.inertia_cg_kgm2 = block.mass_kg * (b * b + h * h) / 3.0;
  body.top_height_m = block.height_m;
  if (!std::isfinite(body.inertia_cg_kgm2))
    throw std::invalid_argument("width_m, height_m, mass_kg: the block's inertia m (b^2 + h^2) / 3 overflows; "
                                "give sizes in m and the mass in kg");
  validate(body);
  return body;
}

void validate(const RigidBody& body) {
  require_positive(body.half_width_left_m, "half_width_left_m",
                   "the CG must lie strictly inside the base: give a finite distance > 0 in m");
  require_positive(body.half_width_right_m, "half_width_right_m",
                   "the CG must lie strictly inside the base: give a finite distance > 0 in m");
  require_positive(body.cg_height_m, "cg_height_m", "give a finite CG height > 0 in m");
  require_positive(body.mass_kg, "mass_kg", "give a finite mass > 0 in kg");
  require_positive(body.inertia_cg_kgm2, "inertia_cg_kgm2", "give a finite moment of inertia > 0 in kg m^2");
  // The CG of a solid lies inside its convex hull, so it cannot be above the top face.
  if (!std::isfinite(body.top_height_m) || body.top_height_m < body.cg_height_m)
    throw std::invalid_argument("top_height_m " + number_text(body.top_height_m, Significant{10}) +
                                " is not accepted: give a finite height >= cg_height_m " +
                                number_text(body.cg_height_m, Significant{10}) + " m");
  for (Corner c : {Corner::Left, Corner::Right}) {
    if (!std::isfinite(inertia_about_corner(body, c)))
      throw std::invalid_argument("body dimensions overflow: I_O is not finite; give sizes in m and mass in kg");
  }
}

double half_width(const RigidBody& body, Corner c) {
  return c == Corner::Left ? body.half_width_left_m : body.half_width_right_m;
}

double corner_radius(const RigidBody& body, Corner c) { return std::hypot(half_width(body, c), body.cg_height_m); }

double corner_alpha(const RigidBody& body, Corner c) { return std::atan2(half_width(body, c), body.cg_height_m); }

double inertia_about_corner(const RigidBody& body, Corner c) {
  const double r = corner_radius(body, c);
  return body.inertia_cg_kgm2 + body.mass_kg * r * r;  // parallel-axis theorem
}

double frequency_parameter(const RigidBody& body, Corner c, double g) {
  return std::sqrt(body.mass_kg * g * corner_radius(body, c) / inertia_about_corner(body, c));
}

double housner_restitution(const RigidBody& body, Corner from) {
  const Corner to = from == Corner::Left ? Corner::Right : Corner::Left;
  const double h = body.cg_height_m;
  const double m = body.mass_kg;
  const double r_new = corner_radius(body, to);
  return (body.inertia_cg_kgm2 + m * (h * h - body.half_width_left_m * body.half_width_right_m)) /
         (body.inertia_cg_kgm2 + m * r_new * r_new);
}

double kinetic_friction(const Surface& s) { return s.mu_k ? *s.mu_k : kDefaultKineticRatio * s.mu_s; }

double restitution(const Surface& s, const RigidBody& body, Corner from) {
  if (s.restitution) return *s.restitution;
  // Housner's ratio is negative for squat bodies (block: sin^2 alpha > 2/3); a unilateral
  // contact cannot reverse the rotation, so the impact then simply ends rocking (e = 0).
  const double e = housner_restitution(body, from);
  return e < 0.0 ? 0.0 : (e > 1.0 ? 1.0 : e);
}

void validate(const Surface& s) {
  if (!std::isfinite(s.mu_s) || s.mu_s < 0.0)
    throw std::invalid_argument("mu_s " + number_text(s.mu_s, Significant{10}) + " is not accepted: give a finite friction coefficient >= 0");
  if (s.mu_k) {
    const double mk = *s.mu_k;
    if (!std::isfinite(mk) || mk < 0.0)
      throw std::invalid_argument("mu_k " + number_text(mk, Significant{10}) + " is not accepted: give a finite friction coefficient >= 0");
    if (mk > s.mu_s)
      throw std::invalid_argument("mu_k " + number_text(mk, Significant{10}) + " is larger than mu_s " + number_text(s.mu_s, Significant{10}) +
                                  ": kinetic friction must not exceed static friction");
  }
  if (s.restitution) {
    const double e = *s.restitution;
    if (!std::isfinite(e) || e < 0.0 || e > 1.0)
      throw std::invalid_argument("restitution " + number_text(e, Significant{10}) + " is not accepted: give e in [0, 1], or leave it unset "
                                  "for Housner's value");
  }
}

}  // namespace plinth
