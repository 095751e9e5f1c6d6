#include "report_recommend.hpp"

#include <cmath>
#include <sstream>

#include "svg_plot.hpp"

namespace plinth::cli {
namespace {

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string fmt(double x, int digits = 3) {
  if (x == INFINITY) return "above range";
  if (x == -INFINITY) return "below range";
  if (std::isnan(x)) return "&ndash;";
  std::ostringstream os;
  os.precision(digits);
  os << x;
  return os.str();
}

std::vector<plot::Band> window_bands(const Recommendation& r) {
  if (!r.feasible) return {};
  return {plot::Band{r.mu_lo, r.mu_hi, "#2ca02c", "feasible window", 0.15}};
}

std::string friction_plot(const RecommendSpec& spec, const Recommendation& r, bool theta) {
  const FrictionCurve& c = *r.curves;
  plot::Figure f;
  f.axes.title = theta ? "Peak rocking max |theta|/alpha against pad friction (nominal pad)"
                       : "Peak slide against pad friction (nominal pad)";
  f.axes.x_label = "static friction mu_s";
  f.axes.y_label = theta ? "max |theta| / alpha" : "max |slide| (m)";
  f.axes.log_x = true;
  f.axes.x_min = spec.problem.mu_s_min;
  f.axes.x_max = spec.problem.mu_s_max;
  f.axes.y_min = 0.0;
  f.width = 760;
  f.height = 420;
  f.bands = window_bands(r);
  const auto& ys = theta ? c.max_theta_over_alpha : c.max_slide_m;
  for (std::size_t i = 0; i < ys.size(); ++i) {
    plot::Series s;
    s.label = spec.problem.motions[i].name;
    s.x = c.mu_s;
    s.y = ys[i];
    s.markers = true;
    f.series.push_back(std::move(s));
  }
  if (!theta) {
    const double cl = std::min(spec.problem.clearance_left_m, spec.problem.clearance_right_m);
    const bool sides = spec.problem.clearance_left_m != spec.problem.clearance_right_m;
    f.series.push_back(plot::Series{sides ? "clearance (smaller side)" : "clearance", {c.mu_s.front(), c.mu_s.back()},
                                    {cl, cl}, "#000000", true, false, {}, true});
    // Slides of metres at low friction would flatten the interesting part: cap the axis.
    f.axes.y_max = 3 * cl;
  }
  return plot::render_svg(f);
}

// The governing motion at the recommended value (or, when infeasible, at the best friction).
std::string history_plots(const RecommendSpec& spec, const Recommendation& r, std::string& caption) {
  int motion = r.upper.motion >= 0 ? r.upper.motion : r.lower.motion;
  if (motion < 0) motion = 0;
  const double mu = r.feasible ? r.recommended_mu_s : (r.best_mu_s ? *r.best_mu_s : spec.problem.mu_s_min);
  const GroundMotion& m = spec.problem.motions[static_cast<std::size_t>(motion)];
  SimulationOptions so = spec.options.simulation;
  so.histories = {{Channel::Theta, -1}, {Channel::X, -1}, {Channel::GroundAcceleration, -1}};
  so.stop_at_first_uplift = false;
  so.stop_on_overturn = true;
  // About 2000 points are plenty for a screen.
  so.history_dt_s = std::max(m.end_time() - m.start_time() + so.after_motion_s, 1e-3) / 2000.0;
  const double ratio = 0.5 * (spec.problem.pad.mu_k_ratio_min + spec.problem.pad.mu_k_ratio_max);
  const Surface s{mu, ratio * mu, spec.problem.pad.restitution_max};
  // On the chosen base plate, when there is one: the object as it would stand.
  const RigidBody body = r.base_plate ? on_base_plate(spec.problem.body, r.base_plate->half_width_m) : spec.problem.body;
  const SimulationResult res = simulate(body, s, m, so);
  caption = "Motion " + m.name + " at mu_s = " + fmt(mu) + " (nominal pad, mu_k = " + fmt(ratio, 2) +
            " mu_s): max slide " + fmt(res.max_abs_slide) + " m, max |theta|/alpha " + fmt(res.max_theta_over_alpha) +
            ", termination " + to_string(res.termination) + ".";
  const History& h = res.history;
  auto column = [&](const std::string& name) -> std::vector<double> {
    for (std::size_t k = 0; k < h.names.size(); ++k) {
      if (h.names[k] == name) return h.columns[k];
    }
    return {};
  };
  const std::vector<double> t = column("t");
  std::vector<double> theta = column("theta");
  const double alpha = std::min(corner_alpha(body, Corner::Left), corner_alpha(body, Corner::Right));
  for (double& x : theta) x /= alpha;
  std::vector<double> ag = column("ground_acceleration");
  for (double& x : ag) x /= kStandardGravity;

  plot::Figure top;
  top.axes.title = "Response of " + m.name;
  top.axes.x_label = "time (s)";
  top.axes.y_label = "slide (m), theta/alpha";
  top.width = 760;
  top.height = 320;
  top.series.push_back(plot::Series{"slide x (m)", t, column("x"), "", true, false, {}, false});
  top.series.push_back(plot::Series{"theta / alpha", t, theta, "", true, false, {}, false});
  plot::Figure bottom;
  bottom.axes.title = "Ground acceleration of " + m.name;
  bottom.axes.x_label = "time (s)";
  bottom.axes.y_label = "a_g (g)";
  bottom.width = 760;
  bottom.height = 240;
  bottom.series.push_back(plot::Series{"ground", t, ag, "#7f7f7f", true, false, {}, false});
  return plot::render_svg(top) + "\n" + plot::render_svg(bottom);
}

}  // namespace

std::string recommend_report_html(const RecommendSpec& spec, const Recommendation& r) {
  const RecommendProblem& p = spec.problem;
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
    << "<title>plinth recommend</title>\n<style>\n"
    << "body{font-family:system-ui,sans-serif;max-width:900px;margin:2em auto;padding:0 1em;color:#222}\n"
    << "h1{font-size:1.5em}h2{font-size:1.15em;margin-top:2em}\n"
    << ".answer{font-size:1.2em;padding:.8em 1em;border-left:6px solid #2ca02c;background:#f3faf3}\n"
    << ".answer.no{border-color:#d62728;background:#fdf3f3}\n"
    << "table{border-collapse:collapse;margin:1em 0;font-size:.9em}td,th{border:1px solid #ccc;padding:.25em .6em;"
       "text-align:left}th{background:#f4f4f4}\n"
    << ".small{color:#555;font-size:.85em}\n"
    << ".warnings{padding:.5em 1em;border-left:6px solid #ff7f0e;background:#fff7ef}\n</style></head><body>\n";
  h << "<h1>Pad friction recommendation</h1>\n";
  if (!r.warnings.empty()) {
    h << "<div class=\"warnings\"><strong>Warnings</strong><ul>\n";
    for (const auto& w : r.warnings) h << "<li><code>" << esc(w.code) << "</code>: " << esc(w.message) << "</li>\n";
    h << "</ul></div>\n";
  }
  h << "<p class=\"answer" << (r.feasible ? "" : " no") << "\">" << esc(r.message) << "</p>\n";

  h << "<p class=\"small\">Object: half-widths " << fmt(p.body.half_width_left_m) << " / "
    << fmt(p.body.half_width_right_m) << " m, CG height " << fmt(p.body.cg_height_m) << " m, mass "
    << fmt(p.body.mass_kg) << " kg; clearance " << fmt(p.clearance_left_m) << " m left, " << fmt(p.clearance_right_m)
    << " m right; " << p.motions.size() << " motions, " << r.required_motions << " required to pass; pad scatter &plusmn;"
    << fmt(100 * p.pad.mu_s_scatter, 2) << " %, mu_k/mu_s " << fmt(p.pad.mu_k_ratio_min, 2) << "&ndash;"
    << fmt(p.pad.mu_k_ratio_max, 2) << "; rocking limit: "
    << (p.limits.max_theta_over_alpha ? "|theta|/alpha &le; " + fmt(*p.limits.max_theta_over_alpha) : std::string("no uplift"))
    << "; the window rests on the "
    << (r.criterion == "safeguard"
            ? "safeguard criterion (uplift when the demand ratio exceeds b_eff/(FS h) = " + fmt(r.safeguard_limit_ratio) +
                  ", FS = " + fmt(r.safeguard.safety_factor) + ")"
        : r.criterion == "rigid" ? std::string("rigid-body model alone")
                                 : std::string("enlarged slide-rock criterion (seed eq. 3.2)"))
    << "; the rigid model's best case (a perfectly flat, rigid contact) is "
    << (r.rigid_window.feasible ? fmt(r.rigid_window.mu_lo) + "&ndash;" + fmt(r.rigid_window.mu_hi) : std::string("empty"))
    << (r.feasible && !r.sensitivity.empty() ? (r.robust ? "; robust over every sensitivity row" : "; not robust over the sensitivity rows")
                                             : std::string())
    << ". " << r.simulations << " simulations, " << fmt(r.wall_time_s, 2) << " s; bounds to &plusmn;" << fmt(r.mu_tol)
    << " in mu_s.</p>\n";

  if (r.base_plate) {
    const PlateDesign& d = *r.base_plate;
    h << "<h2>Base plate</h2>\n<p>The object is mounted on a base plate of half-width " << fmt(d.half_width_m)
      << " m (total width " << fmt(2 * d.half_width_m) << " m), chosen in " << fmt(d.lower_m) << "&ndash;"
      << fmt(d.upper_m) << " m together with mu_s to maximise the margin minus the plate cost: margin "
      << fmt(d.margin) << " &minus; cost " << fmt(d.cost) << " (cost weight " << fmt(d.cost_weight)
      << " &times; normalised width " << fmt(d.normalised_width) << ") = " << fmt(d.objective)
      << ". The narrowest plate that gives any window has half-width " << fmt(d.narrowest_feasible_half_width_m)
      << " m; widths to &plusmn;" << fmt(d.tol_m) << " m, " << d.windows_evaluated << " window solves.</p>\n";
  }

  if (!r.feasible) {
    h << "<h2>Why no friction works, and what would</h2>\n<p>" << esc(r.reason) << ".</p>\n<ul>\n";
    for (const auto& rem : r.remedies) h << "<li>" << esc(rem) << "</li>\n";
    h << "</ul>\n";
  }

  h << "<h2>Response against friction</h2>\n";
  if (r.curves) {
    h << "<p class=\"small\">Each line is one motion, simulated with the nominal pad at each mu_s; the shaded band "
         "is the window (which also covers the pad scatter, so it is narrower than where the lines pass).</p>\n";
    h << "<figure>" << friction_plot(spec, r, true) << "</figure>\n";
    h << "<figure>" << friction_plot(spec, r, false) << "</figure>\n";
  } else {
    h << "<p>(No friction curves were computed: set options.curve_points.)</p>\n";
  }

  std::string caption;
  const std::string hist = history_plots(spec, r, caption);
  h << "<h2>Governing motion</h2>\n<p class=\"small\">" << esc(caption) << "</p>\n<figure>" << hist << "</figure>\n";

  h << "<h2>Pads from the catalogue inside the window</h2>\n";
  if (r.pads.empty()) {
    h << "<p>None of the " << p.catalogue.size() << " catalogue pads has its whole mu_s range inside the window.</p>\n";
  } else {
    h << "<table><tr><th>pad</th><th>mu_s range</th><th>source</th></tr>\n";
    for (const auto& pad : r.pads) {
      h << "<tr><td>" << esc(pad.name) << "</td><td>" << fmt(pad.mu_s_min) << "&ndash;" << fmt(pad.mu_s_max)
        << "</td><td>" << esc(pad.source) << "</td></tr>\n";
    }
    h << "</table>\n";
  }

  h << "<h2>Motions</h2>\n<table><tr><th>motion</th><th>PGA (g)</th><th>rocks above mu_s</th><th>limit</th>"
       "<th>slides too far below mu_s</th><th>mode at mu_s = " << fmt(r.reference_mu_s) << "</th><th>max slide (m)</th>"
       "<th>max |theta|/alpha</th><th>peak accel. (g)</th><th>demand ratio</th><th>above safeguard limit</th></tr>\n";
  for (const auto& m : r.per_motion) {
    h << "<tr><td>" << esc(m.name) << "</td><td>" << fmt(m.pga_mps2 / kStandardGravity) << "</td><td>"
      << fmt(m.rock_bound) << "</td><td>" << esc(m.rock_limit) << "</td><td>" << fmt(m.slide_bound) << "</td>";
    {
      h << "<td>" << esc(m.at_reference.mode_reached) << "</td><td>" << fmt(m.at_reference.max_slide_m)
        << "</td><td>" << fmt(m.at_reference.max_theta_over_alpha) << "</td><td>"
        << fmt(m.at_reference.peak_abs_acceleration_mps2 / kStandardGravity) << "</td>";
    }
    h << "<td>" << fmt(m.demand_ratio) << "</td><td>" << (m.above_safeguard_limit ? "yes" : "no") << "</td></tr>\n";
  }
  h << "</table>\n";

  if (!r.sensitivity.empty()) {
    h << "<h2>Sensitivity</h2>\n<table><tr><th>input</th><th>change</th><th>mu_lo</th><th>mu_hi</th>"
         "<th>contains the recommendation</th></tr>\n";
    for (const auto& s : r.sensitivity) {
      h << "<tr><td>" << esc(s.input) << "</td><td>" << (s.change > 0 ? "+" : "") << fmt(100 * s.change, 2)
        << " %</td><td>" << (s.feasible ? fmt(s.mu_lo) : "empty") << "</td><td>" << (s.feasible ? fmt(s.mu_hi) : "empty")
        << "</td><td>" << (s.contains_recommendation ? "yes" : "no") << "</td></tr>\n";
    }
    h << "</table>\n";
  }
  h << "<p class=\"small\">Generated by plinth recommend; method and criteria in docs/recommend.md.</p>\n";
  h << "</body></html>\n";
  return h.str();
}

}  // namespace plinth::cli
