// Work-precision: error against closed forms or an rtol-1e-12 reference versus run time, for
// plinth::simulate (nonlinear adaptive and linearised closed-form rocking, rtol 1e-3 ... 1e-12)
// and a fixed-step RK4 baseline with sign-check events (dt/1, dt/10, dt/100).
// Usage: bench_work_precision [results_dir]   (writes work_precision.csv and one SVG per scene)
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>

#include "bench_common.hpp"
#include "plinth/objects/generators.hpp"
#include "plinth/objects/motion_readers.hpp"
#include "plinth/solver/simulate.hpp"
#include "rk4_baseline.hpp"
#include "plinth/report/svg_plot.hpp"

namespace plinth::bench {
namespace {

// What each run is judged by; the same fields from either simulator.
struct Outcome {
  double max_abs_theta = 0.0, residual_slide = 0.0, max_abs_slide = 0.0;
  double rest_time_s = NAN;           // end of the Zeno sequence (free rocking)
  std::vector<double> impact_times;   // rocking impacts
  std::vector<double> slide_times;    // slip / stick / reverse, in order
  bool overturned = false;
  long work = 0;  // RHS evaluations (solver) or steps (RK4)
  double rock_s = 0.0, slide_rock_s = 0.0, slide_s = 0.0;  // time in mode (solver only)
};

// The peaks both results name alike.
template <class Result>
Outcome peaks_of(const Result& r) {
  Outcome o;
  o.max_abs_theta = r.max_abs_theta;
  o.residual_slide = r.residual_slide;
  o.max_abs_slide = r.max_abs_slide;
  o.overturned = r.overturned;
  return o;
}

Outcome outcome_of(const SimulationResult& r) {
  Outcome o = peaks_of(r);
  o.work = r.tolerances.rhs_evaluations;
  o.rock_s = r.time_in_mode.rock, o.slide_rock_s = r.time_in_mode.slide_rock, o.slide_s = r.time_in_mode.slide;
  for (const Event& e : r.events) {
    if (e.kind == EventKind::Impact) o.impact_times.push_back(e.time_s);
    if (e.kind == EventKind::ZenoRest) o.rest_time_s = e.time_s;
    if (e.kind == EventKind::Slip || e.kind == EventKind::Stick || e.kind == EventKind::Reverse)
      o.slide_times.push_back(e.time_s);
  }
  return o;
}

Outcome outcome_of(const Rk4Result& r) {
  Outcome o = peaks_of(r);
  o.work = r.steps;
  for (const Rk4EventRecord& e : r.events) {
    if (e.kind == Rk4Event::Impact) o.impact_times.push_back(e.time_s);
    if (e.kind == Rk4Event::Rest && std::isnan(o.rest_time_s)) o.rest_time_s = e.time_s;
    if (e.kind == Rk4Event::Slip || e.kind == Rk4Event::Stick || e.kind == Rk4Event::Reverse)
      o.slide_times.push_back(e.time_s);
  }
  return o;
}

// The error measures, each against the scene's reference outcome.
enum class Metric { MaxTheta, ResidualSlide, ImpactTimes, SlideTimes, RestTime };
const char* name_of(Metric m) {
  switch (m) {
    case Metric::MaxTheta: return "max |theta| [rad]";
    case Metric::ResidualSlide: return "residual slide [m]";
    case Metric::ImpactTimes: return "impact times [s]";
    case Metric::SlideTimes: return "slip/stick times [s]";
    case Metric::RestTime: return "rest time [s]";
  }
  return "";
}
constexpr Metric kAllMetrics[] = {Metric::MaxTheta, Metric::ResidualSlide, Metric::ImpactTimes,
                                  Metric::SlideTimes, Metric::RestTime};

double error_of(Metric m, const Outcome& run, const Outcome& ref, std::size_t max_events) {
  auto head = [&](const std::vector<double>& v) {
    return std::vector<double>(v.begin(), v.begin() + std::min(v.size(), max_events));
  };
  switch (m) {
    case Metric::MaxTheta: return std::abs(run.max_abs_theta - ref.max_abs_theta);
    case Metric::ResidualSlide: return std::abs(run.residual_slide - ref.residual_slide);
    case Metric::ImpactTimes: return max_time_error(head(run.impact_times), head(ref.impact_times));
    case Metric::SlideTimes: return max_time_error(head(run.slide_times), head(ref.slide_times));
    case Metric::RestTime:  // never coming to rest is an unbounded error
      return std::isnan(run.rest_time_s) && !std::isnan(ref.rest_time_s) ? INFINITY
                                                                          : std::abs(run.rest_time_s - ref.rest_time_s);
  }
  return NAN;
}

// --- closed forms of free rocking (Housner 1963), as in tests/solver/test_free_rocking.cpp ---

// 32-point Gauss-Legendre nodes and weights on [0, 1] (Newton on P_32; the integrands below
// are analytic on the interval, so a few panels reach round-off).
struct Gauss {
  std::vector<double> x, w;
  Gauss() {
    const int n = 32;
    for (int i = 1; i <= n; ++i) {
      double z = std::cos(M_PI * (i - 0.25) / (n + 0.5)), dp = 0.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = z;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
          p0 = p1, p1 = p2;
        }
        dp = n * (z * p1 - p0) / (z * z - 1);
        const double dz = p1 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-16) break;
      }
      x.push_back(0.5 * (1 - z));
      w.push_back(1.0 / ((1 - z * z) * dp * dp));  // 2 / ((1 - z^2) P'^2), halved for [0, 1]
    }
  }
  template <class F>
  double integrate(F&& f, int panels) const {
    double sum = 0.0;
    for (int p = 0; p < panels; ++p)
      for (std::size_t i = 0; i < x.size(); ++i) sum += w[i] * f((p + x[i]) / panels) / panels;
    return sum;
  }
};

