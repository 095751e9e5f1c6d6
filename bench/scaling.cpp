// Scaling: cost of simulate() versus record length (1e3 ... 1e6 samples) for resting, sliding
// and rocking bodies under stationary noise, and versus the number of events (free rocking
// with restitution e -> 1, so the Zeno sequence grows). A slope ~1 on log-log is linear growth.
// Usage: bench_scaling [results_dir]   (writes scaling.csv, scaling_length.svg, scaling_events.svg)
#include <cmath>
#include <cstdio>

#include "bench_common.hpp"
#include "plinth/objects/generators.hpp"
#include "plinth/solver/simulate.hpp"
#include "plinth/report/svg_plot.hpp"

namespace plinth::bench {
namespace {

// Least-squares slope of log y against log x.
double log_log_slope(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// Stationary Kanai-Tajimi noise (no envelope: the same activity per second at any length).
GroundMotion stationary(std::size_t samples, double pga_g) {
  KanaiTajimiSpec spec = bench::stationary_noise(samples, 11);
  spec.s0_m2_s3 = 1.0;
  GroundMotion m = make_kanai_tajimi(spec);
  // Scale by a fixed factor (from the first 1000 samples' peak), not to each record's own PGA,
  // so that longer records are the same process, not a quieter one.
  double peak = 0.0;
  for (std::size_t i = 0; i < std::min<std::size_t>(1000, m.size()); ++i) peak = std::max(peak, std::abs(m.accel_h_mps2[i]));
  return scaled(m, pga_g * kStandardGravity / peak);
}

}  // namespace
}  // namespace plinth::bench

int main(int argc, char** argv) {
  using namespace plinth;
  using namespace plinth::bench;
  const fs::path dir = results_dir(argc, argv);
  Csv csv(dir / "scaling.csv", "study,scene,n,seconds_per_run,impacts,events_or_samples");

  // --- record length ---
  struct Case {
    std::string name;
    RigidBody body;
    Surface surface;
  };
  const std::vector<Case> cases = {
      {"rest", make_body({1.0, 1.0, 100.0}), Surface{0.8, std::nullopt, std::nullopt}},
      {"slide", make_body({1.0, 1.0, 100.0}), Surface{0.2, std::nullopt, std::nullopt}},
      // Large and slender (b = 1 m, h = 5 m): it rocks for ~90 % of the record without overturning.
      {"rock", make_body({2.0, 10.0, 100.0}), Surface{0.8, std::nullopt, std::nullopt}},
  };
  const std::vector<std::size_t> lengths = {1000, 3000, 10000, 30000, 100000, 300000, 1000000};
  plot::Figure length_fig;
  length_fig.axes.title = "cost vs record length (stationary Kanai-Tajimi noise, 200 Hz)";
  length_fig.axes.x_label = "samples";
  length_fig.axes.y_label = "CPU time per simulation [s]";
  length_fig.axes.log_x = length_fig.axes.log_y = true;
  std::printf("cost vs record length (200 Hz stationary noise, PGA ~0.3 g):\n");
  std::vector<GroundMotion> motions;
  for (const std::size_t n : lengths) motions.push_back(stationary(n, 0.3));
  for (const Case& c : cases) {
    plot::Series series;
    series.markers = true;
    std::vector<double> xs, ys;
    for (std::size_t k = 0; k < lengths.size(); ++k) {
      const GroundMotion& m = motions[k];
      const SimulationOptions o;
      const SimulationResult r = simulate(c.body, c.surface, m, o);
      const double t = seconds_per_call([&] { keep(simulate(c.body, c.surface, m, o).max_abs_theta); }, 0.02,
                                        lengths[k] >= 300000 ? 2 : 5);
      xs.push_back(static_cast<double>(lengths[k]));
      ys.push_back(t);
      std::printf("  %-6s n = %8zu: %10.3e s  (%.1f ns/sample; impacts %d, slid %.2f s, rocked %.2f s, %s)\n",
                  c.name.c_str(), lengths[k], t, 1e9 * t / lengths[k], r.impacts, r.time_in_mode.slide,
                  r.time_in_mode.rock + r.time_in_mode.slide_rock, to_string(r.termination));
      csv.row("length", c.name, lengths[k], t, r.impacts, lengths[k]);
    }
    const double slope = log_log_slope(xs, ys);
    std::printf("  %-6s log-log slope %.3f\n", c.name.c_str(), slope);
    char label[64];
    std::snprintf(label, sizeof label, "%s (slope %.2f)", c.name.c_str(), slope);
    series.label = label;
    series.x = xs;
    series.y = ys;
    length_fig.series.push_back(series);
  }
  plot::write_svg(dir / "scaling_length.svg", length_fig);

  // --- number of events: free rocking, e -> 1 ---
  std::printf("cost vs number of impacts (free rocking from 0.6 alpha, b = 0.1 m, h = 0.5 m, e -> 1):\n");
  const RigidBody body = make_body({0.2, 1.0, 1.0});
  const double alpha = corner_alpha(body, Corner::Right);
  std::vector<double> xs, ys;
  for (const double e : {0.5, 0.7, 0.8, 0.9, 0.95, 0.98, 0.99, 0.995}) {
    SimulationOptions o;
    o.initial.theta = 0.6 * alpha;
    o.after_motion_s = 0.0;
    const Surface s{0.8, 0.8, e};
    const GroundMotion still{"still", {0.0, 200.0}, {0.0, 0.0}, {}};
    const SimulationResult r = simulate(body, s, still, o);
    const double t = seconds_per_call([&] { keep(simulate(body, s, still, o).impacts); });
    xs.push_back(r.impacts);
    ys.push_back(t);
    std::printf("  e = %.3f: %6d impacts, %10.3e s  (%.2f us/impact, %s)\n", e, r.impacts, t, 1e6 * t / r.impacts,
                to_string(r.termination));
    csv.row("events", "free_rocking_e" + std::to_string(e).substr(0, 5), r.impacts, t, r.impacts, r.impacts);
  }
  const double slope = log_log_slope(xs, ys);
  std::printf("  log-log slope %.3f\n", slope);
  plot::Figure events_fig;
  events_fig.axes.title = "cost vs number of impacts (free rocking, e = 0.5 ... 0.995)";
  events_fig.axes.x_label = "impacts";
  events_fig.axes.y_label = "CPU time per simulation [s]";
  events_fig.axes.log_x = events_fig.axes.log_y = true;
  plot::Series series;
  char label[64];
  std::snprintf(label, sizeof label, "free rocking (slope %.2f)", slope);
  series.label = label;
  series.x = xs;
  series.y = ys;
  series.markers = true;
  events_fig.series.push_back(series);
  plot::write_svg(dir / "scaling_events.svg", events_fig);
  std::printf("wrote %s, scaling_length.svg, scaling_events.svg\n", csv.path().c_str());
}
