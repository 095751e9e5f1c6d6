#include "flat_modes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace plinth::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The smallest rest margin over the samples [j, j + n) against bounds shrunk by 1e-12
// relative, -k_lo g_eff < a_h < k_hi g_eff with k = min(mu_s, b/h), and g_eff > 0; a margin
// > 0 means every one of them certainly rests. Branch-free, so that it vectorises. Also the
// peak |a_h| over them.
template <bool kVertical>
double rest_margin(const Model& model, const double* ah, const double* av, std::size_t j, std::size_t n,
                   double& peak) {
  constexpr double kShrink = 1.0 - 1e-12;
  const double k_hi = kShrink * std::min(model.mu_s, model.b[0] / model.h);
  const double k_lo = kShrink * std::min(model.mu_s, model.b[1] / model.h);
  double margin = kInf, p = peak;
#pragma omp simd reduction(min : margin) reduction(max : p)
  for (std::size_t i = j; i < j + n; ++i) {
    const double g_eff = kVertical ? model.g + av[i] : model.g;
    margin = std::min(margin, std::min(kVertical ? g_eff : kInf, std::min(k_hi * g_eff - ah[i], ah[i] + k_lo * g_eff)));
    p = std::max(p, std::abs(ah[i]));
  }
  peak = p;
  return margin;
}

}  // namespace

bool rest_holds(const Model& model, double a_h, double g_eff) {
  return model.h * a_h + model.b[1] * g_eff >= 0.0 && model.b[0] * g_eff - model.h * a_h >= 0.0 &&
         sticks(model.mu_s, g_eff, a_h);
}

// Blocks that certainly rest (rest_margin) are passed whole; the first block that may not is
// scanned with the exact test. Costs one pass over the samples.
RestingRun resting_samples(const Model& model, const GroundMotion& motion, std::size_t k) {
  const double* ah = motion.accel_h_mps2.data();
  const double* av = motion.has_vertical() ? motion.accel_v_mps2.data() : nullptr;
  const std::size_t n = motion.time_s.size();
  constexpr std::size_t kBlock = 32;
  std::size_t j = k;
  double peak = 0.0;
  for (; j + kBlock <= n; j += kBlock) {
    double block_peak = peak;
    const double margin = av ? rest_margin<true>(model, ah, av, j, kBlock, block_peak)
                             : rest_margin<false>(model, ah, av, j, kBlock, block_peak);
    if (!(margin > 0.0)) break;
    peak = block_peak;
  }
  for (; j < n; ++j) {
    const double g_eff = model.g + (av ? av[j] : 0.0);
    if (!rest_holds(model, ah[j], g_eff)) break;
    peak = std::max(peak, std::abs(ah[j]));
  }
  return {j == 0 ? 0 : j - 1, peak};
}

}  // namespace plinth::detail
