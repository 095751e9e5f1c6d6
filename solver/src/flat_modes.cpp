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

// First tau in (0, tau_max] where q(tau) = A tau^2 + B tau + C (C >= 0) reaches zero from above.
double first_root(double A, double B, double C, double tau_max) {
  if (C <= 0.0) {
    if (B < 0.0 || (B == 0.0 && A < 0.0)) return 0.0;
    if (A < 0.0) {
      const double r = -B / A;
      return r <= tau_max ? r : kInf;
    }
    return kInf;
  }
  if (A == 0.0) {
    if (B >= 0.0) return kInf;
    const double r = -C / B;
    return r <= tau_max ? r : kInf;
  }
  const double disc = B * B - 4.0 * A * C;
  if (disc < 0.0) return kInf;
  const double sq = std::sqrt(disc);
  const double q = -0.5 * (B + (B >= 0 ? sq : -sq));  // stable pair of roots q/A and C/q
  double best = kInf;
  for (double r : {q / A, q != 0.0 ? C / q : kInf})
    if (r > 0.0 && r <= tau_max) best = std::min(best, r);
  return best;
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

RestPiece rest_piece(const Model& model, const Segment& s, double t) {
  const double width = model.b[0] + model.b[1];
  // Constraint values per unit mass: N_L, N_R, mu_s N - F, mu_s N + F.
  auto constraints = [&](const Forcing& f, std::array<double, 4>& c) {
    const double g_eff = f.g_eff(model);
    c[0] = (model.h * f.a_h + model.b[1] * g_eff) / width;
    c[1] = (model.b[0] * g_eff - model.h * f.a_h) / width;
    c[2] = model.mu_s * g_eff - f.a_h;
    c[3] = model.mu_s * g_eff + f.a_h;
  };
  const Forcing f0 = s.at(t);
  const Forcing f1 = s.at(s.t1);
  std::array<double, 4> c0{}, c1{};
  constraints(f0, c0);
  constraints(f1, c1);
  // A constraint within round-off of zero at the start counts as zero: it is violated now only
  // if it is decreasing (otherwise rest -> slip -> stick would repeat at one instant).
  const double round_off = 1e-12 * (model.g + std::abs(f0.a_h) + std::abs(f0.a_v));
  double t_cross = kInf;
  std::array<bool, 4> hit{};
  for (int i = 0; i < 4; ++i) {
    double tc = kInf;
    if (c0[i] < -round_off) {
      tc = t;
    } else if (c1[i] < 0.0) {
      tc = t + (s.t1 - t) * std::max(0.0, c0[i]) / (std::max(0.0, c0[i]) - c1[i]);
    }
    if (tc < t_cross - 1e-15) {
      t_cross = tc;
      hit = {};
    }
    if (tc != kInf && std::abs(tc - t_cross) <= 1e-15) hit[static_cast<std::size_t>(i)] = true;
  }
  // At the crossing the violated constraint is exactly zero: which one it was.
  return {t_cross, {hit[0], hit[1], hit[2] ? -1 : (hit[3] ? 1 : 0)}};
}

SlidePiece slide_piece(const Model& model, const Segment& s, double t, double x, double v, int sigma,
                       bool vertical) {
  SlidePiece p;
  const Forcing f0 = s.at(t);
  const double mu = model.mu_k;
  const double sg = static_cast<double>(sigma);
  p.c0 = slide_acceleration(model, f0, sigma);
  p.c1 = -(s.sh + sg * mu * s.sv);
  p.x0 = x;
  p.v0 = v;
  const double tau_max = s.t1 - t;
  // sigma x'(tau) = sigma v0 + sigma c0 tau + sigma c1 tau^2 / 2. Starting from zero slip
  // velocity at the friction limit (mu_k = mu_s), sigma c0 is zero up to round-off and the
  // trend c1 decides.
  double b = sg * p.c0;
  if (v == 0.0 && std::abs(b) <= 1e-12 * (model.g + std::abs(f0.a_h) + std::abs(f0.a_v))) b = 0.0;
  const double tau_stick = first_root(0.5 * sg * p.c1, b, std::max(0.0, sg * v), tau_max);
  // Apparent gravity reaching zero: liftoff into flight.
  const double g0 = f0.g_eff(model);
  double tau_fly = kInf;
  if (s.sv < 0.0) tau_fly = g0 / -s.sv;
  if (tau_fly > tau_max) tau_fly = kInf;
  p.tau = std::min({tau_stick, tau_fly, tau_max});
  p.sticks = p.tau == tau_stick;
  p.flies = p.tau == tau_fly;
  // Friction dissipation mu_k m ∫ g_eff |x'| dt: v keeps its sign on the piece, so without
  // vertical motion it is mu_k m g |dx|; with it the integrand is cubic and 2-point
  // Gauss-Legendre is exact.
  const double x1 = p.x_at(p.tau);
  p.friction_j = mu * model.m * model.g * std::abs(x1 - x);
  if (vertical) {
    const double gx = 0.5 / std::sqrt(3.0);
    p.friction_j = 0.0;
    for (double node : {0.5 - gx, 0.5 + gx}) {
      const double u = node * p.tau;
      p.friction_j += 0.5 * p.tau * mu * model.m * s.at(t + u).g_eff(model) * std::abs(p.v_at(u));
    }
  }
  return p;
}

}  // namespace plinth::detail
