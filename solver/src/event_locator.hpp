#pragma once
// Event location on one accepted step: the earliest time in (t_start, t_end] at which a guard
// reaches zero, each guard located on the step's dense output (never by re-stepping), to
// event_tol and to no less than 8 ulp of t. Guards that are components of the dense output are
// quartics in s = (t - t0) / h and are solved as such; the others are evaluated by a probe.
// Runs only when the step-end pre-test found a guard at or below zero (integrate()).

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "dopri5.hpp"
#include "guards.hpp"

namespace plinth::detail {

// Illinois iterations of one event location: it converges superlinearly, so this is a hang
// guard (a bracket of a whole step shrinks to 1e-300 of it in far fewer).
constexpr int kMaxLocatorIterations = 200;
// Points of the scan that brackets the return of a guard that starts at zero.
constexpr int kScanPoints = 16;

struct StepSpan {
  double t_start = 0.0, t_end = 0.0;  // the step (t_end may be snapped to a sample time)
  double t0 = 0.0, h = 0.0;           // the dense output's parameter: t = t0 + s h
};

struct Crossing {
  double t = std::numeric_limits<double>::infinity();  // the first time the guard is <= 0
  int guard = -1;                                      // -1: no event on the step
};

// `start` and `end` are the guards at the step's ends. A guard is located when it ends at or
// below zero and eligible(i, start_i, end_i) holds (the mode's exclusions: a held pivot, a
// grazing start). polynomial(i, poly) fills the guard's quartic in s and returns true when it
// has one; guard_at(i, t) evaluates it otherwise. A guard that starts at (or just below) zero
// has its return bracketed by the last of the first run of positive points of a 16-point scan;
// if none is positive the event is immediate (t_start).
template <class Eligible, class Polynomial, class GuardAt>
Crossing find_earliest_crossing(const GuardValues& start, const GuardValues& end, const StepSpan& span,
                                double event_tol, Eligible&& eligible, Polynomial&& polynomial,
                                GuardAt&& guard_at) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double t_start = span.t_start, t_end = span.t_end;
  Crossing first;
  for (int i = 0; i < kGuards; ++i) {
    const double g_end = end[static_cast<std::size_t>(i)];
    if (!(g_end <= 0.0)) continue;
    double ga = start[static_cast<std::size_t>(i)];
    if (!eligible(i, ga, g_end)) continue;
    std::array<double, 5> poly{};
    const bool is_polynomial = polynomial(i, poly);
    auto guard_on_grid = [&](int j) {
      return is_polynomial ? quartic(poly, j / double(kScanPoints))
                           : guard_at(i, t_start + (t_end - t_start) * j / double(kScanPoints));
    };
    int j_start = 0;  // the step is bracketed from its 16th j_start on
    if (!(ga > 0.0)) {
      j_start = -1;
      for (int j = 1; j < kScanPoints; ++j) {
        const double gj = guard_on_grid(j);
        if (gj > 0.0) {
          j_start = j;
          ga = gj;
        } else if (j_start > 0) {
          break;
        }
      }
    }
    double b = t_end;  // where the guard is first <= 0
    if (j_start < 0) {
      b = t_start;  // it never entered the mode: the event is immediate
    } else if (is_polynomial) {
      double sa = j_start / double(kScanPoints), sb = 1.0;
      bracket_crossing(poly, sa, sb, ga, g_end, event_tol / span.h);
      if (sb < 1.0) b = span.t0 + sb * span.h;
    } else {
      // Illinois false position on the dense output, to event_tol, and to no less than 8 ulp
      // of t (an event_tol below the spacing of doubles at t could not shrink the bracket).
      double a = t_start + (t_end - t_start) * j_start / double(kScanPoints), gb = g_end;
      const double tol = std::max(event_tol, 8.0 * (std::nextafter(b, kInf) - b));
      int last = 0;
      for (int iteration = 0; b - a > tol && iteration < kMaxLocatorIterations; ++iteration) {
        const double tm = (a * gb - b * ga) / (gb - ga);
        const double tc = std::clamp(tm, a + 0.1 * tol, b - 0.1 * tol);
        const double gm = guard_at(i, tc);
        if (gm > 0.0) {
          a = tc;
          ga = gm;
          if (last == 1) gb *= 0.5;
          last = 1;
        } else {
          b = tc;
          gb = gm;
          if (last == -1) ga *= 0.5;
          last = -1;
        }
      }
    }
    if (b < first.t) {
      first.t = b;
      first.guard = i;
    }
  }
  return first;
}

}  // namespace plinth::detail
