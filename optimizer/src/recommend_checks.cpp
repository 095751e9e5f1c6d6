// Direct simulations at given frictions: the confirmation of a window's edges, every motion
// checked at one friction, and the friction curves of the report.
#include <algorithm>
#include <cmath>

#include "recommend_bounds.hpp"

namespace plinth::detail {

// Counts motions (a group's cases: once) breaking the upper (or the sliding) limit at mu, by direct simulation.
int Recommender::count_failures(const Scene& sc, double mu, bool upper) {
  std::vector<int> f(sc.motions().size(), 0);
  parallel_for(sc.motions().size(), o_.threads, [&](std::size_t i) {
    if (upper) {
      f[i] = geometric_closure(sc, i) != Limit::None || upper_violation(sc, i, mu) != Limit::None ? 1 : 0;
    } else {
      f[i] = slide_fails(sc, i, mu) ? 1 : 0;
    }
  });
  std::vector<bool> fails(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) fails[i] = f[i] != 0;
  return failing_motions(fails);
}

WindowBound Recommender::confirm(const Scene& sc, double mu, int motion, Limit limit, bool upper) {
  WindowBound wb;
  wb.mu_s = mu;
  wb.motion = motion;
  wb.limit = limit;
  if (motion < 0) {
    wb.confirmed = true;  // the search range closes it: nothing to confirm
    wb.inside_mu_s = wb.outside_mu_s = mu;
    return wb;
  }
  const int m = allowed_failures();
  const double tol = o_.mu_tol;
  wb.inside_mu_s = upper ? mu - tol : mu + tol;
  wb.outside_mu_s = upper ? mu + 2 * tol : mu - 2 * tol;
  wb.confirmed = count_failures(sc, wb.inside_mu_s, upper) <= m && count_failures(sc, wb.outside_mu_s, upper) > m;
  return wb;
}

MotionCheck Recommender::check(const Scene& sc, std::size_t i, double mu, SimulationResult* rock_result) {
  const SimulationResult hi =
      run(sc.body_of(i), rock_surface(sc, mu), sc.motions()[i], summary_options(o_.simulation, false));
  const SimulationResult lo = run(sc.body_of(i), slide_surface(sc, mu), sc.motions()[i], slide_options());
  auto mode_reached = [](const SimulationResult& r) {
    const ModeTimes& t = r.time_in_mode;
    if (t.flight > 0) return Mode::Flight;
    if (t.slide_rock > 0) return Mode::SlideRock;
    if (t.rock > 0) return Mode::Rock;
    if (t.slide > 0) return Mode::Slide;
    return Mode::Rest;
  };
  MotionCheck c;
  c.mode_reached = std::max(mode_reached(hi), mode_reached(lo));
  c.overturned = hi.overturned || lo.overturned;
  c.max_slide_m = std::max(lo.max_abs_slide, hi.max_abs_slide);
  c.max_slide_left_m = std::max(lo.max_slide_left, hi.max_slide_left);
  c.max_slide_right_m = std::max(lo.max_slide_right, hi.max_slide_right);
  c.max_theta_over_alpha = std::max(hi.max_theta_over_alpha, lo.max_theta_over_alpha);
  c.peak_abs_acceleration_mps2 = std::max(hi.peak_abs_acceleration_mps2, lo.peak_abs_acceleration_mps2);
  c.passes = upper_violation(hi) == Limit::None && geometric_closure(sc, i) == Limit::None && slide_excess(sc, lo) <= 0.0;
  if (rock_result) *rock_result = hi;
  return c;
}

FrictionCurve Recommender::curves(const Scene& sc) {
  FrictionCurve fc;
  const int n = o_.curve_points;
  for (int k = 0; k < n; ++k) {
    fc.mu_s.push_back(p_.mu_s_min * std::pow(p_.mu_s_max / p_.mu_s_min, double(k) / std::max(1, n - 1)));
  }
  const std::size_t nm = sc.motions().size();
  fc.max_theta_over_alpha.assign(nm, std::vector<double>(fc.mu_s.size()));
  fc.max_slide_m.assign(nm, std::vector<double>(fc.mu_s.size()));
  const SimulationOptions so = summary_options(o_.simulation, false);
  std::atomic<std::size_t> done{0};
  const std::size_t total = nm * fc.mu_s.size();
  parallel_for(total, o_.threads, [&](std::size_t t) {
    const std::size_t i = t / fc.mu_s.size(), k = t % fc.mu_s.size();
    const SimulationResult r = run(sc.body_of(i), nominal_surface(sc, fc.mu_s[k]), sc.motions()[i], so);
    fc.max_theta_over_alpha[i][k] = r.max_theta_over_alpha;
    fc.max_slide_m[i][k] = r.max_abs_slide;
    progress("curves", double(++done) / double(total));
  });
  return fc;
}

}  // namespace plinth::detail
