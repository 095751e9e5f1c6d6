#pragma once
// The event functions (guards) of the integrated modes, as data: each is positive while its
// mode holds and an event where it reaches zero (docs/physics.md "Event functions"). Per guard
// the table says which way it counts, what its round-off level is, and whether it is a
// component of the dense output (then located on that polynomial, without probes).

#include <array>
#include <limits>

#include "dopri5.hpp"
#include "dynamics.hpp"

namespace plinth::detail {

enum class Guard { Impact, Overturn, Lift, PivotSlip, PivotStick, LandLeft, LandRight, Turn, Count };
constexpr int kGuards = static_cast<int>(Guard::Count);
constexpr int guard_index(Guard g) { return static_cast<int>(g); }
using GuardValues = std::array<double, kGuards>;

// The round-off level below which a guard that starts at zero is still "at zero" (a grazing
// start, not an event): lengths and angles at atol, forces at 1e-9 m g.
enum class GuardFloor { Atol, Force };

struct GuardInfo {
  Guard guard;
  // Counted only from positive to non-positive (a turning point: away from theta = 0, then
  // back), never from a start at zero.
  bool from_positive_only;
  GuardFloor floor;
  // The component of the rock / slide-rock state the guard is (s_c theta, s_c theta'), -1 when
  // it needs a probe (forces, flight's corner heights).
  int dense_component;
};

constexpr std::array<GuardInfo, kGuards> kGuardTable = {{
    {Guard::Impact, false, GuardFloor::Atol, 0},      // s_c theta: back on the base
    {Guard::Overturn, false, GuardFloor::Atol, -1},   // overturn angle - s_c theta
    {Guard::Lift, false, GuardFloor::Force, -1},      // normal force at the pivot (K2 held: -m P_c,y'')
    {Guard::PivotSlip, false, GuardFloor::Force, -1}, // mu_s N - |F| (friction_slack)
    {Guard::PivotStick, false, GuardFloor::Atol, -1}, // sigma x': the slip stops
    {Guard::LandLeft, false, GuardFloor::Atol, -1},   // height of the left corner in flight
    {Guard::LandRight, false, GuardFloor::Atol, -1},  // height of the right corner in flight
    {Guard::Turn, true, GuardFloor::Atol, 1},         // s_c theta': moving away from theta = 0
}};
static_assert(kGuardTable[guard_index(Guard::Turn)].guard == Guard::Turn);
static_assert(guard_index(Guard::Turn) == kGuards - 1);  // the pre-test treats it last

inline double guard_floor(Guard g, const Model& model, double atol) {
  return kGuardTable[static_cast<std::size_t>(guard_index(g))].floor == GuardFloor::Force ? 1e-9 * model.m * model.g
                                                                                         : atol;
}

// The guards at one instant, and what observe() needs at the same instant.
struct Probe {
  GuardValues guard{};
  Kinematics kin;  // theta, theta', theta'' and the CG acceleration
};

// Impact, Overturn and Turn of rock and slide-rock: y[0] = theta, y[1] = theta'.
inline void set_angle_guards(Corner pivot, double overturn_angle, const StateVec& y, GuardValues& g) {
  const int sd = side(pivot);
  g[guard_index(Guard::Impact)] = sd * y[0];
  g[guard_index(Guard::Overturn)] = overturn_angle - sd * y[0];
  g[guard_index(Guard::Turn)] = sd * y[1];  // moving away from theta = 0
}

}  // namespace plinth::detail
