#pragma once
// Equations of motion of every contact mode (docs/physics.md, "Equations of motion").
// Internal to the solver: plain functions of a constant Model and the forcing at one instant.
//
// Frame: the base, which accelerates with (a_h, a_v). x right, y up, theta clockwise.
// The body's CG is at G = (X, h + Y); X, Y are its displacement from the rest position.
// Corner c sits at P_c = G + Rot(theta) r_c with r_R = (b_r, -h), r_L = (-b_l, -h),
// Rot(theta) = [cos sin; -sin cos] (clockwise rotation, as the seed's R(.) of eq. 2.7).

#include <array>
#include <cmath>

#include "plinth/objects/body.hpp"
#include "plinth/solver/simulate.hpp"

namespace plinth::detail {

struct Vec2 {
  double x = 0.0, y = 0.0;
};
inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }

// theta with its cosine and sine. The integrator carries c and s as states (c' = -s theta',
// s' = c theta') so that the right-hand sides need no trigonometry. They are set from theta
// when a mode starts and are then error-controlled like theta itself (setting them again at
// every sample cost time and changed no result beyond the tolerance: bench/README).
struct Angle {
  double theta = 0.0, c = 1.0, s = 0.0;
  // theta = 0 exactly is every impact's angle: no libm call there.
  static Angle of(double theta) { return theta == 0.0 ? Angle{} : Angle{theta, std::cos(theta), std::sin(theta)}; }
};

inline Vec2 rotate(const Angle& a, Vec2 r) {  // Rot(theta) r
  return {a.c * r.x + a.s * r.y, -a.s * r.x + a.c * r.y};
}
inline Vec2 rotate_derivative(const Angle& a, Vec2 r) {  // dRot/dtheta r
  return {-a.s * r.x + a.c * r.y, -a.c * r.x - a.s * r.y};
}
inline Vec2 rotate(double theta, Vec2 r) { return rotate(Angle::of(theta), r); }
inline Vec2 rotate_derivative(double theta, Vec2 r) { return rotate_derivative(Angle::of(theta), r); }

inline int side(Corner c) { return c == Corner::Right ? 1 : -1; }  // s_c: sign of theta about c
inline Corner other(Corner c) { return c == Corner::Right ? Corner::Left : Corner::Right; }
inline int index(Corner c) { return c == Corner::Right ? 1 : 0; }

// Everything constant during a run, computed once from the validated inputs.
struct Model {
  double m = 0.0, inertia_cg = 0.0, h = 0.0, g = kStandardGravity;
  double inverse_mass = 0.0;  // 1 / m, for the accelerations of every step end
  double mu_s = 0.0, mu_k = 0.0;
  std::array<double, 2> b{};            // [L, R] half widths
  std::array<double, 2> radius{};       // R_c
  std::array<double, 2> alpha{};        // alpha_c
  std::array<double, 2> inertia_corner{};  // I_O,c = I_G + m R_c^2
  std::array<double, 2> m_over_inertia_corner{};  // m / I_O,c
  std::array<double, 2> e_from{};       // restitution of an impact ending rotation about c
  double e_mean = 0.0;                  // sqrt(e_from[0] e_from[1]): a rocking cycle's mean ratio
  std::array<double, 2> e_housner{};    // Housner's ratio from c (unclamped): the corner impulse's
  std::array<Vec2, 2> corner{};         // r_c in body coordinates, from the CG: (-b_L, -h), (b_R, -h)
  bool linearized = false;

  Vec2 corner_vector(Corner c) const { return corner[static_cast<std::size_t>(index(c))]; }
};

Model make_model(const RigidBody& body, const Surface& surface, const SimulationOptions& options);

// Base acceleration at one instant; g_eff = g + a_v is the apparent gravity (seed eq. 2.10).
struct Forcing {
  double a_h = 0.0, a_v = 0.0;
  double g_eff(const Model& model) const { return model.g + a_v; }
};

