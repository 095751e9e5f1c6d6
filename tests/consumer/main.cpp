// The README's library example as a program built against an installed plinth: a squat block
// (no uplift possible) slides under a rectangular acceleration pulse, and its final slide is
// checked against Newmark's rigid-plastic closed form; the README's example must rock, as
// Shenton's initiation regions say. Then the optimizer library
// (plinth::optimizer, Ipopt behind it) recovers the kinetic friction that produced a slide
// history, which proves that the installed package's private dependencies link too. Then the
// JSON layer (plinth::spec, nlohmann-json behind it) reads the README's spec object, and the
// report layer (plinth::report) writes the calibration's HTML page.
// Exit 0 = pass.
#include <cmath>
#include <cstdio>

#include "plinth/objects/body.hpp"
#include "plinth/objects/generators.hpp"
#include "plinth/objects/ground_motion.hpp"
#include "plinth/optimizer/calibrate.hpp"
#include "plinth/report/report_calibrate.hpp"
#include "plinth/solver/simulate.hpp"
#include "plinth/spec/spec.hpp"

int main() {
  // 1.0 m wide, 0.5 m tall: uplift needs a demand of g b/h = 2 g, far above the pulse.
  const plinth::RigidBody body = plinth::make_body({1.0, 0.5, 100.0});
  const double mu = 0.2, g = plinth::kStandardGravity;
  const plinth::Surface pad{mu, mu, std::nullopt};  // mu_s = mu_k: Newmark's rigid-plastic block

  // Base acceleration A for T seconds, then none (an edge of 1e-9 s, not one sample step).
  const double A = 0.5 * g, T = 0.5;
  plinth::GroundMotion pulse;
  pulse.name = "rectangular pulse";
  pulse.time_s = {0.0, T, T + 1e-9, T + 3.0};
  pulse.accel_h_mps2 = {A, A, 0.0, 0.0};

  const plinth::SimulationResult r = plinth::simulate(body, pad, pulse, plinth::SimulationOptions{});

  // Relative acceleration A - mu g while the pulse lasts, then -mu g until it sticks:
  // slide = (A - mu g) A T^2 / (2 mu g) (Newmark 1965).
  const double expected = (A - mu * g) * A * T * T / (2.0 * mu * g);
  const double slide = std::abs(r.residual_slide);
  std::printf("plinth consumer: residual slide %.9f m, Newmark %.9f m, max theta/alpha %g\n", slide, expected,
              r.max_theta_over_alpha);
  // Sliding is integrated in closed form; the stick time is an event located to event_tol_s,
  // so 1e-6 relative is generous and still fails for any physics or linking mix-up.
  if (!(std::abs(slide - expected) <= 1e-6 * expected) || r.max_theta_over_alpha != 0.0) {
    std::puts("plinth consumer: FAIL (Newmark slide)");
    return 1;
  }

  // The README's example: the seed's table motion (1.5 mm at 9.2 Hz, peak 0.51 g) under a
  // 20 x 60 cm block on mu_s 0.35 > b/h = 1/3: Shenton's regions say it must rock.
  const plinth::RigidBody figure = plinth::make_body({0.20, 0.60, 12.0});
  const plinth::Surface figure_pad{0.35, 0.31, std::nullopt};
  const plinth::GroundMotion table = plinth::make_harmonic(
      {.frequency_hz = 9.2, .displacement_amplitude_m = 0.0015, .duration_s = 10.0});
  const plinth::SimulationResult rocking = plinth::simulate(figure, figure_pad, table, plinth::SimulationOptions{});
  std::printf("plinth consumer: seed table motion, max theta/alpha %g, %d impacts\n", rocking.max_theta_over_alpha,
              rocking.impacts);
  if (!(rocking.max_theta_over_alpha > 0.0) || rocking.first_mode != plinth::Mode::Rock) {
    std::puts("plinth consumer: FAIL (the figure must rock)");
    return 1;
  }

  // Calibration round trip: the slide history of a pad with mu_k = 0.16 (mu_s = 0.2) is the
  // "measurement"; the fit starts at 0.12 and must find 0.16 again.
  const plinth::Surface truth{mu, 0.16, std::nullopt};
  plinth::SimulationOptions record;
  record.histories = {{plinth::Channel::X}};
  record.history_dt_s = 0.01;
  const plinth::SimulationResult measured = plinth::simulate(body, truth, pulse, record);
  plinth::CalibrationProblem problem;
  problem.body = body;
  problem.surface = plinth::Surface{mu, std::nullopt, std::nullopt};
  problem.motion = pulse;
  plinth::MeasuredChannel x;
  x.name = "x";
  x.channel = plinth::Channel::X;
  x.time_s = measured.history.columns[0];
  x.values = measured.history.columns[1];
  problem.measured = {x};
  problem.free = {{plinth::CalibrationParameter::MuK, 0.10, 0.20, 0.12}};
  const plinth::CalibrationResult fit = plinth::calibrate(problem);
  const double mu_k = fit.fitted_surface.mu_k.value_or(NAN);
  std::printf("plinth consumer: calibrated mu_k %.6f (truth 0.16), %s\n", mu_k, plinth::to_string(fit.termination));
  // Noise-free data from the same model: the fit's own tolerance (Ipopt tol 1e-7 on an O(1)
  // cost) puts mu_k within ~1e-6; 1e-4 leaves room and still fails for a wrong minimum.
  if (!(std::abs(mu_k - 0.16) <= 1e-4)) {
    std::puts("plinth consumer: FAIL (calibration)");
    return 1;
  }
  // The README's spec object through the installed JSON layer: the same block as `figure`.
  const plinth::RigidBody parsed = plinth::parse_body(
      plinth::parse_json_text(R"({"shape": "block", "width": 0.20, "height": 0.60, "mass": 12.0})", "consumer"));
  std::printf("plinth consumer: parsed block b %g m, h %g m\n", parsed.half_width_right_m, parsed.cg_height_m);
  if (!(parsed == figure)) {  // the same arithmetic on the same decimals: equal to the bit
    std::puts("plinth consumer: FAIL (plinth::spec)");
    return 1;
  }
  // The installed SVG/HTML layer (plinth::report): the calibration's report page, with its one
  // measured-vs-fitted plot per channel and the fit's estimate in it.
  const std::string page = plinth::report::calibration_report_html({problem, {}, {"m"}}, fit);
  const bool one_plot = page.find("<svg") != std::string::npos && page.find("<svg") == page.rfind("<svg");
  std::printf("plinth consumer: calibration report of %zu bytes\n", page.size());
  if (!page.starts_with("<!DOCTYPE html>") || !one_plot || page.find("<td class=\"l\">mu_k</td>") == std::string::npos) {
    std::puts("plinth consumer: FAIL (plinth::report)");
    return 1;
  }
  std::puts("plinth consumer: OK");
  return 0;
}