// Nonlinear free rocking: time from theta = 0 to the lobe amplitude theta_m,
// integral of dtheta / sqrt(2 p^2 (cos(alpha - theta_m) - cos(alpha - theta))) with
// theta = theta_m (1 - u^2), the cosine difference written as a product (no cancellation).
double quarter_time(const Gauss& gauss, double alpha, double p, double theta_m) {
  return gauss.integrate(
      [&](double u) {
        const double th = theta_m * (1 - u * u);
        const double diff = 2 * std::sin(alpha - 0.5 * (th + theta_m)) * std::sin(0.5 * theta_m * u * u);
        return 2 * theta_m * u / std::sqrt(2 * p * p * diff);
      },
      8);
}

// Lobe amplitude reached with angular velocity omega at theta = 0:
// sin(theta_m / 2) sin(alpha - theta_m / 2) = omega^2 / (4 p^2), by Newton.
double lobe_amplitude(double alpha, double p, double omega) {
  const double q = omega * omega / (4 * p * p);
  double th = 2 * q / std::sin(alpha);
  for (int it = 0; it < 60; ++it) {
    const double f = std::sin(0.5 * th) * std::sin(alpha - 0.5 * th) - q;
    const double step = f / (0.5 * std::sin(alpha - th));
    th -= step;
    if (std::abs(step) <= 1e-17 * th) break;
  }
  return th;
}

struct FreeRockingClosedForm {
  std::vector<double> impact_times;
  double rest_time_s = 0.0;
};

// Impact times and the accumulation time, nonlinear (quadrature) or linearised (acosh/atanh):
// each impact multiplies theta' by e, energy is conserved in between.
FreeRockingClosedForm free_rocking(double alpha, double p, double e, double theta0, bool linear,
                                   std::size_t n_times) {
  static const Gauss gauss;
  FreeRockingClosedForm out;
  double t = linear ? std::acosh(alpha / (alpha - theta0)) / p : quarter_time(gauss, alpha, p, theta0);
  double omega = linear ? p * std::sqrt(alpha * alpha - (alpha - theta0) * (alpha - theta0))
                        : 2 * p * std::sqrt(std::sin(alpha - 0.5 * theta0) * std::sin(0.5 * theta0));
  out.impact_times.push_back(t);
  for (int n = 0; n < 100000; ++n) {
    omega *= e;
    const double half = linear ? 2 / p * std::atanh(omega / (p * alpha))
                               : 2 * quarter_time(gauss, alpha, p, lobe_amplitude(alpha, p, omega));
    t += half;
    if (out.impact_times.size() < n_times) out.impact_times.push_back(t);
    if (half < 1e-18 * t) break;
  }
  out.rest_time_s = t;
  return out;
}

// --- one scene ------------------------------------------------------------------------------

struct Scene {
  std::string id, title, note;
  RigidBody body;
  Surface surface;
  GroundMotion motion;
  double initial_theta = 0.0;
  double after_motion_s = 10.0;
  std::size_t max_events = 1000000;  // compare this many leading events
  std::vector<Metric> metrics;       // those that apply here (the others are left NaN)
  std::vector<Metric> plotted;       // solid, then dashed
  Outcome reference;                 // nonlinear truth
  std::optional<Outcome> linear_reference;  // the linearised model's own closed form, if any
};

struct Row {
  std::string method, setting;
  double seconds = 0.0;
  Outcome outcome;
  std::map<Metric, double> error;
};