// Coulomb's static law, the one "it sticks" test of every contact (rest, a sticking pivot, an
// impulse): the tangential force or impulse the contact needs lies within mu_s times the normal
// one. `margin` < 1 shrinks the cone (the double threshold, Simulation::choose_flat).
inline bool sticks(double mu_s, double normal, double tangential, double margin = 1.0) {
  return std::abs(tangential) <= mu_s * normal * margin;
}
// The same law as a guard function, positive while the contact sticks (the pivot-slip event).
inline double friction_slack(double mu_s, double normal, double tangential) {
  return mu_s * normal - std::abs(tangential);
}

// Kinematics and contact forces of the body at one instant, in any mode.
struct Kinematics {
  Vec2 G_disp, G_vel, G_acc;  // CG displacement from rest, velocity, acceleration (base frame)
  double theta = 0.0, theta_dot = 0.0, theta_ddot = 0.0;
  double normal_force = 0.0;    // total normal contact force on the body (N)
  double friction_force = 0.0;  // total horizontal contact force on the body (N)
  double slip_velocity = 0.0;   // of the contact point(s) on the base
};

// --- flat contact (theta = 0, both corners down): rest and slide --------------------------
struct FlatForces {
  double normal_left = 0.0, normal_right = 0.0;  // N_L, N_R
  double friction = 0.0;                         // F_x, horizontal force of the base on the body
};
// Rest: F_x = m a_h, N = m g_eff, moments about the CG balance (docs/physics.md eq. R1-R3).
FlatForces rest_forces(const Model& model, const Forcing& f);
// Slide in direction sigma (sign of the slip velocity): F_x = -sigma mu_k N (seed eq. 2.11).
FlatForces slide_forces(const Model& model, const Forcing& f, int sigma);
// Relative acceleration while sliding: x'' = -a_h - sigma mu_k g_eff (seed eq. 2.11).
inline double slide_acceleration(const Model& model, const Forcing& f, int sigma) {
  return -f.a_h - sigma * model.mu_k * f.g_eff(model);
}

