#include "plinth/report/sweep_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "plinth/spec/result_json.hpp"
#include "plinth/spec/sweep_units.hpp"
#include "plinth/objects/number_text.hpp"

namespace plinth::report {

using cli::SweepSpec;
using cli::SweepTable;
using cli::FragilitySpec;
using cli::SweepPlot;
using cli::output_column;
using cli::split_csv_line;

namespace {

struct Columns {
  std::vector<std::string> names;
  std::size_t axes = 0;
  // An output by its key or by its column's name (the CSV's carries the unit: max_abs_slide_m).
  std::size_t find(const std::string& name) const {
    auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) it = std::find(names.begin(), names.end(), output_column(name));
    return it == names.end() ? std::string::npos : static_cast<std::size_t>(it - names.begin());
  }
};

Columns columns_of(const SweepTable& table) {
  Columns c;
  c.names = split_csv_line(table.header);
  c.axes = static_cast<std::size_t>(std::find(c.names.begin(), c.names.end(), "motion_index") - c.names.begin()) - 1;
  return c;
}

double number(const std::string& s) {
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  return (!s.empty() && end == s.c_str() + s.size()) ? x : NAN;
}

std::string fmt(double x) { return number_text(x, Significant{4}); }

// Axis labels in the terms of the closed forms for the dimensionless axes and common outputs.
std::string label_of(const std::string& key) {
  if (key.ends_with("frequency_ratio")) return "omega_p / p (pulse frequency / frequency parameter of the block)";
  if (key.ends_with("amplitude_ratio")) return "A_p / (g tan alpha)";
  if (key == "max_theta_over_alpha") return "max |theta| / alpha (-)";
  if (key.ends_with(".frequency")) return key + " (Hz)";
  if (key.ends_with("mu_s") || key.ends_with("mu_k")) return key + " (-)";  // "_s" of mu_s is no second
  // The unit is in the column's name (max_slide_m, pga_g): say it on the axis too.
  for (const auto& [suffix, unit] : {std::pair{"_mps2", "m/s^2"}, {"_mps", "m/s"}, {"_m", "m"}, {"_g", "g"}, {"_s", "s"}, {"_kg", "kg"},
                                      {"_rad", "rad"}, {"_j", "J"}}) {
    if (key.ends_with(suffix)) return key + " (" + unit + ")";
  }
  return key;
}

std::string short_label_of(const std::string& key) {
  if (key.ends_with("frequency_ratio")) return "omega_p/p";
  if (key.ends_with("amplitude_ratio")) return "A_p/(g tan alpha)";
  return key;
}

}  // namespace

Mode shenton_mode(double gamma, double mu, double A) {
  if (stays_at_rest(gamma, mu, A)) return Mode::Rest;
  if (mu < gamma) return Mode::Slide;
  return A <= shenton_slide_rock_boundary(gamma, mu) ? Mode::Rock : Mode::SlideRock;
}

std::string mode_color(const std::string& mode) {
  if (mode == "rest") return "#7f7f7f";
  if (mode == "slide") return "#1f77b4";
  if (mode == "rock") return "#ff7f0e";
  if (mode == "slide_rock") return "#d62728";
  if (mode == "flight") return "#9467bd";
  return "#000000";
}