SimulationOptions solver_options(const Scene& s, double rtol, RockingModel model) {
  SimulationOptions o;
  // Only rtol: the defaults of atol and event_tol follow it (1e-2 rtol each), so the curve is
  // what a user gets who sets rtol alone.
  o.rtol = rtol;
  o.rocking = model;
  o.initial.theta = s.initial_theta;
  o.after_motion_s = s.after_motion_s;
  o.record_events = true;
  return o;
}

Outcome reference_run(const Scene& s) {
  SimulationOptions o = solver_options(s, 1e-12, RockingModel::Nonlinear);
  o.atol = 1e-14;
  o.event_tol_s = 1e-14;
  return outcome_of(simulate(s.body, s.surface, s.motion, o));
}

std::vector<Row> run_scene(const Scene& s) {
  std::vector<Row> rows;
  auto judge = [&](Row& row, const Outcome& ref) {
    for (const Metric m : kAllMetrics) row.error[m] = NAN;
    for (const Metric m : s.metrics) row.error[m] = error_of(m, row.outcome, ref, s.max_events);
  };
  for (const RockingModel model : {RockingModel::Nonlinear, RockingModel::Linearized}) {
    for (int k = 3; k <= 12; ++k) {
      const double rtol = std::pow(10.0, -k);
      const SimulationOptions o = solver_options(s, rtol, model);
      Row row;
      row.method = model == RockingModel::Nonlinear ? "nonlinear" : "linearized";
      char buf[16];
      std::snprintf(buf, sizeof buf, "1e-%d", k);
      row.setting = buf;
      row.outcome = outcome_of(simulate(s.body, s.surface, s.motion, o));
      row.seconds = seconds_per_call([&] { keep(simulate(s.body, s.surface, s.motion, o).max_abs_theta); });
      judge(row, s.reference);
      rows.push_back(row);
      if (model == RockingModel::Linearized && s.linear_reference) {
        Row own = row;  // the same runs judged against the linearised model's closed form
        own.method = "linearized_vs_linear_closed_form";
        judge(own, *s.linear_reference);
        rows.push_back(own);
      }
    }
  }
  for (const int sub : {1, 10, 100}) {
    Rk4Options o;
    o.substeps = sub;
    o.initial_theta = s.initial_theta;
    o.after_motion_s = s.after_motion_s;
    Row row;
    row.method = "rk4";
    row.setting = sub == 1 ? "dt" : "dt/" + std::to_string(sub);
    row.outcome = outcome_of(simulate_rk4(s.body, s.surface, s.motion, o));
    row.seconds = seconds_per_call([&] { keep(simulate_rk4(s.body, s.surface, s.motion, o).max_abs_theta); });
    judge(row, s.reference);
    rows.push_back(row);
  }
  return rows;
}

void plot_scene(const Scene& s, const std::vector<Row>& rows, const fs::path& dir) {
  plot::Figure fig;
  fig.width = 760;
  fig.height = 480;
  fig.legend = plot::LegendPosition::BottomRight;  // the fast-and-accurate corner stays empty
  fig.axes.title = s.title;
  fig.axes.x_label = "run time per simulation [s]";
  fig.axes.y_label = "error (solid: " + std::string(name_of(s.plotted[0])) +
                     (s.plotted.size() > 1 ? std::string(", dashed: ") + name_of(s.plotted[1]) : "") + ")";
  fig.axes.log_x = fig.axes.log_y = true;
  const std::vector<std::pair<std::string, std::string>> methods = {
      {s.linear_reference ? "linearized_vs_linear_closed_form" : "linearized", "#ff7f0e"},
      {"nonlinear", "#1f77b4"},
      {"rk4", "#d62728"}};
  for (std::size_t k = 0; k < s.plotted.size(); ++k) {
    for (const auto& [method, color] : methods) {
      plot::Series series;
      series.color = color;
      series.markers = true;
      series.dashed = k == 1;
      if (k == 0) {
        series.label = method == "rk4"                                ? "fixed-step RK4, dt, dt/10, dt/100"
                       : method == "nonlinear"                        ? "plinth nonlinear, rtol 1e-3..1e-12"
                       : method == "linearized_vs_linear_closed_form" ? "plinth linearized vs its closed form"
                                                                      : "plinth linearized (model error)";
      }
      for (const Row& r : rows) {
        if (r.method != method) continue;
        series.x.push_back(r.seconds);
        // Errors below 1e-16 (round-off, or exact agreement) are drawn at 1e-16.
        series.y.push_back(std::max(r.error.at(s.plotted[k]), 1e-16));
      }
      fig.series.push_back(series);
    }
  }
  plot::write_svg(dir / ("work_precision_" + s.id + ".svg"), fig);
}

