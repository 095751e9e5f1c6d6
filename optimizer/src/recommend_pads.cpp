// Catalogue pads ranked against the friction window, and the tilting-plane acceptance test of a
// candidate pad (docs/recommend.md "Pads").
#include <algorithm>
#include <cmath>
#include <numbers>

#include "plinth/optimizer/recommend.hpp"

namespace plinth {

std::vector<RankedPad> rank_pads(const std::vector<PadMaterial>& catalogue, double mu_lo, double mu_hi,
                                 double reference_mu_s) {
  const bool window = std::isfinite(mu_lo) && std::isfinite(mu_hi) && mu_lo <= mu_hi;
  // |ln(mid / reference)|: how far a pad's centre is from the friction aimed at (0 without one).
  auto distance = [&](const PadMaterial& pad) {
    return std::isfinite(reference_mu_s) && reference_mu_s > 0
               ? std::abs(std::log(0.5 * (pad.mu_s_min + pad.mu_s_max) / reference_mu_s))
               : 0.0;
  };
  std::vector<RankedPad> out;
  for (const PadMaterial& pad : catalogue) {
    if (!pad.purchasable) continue;
    RankedPad r{pad};
    if (window) {
      r.fits = pad.mu_s_min >= mu_lo && pad.mu_s_max <= mu_hi;
      const double inside = std::min(pad.mu_s_max, mu_hi) - std::max(pad.mu_s_min, mu_lo);
      const double range = pad.mu_s_max - pad.mu_s_min;
      // A single measured value (min == max) either lies in the window or not.
      r.overlap_fraction = range > 0 ? std::clamp(inside / range, 0.0, 1.0) : (r.fits ? 1.0 : 0.0);
      if (pad.mu_s_min > mu_hi) r.gap = pad.mu_s_min / mu_hi - 1;
      else if (pad.mu_s_max < mu_lo) r.gap = mu_lo / pad.mu_s_max - 1;
    } else {
      // Nothing to fit: the nearest pads to the friction the answer was judged at, in ratio.
      r.gap = distance(pad);
    }
    out.push_back(std::move(r));
  }
  std::stable_sort(out.begin(), out.end(), [&](const RankedPad& a, const RankedPad& b) {
    if (a.fits != b.fits) return a.fits;
    if (a.overlap_fraction != b.overlap_fraction) return a.overlap_fraction > b.overlap_fraction;
    if (a.gap != b.gap) return a.gap < b.gap;
    // Among equals (several pads fit wholly), the one centred nearest the aim first.
    if (distance(a.pad) != distance(b.pad)) return distance(a.pad) < distance(b.pad);
    return a.pad.name < b.pad.name;
  });
  return out;
}

AcceptanceTest acceptance_test(double mu_lo, double mu_hi, double scatter, int repeats) {
  // A block slides on a plane tilted by phi once tan(phi) exceeds mu_s (statics of a block on an
  // incline), so the window maps to the tilt angles atan(mu_lo)..atan(mu_hi).
  constexpr double kDeg = 180.0 / std::numbers::pi;
  AcceptanceTest t;
  t.mu_lo = mu_lo;
  t.mu_hi = mu_hi;
  t.angle_lo_deg = std::atan(mu_lo) * kDeg;
  t.angle_hi_deg = std::atan(mu_hi) * kDeg;
  t.repeats = repeats;
  t.scatter = scatter;
  return t;
}

}  // namespace plinth