std::vector<std::pair<double, plot::Figure>> shenton_figures(const SweepSpec& sweep, const SweepTable& table) {
  const Columns c = columns_of(table);
  const std::size_t mu_col = c.find("surface.mu_s"), a_col = c.find("motion.pga_g"), mode_col = c.find("first_mode");
  struct Dot {
    double mu, a;
    std::string mode;
  };
  std::map<std::string, std::pair<double, std::vector<Dot>>> by_gamma;  // key: gamma to 6 digits
  for (const std::string& line : table.rows) {
    if (line.empty()) continue;
    const auto f = split_csv_line(line);
    const std::size_t p = std::stoull(f[0]);
    const RigidBody& body = sweep.point_specs[p].body;
    const double gamma = body.half_width_right_m / body.cg_height_m;
    auto& entry = by_gamma[number_text(gamma, Significant{6})];
    entry.first = gamma;
    entry.second.push_back({number(f[mu_col]), number(f[a_col]), f[mode_col]});
  }
  std::vector<std::pair<double, plot::Figure>> out;
  for (auto& [key, entry] : by_gamma) {
    const double gamma = entry.first;
    plot::Figure fig;
    fig.axes.title = "Shenton plane, b/h = " + fmt(gamma) + ": first mode left rest into";
    fig.axes.x_label = "mu_s";
    fig.axes.y_label = "PGA / g";
    double mu_min = INFINITY, mu_max = -INFINITY, a_max = 0;
    std::map<std::string, plot::Series> by_mode;
    for (const Dot& d : entry.second) {
      if (!std::isfinite(d.mu) || !std::isfinite(d.a)) continue;
      mu_min = std::min(mu_min, d.mu);
      mu_max = std::max(mu_max, d.mu);
      a_max = std::max(a_max, d.a);
      plot::Series& s = by_mode[d.mode];
      s.label = d.mode;
      s.color = mode_color(d.mode);
      s.line = false;
      s.markers = true;
      s.x.push_back(d.mu);
      s.y.push_back(d.a);
    }
    for (const char* m : {"rest", "slide", "rock", "slide_rock", "flight"}) {
      if (by_mode.count(m)) fig.series.push_back(by_mode[m]);
    }
    if (!std::isfinite(mu_min)) continue;
    fig.axes.x_min = mu_min;
    fig.axes.x_max = mu_max;
    fig.axes.y_min = 0.0;
    fig.axes.y_max = a_max;
    // Shenton's boundaries: A = mu (rest/slide, mu < gamma), A = gamma (rest/rock, mu >= gamma),
    // mu = gamma (slide vs rock above A = gamma), A = A_sr(mu) (rock/slide-rock).
    auto boundary = [](std::string label, std::string color) {
      plot::Series s;
      s.label = std::move(label);
      s.color = std::move(color);
      return s;
    };
    plot::Series rest_slide = boundary("Shenton (1996)", "#000000"), rest_rock = boundary("", "#000000");
    plot::Series slide_rock_line = boundary("", "#000000"), sr = boundary("", "#000000");
    plot::Series enlarged = boundary("seed eq. 3.2", "#d62728");
    enlarged.dashed = true;
    const int n = 200;
    for (int i = 0; i <= n; ++i) {
      const double mu = mu_min + (mu_max - mu_min) * i / n;
      if (mu <= gamma) {
        rest_slide.x.push_back(mu);
        rest_slide.y.push_back(mu);
      } else {
        rest_rock.x.push_back(mu);
        rest_rock.y.push_back(gamma);
        const double b = shenton_slide_rock_boundary(gamma, mu);
        sr.x.push_back(mu);
        sr.y.push_back(b <= a_max ? b : NAN);
      }
      const double e = seed_enlarged_slide_rock_edge(gamma, mu);
      enlarged.x.push_back(mu);
      enlarged.y.push_back(e <= a_max ? e : NAN);
    }
    if (gamma >= mu_min && gamma <= mu_max) {
      slide_rock_line.x = {gamma, gamma};
      slide_rock_line.y = {gamma, a_max};
    }
    for (auto* s : {&rest_slide, &rest_rock, &slide_rock_line, &sr, &enlarged}) {
      if (!s->x.empty()) fig.series.push_back(*s);
    }
    out.emplace_back(gamma, std::move(fig));
  }
  return out;
}

std::vector<std::pair<std::string, plot::Figure>> sweep_figures(const SweepSpec& sweep, const SweepTable& table) {
  const Columns c = columns_of(table);
  std::vector<std::pair<std::string, plot::Figure>> out;
  for (const SweepPlot& p : sweep.plots) {
    const std::size_t xc = c.find(p.x), yc = c.find(p.y);
    const std::size_t sc = p.series.empty() ? std::string::npos : c.find(p.series);
    const std::size_t mc = c.axes + 2;
    std::map<std::string, std::vector<std::pair<double, double>>> lines;
    std::vector<std::string> order;
    for (const std::string& line : table.rows) {
      if (line.empty()) continue;
      const auto f = split_csv_line(line);
      std::string label = sweep.rows > sweep.points ? f[mc] : std::string();
      if (sc != std::string::npos) label = short_label_of(p.series) + " = " + f[sc] + (label.empty() ? "" : ", " + label);
      if (!lines.count(label)) order.push_back(label);
      lines[label].emplace_back(number(f[xc]), number(f[yc]));
    }
    plot::Figure fig;
    fig.axes.title = short_label_of(p.y) + " vs " + short_label_of(p.x);
    fig.axes.x_label = label_of(c.names[xc]);  // the column's name, with its unit
    fig.axes.y_label = label_of(c.names[yc]);
    fig.axes.log_x = p.log_x;
    fig.axes.log_y = p.log_y;
    // Overturning (theta/alpha of 10 or more) would squash everything below 1 into the bottom of
    // the plot: cap the axis and draw what lies above as triangles at the cap.
    const bool capped_axis = p.y == "max_theta_over_alpha" && !p.log_y;
    constexpr double kCap = 1.5;
    plot::Series capped;
    capped.label = "overturned or above 1.5 (drawn at the cap)";
    capped.color = "#d62728";
    capped.line = false;
    capped.markers = true;
    capped.marker_shape = plot::MarkerShape::TriangleUp;
    for (const std::string& label : order) {
      auto pts = lines[label];
      std::stable_sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      plot::Series s;
      s.label = label;
      s.markers = pts.size() < 60;
      for (const auto& [x, y] : pts) {
        s.x.push_back(x);
        const bool above = capped_axis && !(y <= kCap);
        s.y.push_back(above ? NAN : y);
        if (above) capped.x.push_back(x), capped.y.push_back(kCap);
      }
      fig.series.push_back(std::move(s));
    }
    if (capped_axis) {
      fig.axes.y_min = 0.0;
      fig.axes.y_max = kCap;
      if (!capped.x.empty()) fig.series.push_back(std::move(capped));
    }
    out.emplace_back(p.name, std::move(fig));
  }
  return out;
}