void print_scene(const Scene& s, const std::vector<Row>& rows) {
  std::printf("\n== %s: %s\n", s.id.c_str(), s.title.c_str());
  if (!s.note.empty()) std::printf("   %s\n", s.note.c_str());
  std::printf("   reference: max|theta| %.6g rad, residual slide %.6g m, %zu impacts, %zu slide events, "
              "time sliding %.3g s, rocking %.3g s, slide-rocking %.3g s%s\n",
              s.reference.max_abs_theta, s.reference.residual_slide, s.reference.impact_times.size(),
              s.reference.slide_times.size(), s.reference.slide_s, s.reference.rock_s, s.reference.slide_rock_s,
              s.reference.overturned ? ", overturned" : "");
  std::printf("   %-34s %-7s %11s", "method", "setting", "time [s]");
  for (const Metric m : kAllMetrics) std::printf(" %21s", name_of(m));
  std::printf("\n");
  for (const Row& r : rows) {
    std::printf("   %-34s %-7s %11.3e", r.method.c_str(), r.setting.c_str(), r.seconds);
    for (const Metric m : kAllMetrics) std::printf(" %21.3e", r.error.at(m));
    std::printf("\n");
  }
}

// --- the scenes -----------------------------------------------------------------------------

// (i) Free rocking released from 0.6 alpha with e = 0.9 on a 200 Hz zero record: impact
// times (first 20) and the end of the Zeno sequence against the exact closed forms.
Scene free_rocking_scene() {
  Scene s;
  s.id = "free_rocking";
  s.title = "(i) free rocking with Zeno end: b = 0.1 m, h = 0.5 m, e = 0.9, theta0 = 0.6 alpha";
  s.body = make_body({0.2, 1.0, 1.0});
  s.surface = Surface{0.8, 0.8, 0.9};
  const double alpha = corner_alpha(s.body, Corner::Right), p = frequency_parameter(s.body, Corner::Right);
  s.initial_theta = 0.6 * alpha;
  s.max_events = 20;
  const auto exact = free_rocking(alpha, p, 0.9, s.initial_theta, false, s.max_events);
  const auto linear = free_rocking(alpha, p, 0.9, s.initial_theta, true, s.max_events);
  const double duration = std::ceil(exact.rest_time_s + 1.0);
  s.motion = make_uniform_motion("still, 200 Hz", 0.005, std::vector<double>(std::size_t(duration / 0.005) + 1, 0.0));
  s.after_motion_s = 0.0;
  s.reference.max_abs_theta = s.initial_theta;
  s.reference.impact_times = exact.impact_times;
  s.reference.rest_time_s = exact.rest_time_s;
  Outcome lin;
  lin.max_abs_theta = s.initial_theta;
  lin.impact_times = linear.impact_times;
  lin.rest_time_s = linear.rest_time_s;
  s.linear_reference = lin;
  s.metrics = s.plotted = {Metric::ImpactTimes, Metric::RestTime};
  char note[200];
  std::snprintf(note, sizeof note,
                "closed forms: nonlinear rest at %.9f s, linearised rest at %.9f s (model error %.3g s)",
                exact.rest_time_s, linear.rest_time_s, std::abs(exact.rest_time_s - linear.rest_time_s));
  s.note = note;
  return s;
}

