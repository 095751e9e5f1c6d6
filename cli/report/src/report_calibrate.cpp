#include "plinth/report/report_calibrate.hpp"

#include <cmath>
#include <sstream>

#include "plinth/report/svg_plot.hpp"
#include "plinth/objects/number_text.hpp"

namespace plinth::report {

using cli::CalibrateSpec;

namespace {

std::string fmt(double x, int digits = 5) {
  if (!std::isfinite(x)) return "&ndash;";
  return number_text(x, Significant{digits});
}

}  // namespace

std::string calibration_report_html(const CalibrateSpec& spec, const CalibrationResult& r) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>plinth calibrate</title>\n"
       "<style>body{font-family:sans-serif;max-width:60em;margin:2em auto;color:#222}"
       "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:.3em .6em;text-align:right}"
       "th{background:#f4f4f4}td.l,th.l{text-align:left}.bad{color:#b00}</style></head><body>\n";
  h << "<h1>Calibration</h1>\n<p>" << plot::escape(r.message) << " (termination: " << to_string(r.termination)
    << "; " << r.simulations << " simulations at rtol " << fmt(spec.problem.simulation.rtol, 3)
    << ", finite-difference step " << fmt(r.fd_relative_step, 3) << " relative).</p>\n";
  h << "<table><tr><th class=\"l\">parameter</th><th>estimate</th><th>standard error</th><th>bounds</th><th>start</th>"
       "<th class=\"l\">note</th></tr>\n";
  for (const ParameterEstimate& e : r.parameters) {
    h << "<tr><td class=\"l\">" << to_string(e.parameter) << "</td>";
    if (e.estimate) {
      h << "<td>" << fmt(*e.estimate) << "</td><td>" << fmt(e.standard_error, 3) << "</td>";
    } else {
      h << "<td class=\"bad\">not identifiable</td><td>&ndash;</td>";
    }
    h << "<td>[" << fmt(e.lower) << ", " << fmt(e.upper) << "]</td><td>" << fmt(e.start) << "</td><td class=\"l\">"
      << plot::escape(e.note) << "</td></tr>\n";
  }
  h << "</table>\n<p>mu_s " << fmt(r.fitted_surface.mu_s) << ", mu_k " << fmt(kinetic_friction(r.fitted_surface));
  if (r.mu_k_over_mu_s) h << ", mu_k/mu_s " << fmt(*r.mu_k_over_mu_s, 4) << " (a " << fmt(100 * (1 - *r.mu_k_over_mu_s), 3) << " % reduction)";
  h << "; residual RMS " << fmt(r.residual_rms, 4) << ", normalised misfit " << fmt(r.normalised_misfit, 4) << ".</p>\n";
  if (r.parameters.size() > 1) {
    h << "<h2>Correlation</h2><table><tr><th></th>";
    for (const auto& e : r.parameters) h << "<th>" << to_string(e.parameter) << "</th>";
    h << "</tr>\n";
    for (std::size_t a = 0; a < r.parameters.size(); ++a) {
      h << "<tr><th>" << to_string(r.parameters[a].parameter) << "</th>";
      for (double v : r.correlation[a]) h << "<td>" << fmt(v, 3) << "</td>";
      h << "</tr>\n";
    }
    h << "</table>\n";
  }
  h << "<h2>Measured and fitted histories</h2>\n";
  for (std::size_t c = 0; c < r.channels.size(); ++c) {
    const ChannelFit& f = r.channels[c];
    plot::Figure fig;
    fig.width = 900;
    fig.height = 320;
    fig.axes.title = f.name + " (RMS residual " + fmt(f.rms_residual, 3) + ")";
    fig.axes.x_label = "t (s)";
    fig.axes.y_label = f.name + " (" + (c < spec.units.size() ? spec.units[c] : "") + ")";
    plot::Series measured, fitted;  // red on grey, as in the seed's Figs. 7-11
    measured.label = "measured";
    measured.x = f.time_s;
    measured.y = f.measured;
    measured.color = "#888888";
    fitted.label = "fitted";
    fitted.x = f.time_s;
    fitted.y = f.simulated;
    fitted.color = "#d62728";
    fig.series = {measured, fitted};
    h << plot::render_svg(fig) << "\n";
  }
  h << "</body></html>\n";
  return h.str();
}

}  // namespace plinth::report
