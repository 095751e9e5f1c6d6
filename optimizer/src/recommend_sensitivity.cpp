#include "recommend_sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

namespace plinth::detail {
namespace {

RigidBody scaled_body(RigidBody b, double k) {
  b.half_width_left_m *= k;
  b.half_width_right_m *= k;
  b.cg_height_m *= k;
  b.top_height_m *= k;
  b.inertia_cg_kgm2 *= k * k;
  return b;
}

// Aspect ratio b/h scaled by k at fixed height: the widths change, and the inertia by the
// width term of a block's m (b^2 + h^2) / 3.
RigidBody widened_body(RigidBody b, double k) {
  const double bl = b.half_width_left_m, br = b.half_width_right_m;
  b.half_width_left_m *= k;
  b.half_width_right_m *= k;
  const double mean_old = 0.5 * (bl + br), mean_new = k * mean_old;
  b.inertia_cg_kgm2 += b.mass_kg * (mean_new * mean_new - mean_old * mean_old) / 3.0;
  return b;
}

std::string row_name(const SensitivityRow& row) {
  std::ostringstream os;
  os << row.input << (row.change >= 0 ? "+" : "") << row.change;
  return os.str();
}

}  // namespace

std::vector<SensitivityRow> sensitivity_rows(Recommender& rc, const RecommendProblem& problem,
                                             const RecommendOptions& options, const Scene& scene,
                                             const std::vector<MotionBounds>& bs, const Window& w,
                                             const std::optional<PlateDesign>& plate) {
  const std::size_t n = problem.motions.size();
  // Size and aspect ratio vary the object; a chosen plate stays as it is (it is massless, and
  // widening the plated footprint would add inertia the object does not have). Each row's scene
  // is built when it is solved (a scene holds every motion: ten stored copies cost more than
  // the rows whose motions the safeguard closes without a simulation).
  auto on_chosen_plate = [&](const RigidBody& object) {
    return plate ? on_base_plate(object, plate->half_width_m) : object;
  };
  auto variant = [&](const std::string& input, double d) {
    Scene s = scene;
    if (input == "size") s.body = on_chosen_plate(scaled_body(problem.body, 1 + d));
    if (input == "aspect_ratio") s.body = on_chosen_plate(widened_body(problem.body, 1 + d));
    if (s.depth_body && input == "size") s.depth_body = on_chosen_plate(scaled_body(*problem.depth_body, 1 + d));
    if (s.depth_body && input == "aspect_ratio") {
      s.depth_body = on_chosen_plate(widened_body(*problem.depth_body, 1 + d));
    }
    if (input == "clearance") {
      s.clearance_left_m *= 1 + d;
      s.clearance_right_m *= 1 + d;
    }
    if (input == "intensity") {
      auto more = std::make_shared<std::vector<GroundMotion>>();
      more->reserve(scene.motions().size());
      for (const auto& m : scene.motions()) more->push_back(scaled(m, 1 + d));
      s.motion_set = std::move(more);
    }
    if (input == "mu_k_ratio") {
      s.ratio_min = std::min(1.0, scene.ratio_min * (1 + d));
      s.ratio_max = std::min(1.0, scene.ratio_max * (1 + d));
    }
    return s;
  };
  std::vector<std::pair<std::string, double>> variants;
  for (double d : {-options.sensitivity_step, options.sensitivity_step}) {
    for (const char* input : {"size", "aspect_ratio", "clearance", "intensity", "mu_k_ratio"}) variants.emplace_back(input, d);
  }
  // Only motions near a window bound are re-solved (sensitivity_band); the rest keep theirs.
  std::vector<bool> near(n, false);
  const double lo_ref = w.feasible ? w.lo : NAN, hi_ref = w.feasible ? w.hi : w.upper_only_hi;
  for (std::size_t i = 0; i < n; ++i) {
    const double band = options.sensitivity_band;
    if (std::isfinite(bs[i].rock_ok) && (std::isnan(hi_ref) || bs[i].rock_ok <= hi_ref * band)) near[i] = true;
    if (std::isfinite(bs[i].slide_ok) && (std::isnan(lo_ref) || bs[i].slide_ok >= lo_ref / band)) near[i] = true;
  }
  std::vector<SensitivityRow> rows;
  for (const auto& [input, d] : variants) {
    const std::vector<MotionBounds> vb = rc.all_bounds(variant(input, d), &bs, &near, "sensitivity");
    const Window vw = rc.window(vb);
    SensitivityRow row{input, d, vw.lo, vw.hi, vw.feasible, vw.hi_limit, false};
    rows.push_back(row);
  }
  std::stable_sort(rows.begin(), rows.end(),
                   [](const SensitivityRow& a, const SensitivityRow& b) { return a.input < b.input; });
  return rows;
}

void place_robustly(const RecommendProblem& problem, const RecommendOptions& options, const Window& w,
                    Recommendation& out) {
  // Robustness: the point that keeps the largest worst-case margin over the nominal window and
  // every row is placed, by the same rule, in their common window [max lo, min hi] (rows whose top
  // is only the search bound cap nothing). When the rows have no common window the nominal point
  // stays and the result says which rows it fails.
  if (!out.sensitivity.empty()) {
    double lo = w.lo, hi = w.hi_motion >= 0 ? w.hi : kInf;
    bool common = true;
    for (const auto& row : out.sensitivity) {
      if (!row.feasible) {
        common = false;
        continue;
      }
      lo = std::max(lo, row.mu_lo);
      if (row.upper_limit != Limit::SearchBound) hi = std::min(hi, row.mu_hi);
    }
    const bool capped = std::isfinite(hi);
    if (!capped) hi = std::min(w.hi, problem.mu_s_max);
    if (common && lo <= hi) {
      const auto [mu, how] = place_in(lo, hi, capped, options.uncapped_lower_margin);
      if (std::abs(mu - out.recommended_mu_s) > 0.5 * options.mu_tol) {
        out.recommended_mu_s = mu;
        out.placement = "robust_" + how;
      }
    }
  }
  out.margin_upper = w.hi / out.recommended_mu_s - 1;
  out.margin_lower = 1 - w.lo / out.recommended_mu_s;
  for (auto& row : out.sensitivity) {
    row.contains_recommendation = row.feasible && row.mu_lo <= out.recommended_mu_s && out.recommended_mu_s <= row.mu_hi;
    if (!row.contains_recommendation) {
      out.robust = false;
      out.failing_rows.push_back(row_name(row));
    }
  }
}

}  // namespace plinth::detail