std::vector<std::filesystem::path> write_sweep_plots(const SweepSpec& sweep, const SweepTable& table,
                                                     const std::filesystem::path& dir, const std::string& footer) {
  std::vector<std::filesystem::path> written;
  if (!sweep.shenton_map && sweep.plots.empty()) return written;
  std::filesystem::create_directories(dir);
  if (sweep.shenton_map) {
    for (auto& [gamma, fig] : shenton_figures(sweep, table)) {
      fig.footer = footer;
      const std::string name = "shenton_gamma_" + number_text(gamma, Significant{4}) + ".svg";
      plot::write_svg(dir / name, fig);
      written.push_back(dir / name);
    }
  }
  for (auto& [name, fig] : sweep_figures(sweep, table)) {
    fig.footer = footer;
    plot::write_svg(dir / (name + ".svg"), fig);
    written.push_back(dir / (name + ".svg"));
  }
  return written;
}

plot::Figure fragility_figure(const FragilitySpec& spec, const FragilityResult& r) {
  plot::Figure fig;
  fig.axes.title = "Fragility: P(exceed) vs " + intensity_name(spec.options.measure);
  fig.axes.x_label = intensity_name(spec.options.measure) + " (" + spec.units + ")";
  fig.axes.y_label = "probability of exceedance";
  fig.axes.y_min = 0.0;
  fig.axes.y_max = 1.0;
  const double factor = spec.options.levels.front() / spec.levels.front();
  const double n = static_cast<double>(spec.sim.motions.size());
  const std::vector<std::string> palette{"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b"};
  double lo = spec.levels.front(), hi = spec.levels.front();
  for (double l : spec.levels) {
    lo = std::min(lo, l);
    hi = std::max(hi, l);
  }
  for (std::size_t s = 0; s < spec.options.limit_states.size(); ++s) {
    const std::string color = palette[s % palette.size()];
    plot::Series obs;
    // The observed fraction at each level is k of n records: n says how much a point weighs.
    obs.label = spec.options.limit_states[s].name + " (observed, " + std::to_string(spec.sim.motions.size()) +
                " records per level)";
    obs.color = color;
    obs.line = false;
    obs.markers = true;
    for (std::size_t l = 0; l < spec.levels.size(); ++l) {
      obs.x.push_back(spec.levels[l]);
      obs.y.push_back(r.exceed_count[s][l] / n);
    }
    fig.series.push_back(obs);
    const FragilityFit& fit = r.fits[s];
    const std::string& name = spec.options.limit_states[s].name;
    char label[160];
    if (fit.status == FitStatus::Converged) {
      plot::Series curve;
      std::snprintf(label, sizeof label, "%s: median %.3g %s, beta %.2f", name.c_str(), fit.median / factor,
                    spec.units.c_str(), fit.beta);
      curve.label = label;
      curve.color = color;
      for (int i = 0; i <= 200; ++i) {
        const double x = lo + (hi - lo) * i / 200.0;
        curve.x.push_back(x);
        curve.y.push_back(lognormal_fragility(x, fit.median / factor, fit.beta));
      }
      fig.series.push_back(curve);
      // Where a bootstrap gave the median's interval, shade it.
      if (fit.interval_method == "bootstrap" && std::isfinite(fit.median_lo) && std::isfinite(fit.median_hi)) {
        std::snprintf(label, sizeof label, "%s: median, %.0f %% bootstrap interval", name.c_str(),
                      100 * spec.options.fit.confidence);
        fig.bands.push_back(plot::Band{fit.median_lo / factor, fit.median_hi / factor, color, label, 0.12});
      }
    } else if (fit.status == FitStatus::Separated) {
      // No level has both outcomes: the data fix no beta, so this is a step at the separating
      // level, not a fit (a lognormal with beta 0 would look like a measured curve).
      plot::Series step;
      std::snprintf(label, sizeof label, "%s: separated at %.3g %s (a step, not a fit)", name.c_str(),
                    fit.median / factor, spec.units.c_str());
      step.label = label;
      step.color = color;
      step.dashed = true;
      step.x = {lo, fit.median / factor, fit.median / factor, hi};
      step.y = {0.0, 0.0, 1.0, 1.0};
      fig.series.push_back(step);
    }
  }
  return fig;
}

}  // namespace plinth::report