// --- rocking about a sticking corner -------------------------------------------------------
struct PivotDynamics {
  double theta_ddot = 0.0;
  double pivot_acc_x = 0.0;  // horizontal acceleration of the pivot (0 while it sticks)
  Vec2 contact_force;        // force of the base on the body at the pivot
};
// theta'' alone (the integrator's right-hand side), given t = dRot(theta) r_c.
inline double rock_theta_ddot(const Model& model, Corner pivot, const Angle& theta, Vec2 t, const Forcing& f) {
  const int i = index(pivot);
  if (model.linearized) {
    const int s = side(pivot);
    return -model.m * model.radius[i] * (f.a_h + s * f.g_eff(model) * (model.alpha[i] - s * theta.theta)) /
           model.inertia_corner[i];
  }
  return model.m_over_inertia_corner[i] * (t.x * f.a_h + t.y * f.g_eff(model));
}
// (I_G + m R_c^2) theta'' = m t_c . (a_h, g_eff), t_c = dRot(theta) r_c  (seed eq. 2.5);
// linearised: I_O theta'' = -m R_c (a_h + s_c g_eff (alpha_c - s_c theta)). Inline: it is
// evaluated at every step end of the rocking integration.
inline PivotDynamics rock_dynamics(const Model& model, Corner pivot, const Angle& theta, double theta_dot,
                                   const Forcing& f) {
  const Vec2 r = model.corner_vector(pivot);
  const Vec2 t = rotate_derivative(theta, r);
  const Vec2 load{f.a_h, f.g_eff(model)};
  PivotDynamics d;
  d.theta_ddot = rock_theta_ddot(model, pivot, theta, t, f);
  if (model.linearized) {
    // Small angles: the contact force follows from the same linearised kinematics (t at
    // theta = 0, no centripetal term), so friction and lift-off checks stay consistent with it.
    d.contact_force = model.m * (load - d.theta_ddot * rotate_derivative(Angle{}, r));
    return d;
  }
  // The pivot is fixed: G'' = -theta'' t - kappa with kappa = -theta'^2 Rot(theta) r.
  const Vec2 kappa = -(theta_dot * theta_dot) * rotate(theta, r);
  d.contact_force = model.m * (load - d.theta_ddot * t - kappa);
  return d;
}
inline PivotDynamics rock_dynamics(const Model& model, Corner pivot, double theta, double theta_dot,
                                   const Forcing& f) {
  return rock_dynamics(model, pivot, Angle::of(theta), theta_dot, f);
}
// Linearised rocking (K2) about `pivot` with no vertical motion, in closed form on an interval
// where a_h = a0 + a1 (t - t0):  theta'' - p^2 theta = -p^2 theta_p(t) with
// theta_p = s_c alpha_c + a_h(t) / g (linear in t, so also the particular solution), hence
//   theta(t) = theta_p(t) + A e^{p tau} + B e^{-p tau},  tau = t - t0,  p^2 = m R_c g / I_O,c
// (docs/physics.md eq. K3). Exact; the only error left is round-off.
struct LinearRocking {
  double t0 = 0.0, p = 0.0;
  double a0 = 0.0, a1 = 0.0, theta0 = 0.0;
  double q0 = 0.0, q1 = 0.0;  // theta_p = q0 + q1 tau
  double A = 0.0, B = 0.0;
  LinearRocking() = default;
  LinearRocking(const Model& model, Corner pivot, double t_start, double a_start, double a_slope, double theta,
                double theta_dot)
      : t0(t_start), p(std::sqrt(model.g * model.m_over_inertia_corner[index(pivot)] * model.radius[index(pivot)])),
        a0(a_start), a1(a_slope), theta0(theta) {
    q0 = side(pivot) * model.alpha[index(pivot)] + a0 / model.g;
    q1 = a1 / model.g;
    const double c1 = theta - q0, c2 = (theta_dot - q1) / p;  // cosh and sinh coefficients
    A = 0.5 * (c1 + c2);
    B = 0.5 * (c1 - c2);
  }
  void eval(double t, double& theta, double& theta_dot) const {
    const double tau = t - t0;
    const double ep = std::exp(p * tau), em = 1.0 / ep;
    theta = q0 + q1 * tau + A * ep + B * em;
    theta_dot = q1 + p * (A * ep - B * em);
  }
  // Work input on [t0, t] of the base's inertial load with the small-angle kinematics of K2,
  // m a_h theta' t_x (t_x = h-component of t_c at theta = 0), by parts:
  // int a theta' = a theta | - a1 int theta, and int theta in closed form.
  double work_input(double m, double t_x, double t) const {
    const double tau = t - t0;
    double theta = 0.0, theta_dot = 0.0;
    eval(t, theta, theta_dot);
    const double int_theta = q0 * tau + 0.5 * q1 * tau * tau + (A * std::expm1(p * tau) - B * std::expm1(-p * tau)) / p;
    return m * t_x * ((a0 + a1 * tau) * theta - a0 * theta0 - a1 * int_theta);
  }
};

// Vertical acceleration of corner c in flight (G'' = -(a_h, g_eff), theta'' = 0):
// P_c,y'' = -g_eff - theta'^2 (Rot(theta) r_c)_y. A pivot may leave the base only if it is >= 0.
inline double flight_corner_acc_y(const Model& model, Corner c, const Angle& theta, double theta_dot,
                                  const Forcing& f) {
  return -f.g_eff(model) - theta_dot * theta_dot * rotate(theta, model.corner_vector(c)).y;
}

// Rotation with the pivot slipping in direction sigma under kinetic friction.
// Returns false (Painlevé-type inconsistency) when the effective inertia is not positive.
bool slide_rock_dynamics(const Model& model, Corner pivot, int sigma, const Angle& theta, double theta_dot,
                         const Forcing& f, PivotDynamics& out);
inline bool slide_rock_dynamics(const Model& model, Corner pivot, int sigma, double theta, double theta_dot,
                                const Forcing& f, PivotDynamics& out) {
  return slide_rock_dynamics(model, pivot, sigma, Angle::of(theta), theta_dot, f, out);
}

// Mechanical energy relative to the base frame at rest: kinetic + m g (G_y - h).
inline double mechanical_energy(const Model& model, Vec2 G_disp, Vec2 G_vel, double theta_dot) {
  return 0.5 * model.m * dot(G_vel, G_vel) + 0.5 * model.inertia_cg * theta_dot * theta_dot +
         model.m * model.g * G_disp.y;
}

}  // namespace plinth::detail
