#pragma once
// The forcing of one sample interval of a piecewise-linear record: the base accelerations are
// linear in t there, so every right-hand side is smooth inside it and a record sample is a
// breakpoint (docs/physics.md "Ground motion"). After the record the base is still.

#include <cstddef>

#include "dynamics.hpp"
#include "plinth/objects/ground_motion.hpp"

namespace plinth::detail {

// a_h(t) = ah0 + sh (t - t0), a_v(t) = av0 + sv (t - t0) on [t0, t1].
struct Segment {
  double t0 = 0.0, t1 = 0.0;
  double ah0 = 0.0, sh = 0.0, av0 = 0.0, sv = 0.0;
  Forcing at(double t) const { return {ah0 + sh * (t - t0), av0 + sv * (t - t0)}; }
};

// The sample interval holding t, searched forward from `k` (a run only moves forward in time,
// so the search is amortised O(1)) and left in `k`; from the record's end to t_final, the still
// base.
inline Segment segment_at(const GroundMotion& motion, double t, double t_record_end, double t_final,
                          std::size_t& k) {
  const auto& ts = motion.time_s;
  if (t >= t_record_end) return {t_record_end, t_final, 0, 0, 0, 0};
  while (k + 2 < ts.size() && ts[k + 1] <= t) ++k;
  const double dt = ts[k + 1] - ts[k];
  const auto& ah = motion.accel_h_mps2;
  Segment s{ts[k], ts[k + 1], ah[k], (ah[k + 1] - ah[k]) / dt, 0, 0};
  if (motion.has_vertical()) {
    const auto& av = motion.accel_v_mps2;
    s.av0 = av[k];
    s.sv = (av[k + 1] - av[k]) / dt;
  }
  return s;
}

}  // namespace plinth::detail