// (ii) A one-sine pulse at 99 % of its overturning amplitude (found by bisection with the
// reference solver): max |theta| is very sensitive here.
Scene pulse_scene() {
  Scene s;
  s.id = "one_sine_pulse";
  s.body = make_body({0.2, 2.0, 1.0});
  s.surface = Surface{2.0, 2.0, std::nullopt};  // no sliding; Housner's e
  const double alpha = corner_alpha(s.body, Corner::Right), p = frequency_parameter(s.body, Corner::Right);
  const double f_hz = 4 * p / (2 * M_PI);
  auto motion = [&](double amplitude) {
    PulseSpec spec;
    spec.shape = PulseShape::OneSine;
    spec.amplitude_mps2 = amplitude;
    spec.frequency_hz = f_hz;
    spec.total_s = 1 / f_hz + 6.0;
    return make_pulse(spec);
  };
  s.after_motion_s = 4.0;
  auto overturns = [&](double amplitude) {
    Scene probe = s;
    probe.motion = motion(amplitude);
    return reference_run(probe).overturned;
  };
  double lo = kStandardGravity * alpha, hi = 20 * kStandardGravity * alpha;
  while (hi - lo > 1e-6 * hi) (overturns(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
  const double amplitude = 0.99 * lo;
  s.motion = motion(amplitude);
  char title[200];
  std::snprintf(title, sizeof title, "(ii) one-sine pulse, w_p = 4p, A = 0.99 x overturning (%.3f g): b = 0.1 m, h = 1 m",
                amplitude / kStandardGravity);
  s.title = title;
  s.note = "reference: nonlinear, rtol 1e-12; the linearised rows carry the model error";
  s.metrics = s.plotted = {Metric::MaxTheta, Metric::ImpactTimes};
  s.reference = reference_run(s);
  return s;
}

// (iii) Harmonic table motion that makes a squat block slip and stick twice a cycle.
Scene sliding_scene() {
  Scene s;
  s.id = "harmonic_sliding";
  s.title = "(iii) harmonic stick-slip: 2 Hz, 0.4 g, mu_s = 0.25, mu_k = 0.22, squat block";
  s.body = make_body({0.5, 0.5, 1.0});
  s.surface = Surface{0.25, 0.22, std::nullopt};
  HarmonicSpec h;
  h.frequency_hz = 2.0;
  h.acceleration_amplitude_mps2 = 0.4 * kStandardGravity;
  h.duration_s = 10.0;
  h.ramp_s = 1.0;
  s.motion = make_harmonic(h);
  s.metrics = s.plotted = {Metric::ResidualSlide, Metric::SlideTimes};
  s.note = "the solver's slide is closed form between samples and events: its error is tiny at every rtol";
  s.reference = reference_run(s);
  return s;
}

// (iv) Slide-rock under a real record, scaled until the block both slides and rocks.
std::optional<Scene> slide_rock_scene() {
  const auto dir = records_dir();
  const char* file = "at2/RSN753_LOMAP_CLS000.AT2";
  if (!dir || !fs::exists(*dir / file)) {
    std::printf("\n== slide_rock: skipped, record %s not found (set PLINTH_RECORDS_DIR)\n", file);
    return std::nullopt;
  }
  Scene s;
  s.id = "slide_rock_record";
  // tan alpha = 0.4 and mu_s just above it: it uplifts, and the pivot slips when the record
  // pulls hard (found by a scan over mu_s and the scale; about 0.24 s of slide-rock).
  s.body = make_body({0.4, 1.0, 1.0});
  s.surface = Surface{0.46, std::nullopt, std::nullopt};
  const GroundMotion base = read_record(*dir / file, {});
  const double scale = 1.5;
  s.motion = scaled(base, scale);
  s.title = "(iv) slide-rock, Loma Prieta Corralitos 000 x " + std::to_string(scale).substr(0, 4) +
            ": b = 0.2 m, h = 0.5 m, mu_s = 0.46";
  s.plotted = {Metric::MaxTheta, Metric::ResidualSlide};
  s.metrics = {Metric::MaxTheta, Metric::ResidualSlide, Metric::ImpactTimes, Metric::SlideTimes};
  s.note = "reference: nonlinear, rtol 1e-12; RK4 has no slide-rock mode (pivot sticks), as in most such codes";
  s.reference = reference_run(s);
  return s;
}

}  // namespace
}  // namespace plinth::bench

int main(int argc, char** argv) {
  using namespace plinth::bench;
  const fs::path dir = results_dir(argc, argv);
  std::vector<Scene> scenes = {free_rocking_scene(), pulse_scene(), sliding_scene()};
  if (auto s = slide_rock_scene()) scenes.push_back(*s);
  Csv csv(dir / "work_precision.csv",
          "scene,method,setting,seconds_per_run,work,err_max_abs_theta_rad,err_residual_slide_m,"
          "err_impact_times_s,err_slide_times_s,err_rest_time_s,max_abs_theta_rad,residual_slide_m,"
          "impacts,slide_events,overturned");
  for (const Scene& s : scenes) {
    const auto rows = run_scene(s);
    print_scene(s, rows);
    for (const Row& r : rows) {
      csv.row(s.id, r.method, r.setting, r.seconds, r.outcome.work, r.error.at(Metric::MaxTheta),
              r.error.at(Metric::ResidualSlide), r.error.at(Metric::ImpactTimes), r.error.at(Metric::SlideTimes),
              r.error.at(Metric::RestTime), r.outcome.max_abs_theta, r.outcome.residual_slide,
              r.outcome.impact_times.size(), r.outcome.slide_times.size(), r.outcome.overturned ? 1 : 0);
    }
    plot_scene(s, rows, dir);
  }
  std::printf("\nwrote %s and work_precision_*.svg\n", csv.path().c_str());
}
