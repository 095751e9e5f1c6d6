#include "plinth/report/report_recommend.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "plinth/report/provenance_line.hpp"
#include "plinth/report/recommend_text.hpp"
#include "plinth/report/svg_plot.hpp"
#include "plinth/objects/number_text.hpp"

namespace plinth::report {

using cli::ConservationRecordText;
using cli::InputFileRecord;
using cli::RecommendSpec;
using cli::RecommendationText;
using cli::RunRecord;

namespace {

const auto& esc = plot::escape;

std::string fmt(double x, int digits = 3) {
  if (x == INFINITY) return "above range";
  if (x == -INFINITY) return "below range";
  if (std::isnan(x)) return "&ndash;";
  return number_text(x, Significant{digits});
}

// Fixed decimals, for friction values and angles a curator copies into an order.
std::string fixed(double x, int decimals) {
  if (!std::isfinite(x)) return fmt(x);
  return number_text(x, Decimals{decimals});
}

std::string percent(double fraction) { return fixed(100 * fraction, 0) + " %"; }

std::string motion_name(const RecommendSpec& spec, int i) {
  return i >= 0 ? spec.problem.motions[static_cast<std::size_t>(i)].name : std::string();
}

// A limit in the words of someone who has never heard of theta/alpha.
std::string plain_limit(Limit closing) {
  const std::string limit = to_string(closing);
  if (limit == "uplift") return "would make it start to tip (rock)";
  if (limit == "theta_over_alpha") return "would make it tip further than the limit allows";
  if (limit == "acceleration") return "would shake it (and its contents) harder than the acceleration limit";
  if (limit == "safeguard" || limit == "enlarged_slide_rock")
    return "pushes it harder than its footprint safely resists, whatever the pad";
  if (limit == "numerical_failure") return "could not be simulated reliably (counted as a failure)";
  return limit;
}

std::string cm(double m) { return fmt(100 * m, 3) + " cm"; }

std::vector<plot::Band> window_bands(const Recommendation& r) {
  if (!r.feasible()) return {};
  return {plot::Band{r.mu_lo, r.mu_hi, "#2ca02c", "feasible window", 0.15}};
}

// Values above the axis cap (overturned, or slides of metres) are drawn at the cap as a
// triangle, so that they neither vanish nor squash everything below.
constexpr double kThetaCap = 1.2;

std::string friction_plot(const RecommendSpec& spec, const Recommendation& r, bool theta) {
  const FrictionCurve& c = *r.curves;
  plot::Figure f;
  f.axes.title = theta ? "How far it tips, against pad friction (nominal pad)"
                       : "How far it slides, against pad friction (nominal pad)";
  f.axes.x_label = "pad static friction mu_s (-)";
  f.axes.y_label = theta ? "peak tilt / tipping angle, max |theta|/alpha (-)" : "peak slide, max |x| (m)";
  f.axes.log_x = true;
  f.axes.x_min = spec.problem.mu_s_min;
  f.axes.x_max = spec.problem.mu_s_max;
  f.axes.y_min = 0.0;
  f.width = 760;
  f.height = 420;
  f.bands = window_bands(r);
  const double cl = std::min(spec.problem.clearance_left_m, spec.problem.clearance_right_m);
  // Slides of metres at low friction would flatten the interesting part: cap the axis.
  const double cap = theta ? kThetaCap : 3 * cl;
  f.axes.y_max = cap;
  const auto& ys = theta ? c.max_theta_over_alpha : c.max_slide_m;
  plot::Series capped;
  capped.label = theta ? "overturned or above " + fmt(cap) + " (drawn at the cap)" : "above " + fmt(cap) + " m (drawn at the cap)";
  capped.color = "#d62728";
  capped.line = false;
  capped.markers = true;
  capped.marker_shape = plot::MarkerShape::TriangleUp;
  for (std::size_t i = 0; i < ys.size(); ++i) {
    plot::Series s;
    s.label = spec.problem.motions[i].name;
    s.x = c.mu_s;
    s.markers = true;
    for (std::size_t k = 0; k < ys[i].size(); ++k) {
      const bool above = !(ys[i][k] <= cap);
      s.y.push_back(above ? NAN : ys[i][k]);
      if (above && k < c.mu_s.size()) {
        capped.x.push_back(c.mu_s[k]);
        capped.y.push_back(cap);
      }
    }
    f.series.push_back(std::move(s));
  }
  if (!capped.x.empty()) f.series.push_back(std::move(capped));
  if (!theta) {
    const bool sides = spec.problem.clearance_left_m != spec.problem.clearance_right_m;
    f.series.push_back(plot::Series{sides ? "clearance (smaller side)" : "clearance", {c.mu_s.front(), c.mu_s.back()},
                                    {cl, cl}, "#000000", true, false, {}, true});
  } else {
    f.series.push_back(plot::Series{"tips over (|theta| = alpha)", {c.mu_s.front(), c.mu_s.back()}, {1.0, 1.0},
                                    "#000000", true, false, {}, true});
  }
  return plot::render_svg(f);
}

struct GoverningCase {
  int motion = -1;
  std::string why;        // plain words: what this motion decides
  double mu_s = NAN;      // the pad's true friction simulated
  double mu_k_ratio = 0;  // mu_k / mu_s
};

// The governing motions at the friction where they set the window's edges (the pad at the worst
// end of its scatter, as the window was computed), so that the plot shows them doing it: the top
// edge's motion just starting to tip, the bottom edge's just sliding the clearance. Infeasible:
// the motion that closes it, at the reference friction.
std::vector<GoverningCase> governing_cases(const RecommendSpec& spec, const Recommendation& r) {
  const PadUncertainty& pad = spec.problem.pad;
  std::vector<GoverningCase> out;
  const bool by_demand = closed_by_geometry(r.upper.limit);
  if (r.feasible()) {
    if (r.upper.motion >= 0 && !by_demand) {
      const double mu = (r.upper.confirmed ? r.upper.outside_mu_s : r.upper.mu_s) * (1 + pad.mu_s_scatter);
      out.push_back({r.upper.motion, "sets the top of the window: it " + plain_limit(r.upper.limit) +
                                         " on a pad at the high end of its scatter",
                     mu, pad.mu_k_ratio_max});
    }
    if (r.lower.motion >= 0) {
      const double mu = (r.lower.confirmed ? r.lower.outside_mu_s : r.lower.mu_s) * (1 - pad.mu_s_scatter);
      out.push_back({r.lower.motion, "sets the bottom of the window: it slides past the clearance on a pad at the "
                                     "low end of its scatter",
                     mu, pad.mu_k_ratio_min});
    }
  } else {
    const int m = r.upper.motion >= 0 ? r.upper.motion : r.lower.motion;
    const double mu = std::isfinite(r.reference_mu_s) ? r.reference_mu_s : spec.problem.mu_s_min;
    out.push_back({std::max(m, 0), by_demand ? "closes the window by its demand ratio: it " + plain_limit(r.upper.limit)
                                             : "closes the window",
                   mu, 0.5 * (pad.mu_k_ratio_min + pad.mu_k_ratio_max)});
  }
  if (out.empty() && !spec.problem.motions.empty()) {
    out.push_back({0, "the first motion (no motion sets a bound inside the search range)", r.reference_mu_s,
                   0.5 * (pad.mu_k_ratio_min + pad.mu_k_ratio_max)});
  }
  return out;
}

// Three panels (units differ): slide (m) with the clearance, tilt theta/alpha, and the ground
// acceleration (g).
std::string history_plots(const RecommendSpec& spec, const Recommendation& r, const GoverningCase& g,
                          const std::string& footer, std::string& caption) {
  const GroundMotion& m = spec.problem.motions[static_cast<std::size_t>(g.motion)];
  SimulationOptions so = spec.options.simulation;
  so.histories = {{Channel::Theta, -1}, {Channel::X, -1}, {Channel::GroundAcceleration, -1}};
  so.stop_at_first_uplift = false;
  so.stop_on_overturn = true;
  // About 2000 points are plenty for a screen.
  so.history_dt_s = std::max(m.end_time() - m.start_time() + so.after_motion_s, 1e-3) / 2000.0;
  const double mu = std::isfinite(g.mu_s) ? g.mu_s : spec.problem.mu_s_min;
  const Surface s{mu, g.mu_k_ratio * mu, spec.problem.pad.restitution_max};
  // On the chosen base plate, when there is one: the object as it would stand.
  const RigidBody body = r.base_plate ? on_base_plate(spec.problem.body, r.base_plate->half_width_m) : spec.problem.body;
  const SimulationResult res = simulate(body, s, m, so);
  caption = "Motion " + m.name + " " + g.why + ". Simulated at mu_s = " + fmt(mu) + ", mu_k = " + fmt(g.mu_k_ratio, 2) +
            " mu_s: max slide " + fmt(res.max_abs_slide) + " m, max |theta|/alpha " + fmt(res.max_theta_over_alpha) +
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
  for (double& x : ag) x /= so.gravity_mps2;
  const double t0 = t.empty() ? 0.0 : t.front(), t1 = t.empty() ? 1.0 : t.back();

  auto panel = [&](const std::string& title, const std::string& y_label, int height) {
    plot::Figure f;
    f.axes.title = title;
    f.axes.x_label = "time t (s)";
    f.axes.y_label = y_label;
    f.axes.x_min = t0;
    f.axes.x_max = t1;
    f.width = 760;
    f.height = height;
    return f;
  };
  plot::Figure slide = panel("Slide of " + m.name + " at mu_s = " + fmt(mu), "slide x (m)", 260);
  slide.series.push_back(plot::Series{"slide x", t, column("x"), "#1f77b4", true, false, {}, false});
  slide.series.push_back(plot::Series{"clearance", {t0, t1}, {spec.problem.clearance_right_m, spec.problem.clearance_right_m},
                                      "#000000", true, false, {}, true});
  slide.series.push_back(plot::Series{"", {t0, t1}, {-spec.problem.clearance_left_m, -spec.problem.clearance_left_m},
                                      "#000000", true, false, {}, true});
  double peak = 0.0;
  for (double x : theta) peak = std::max(peak, std::isfinite(x) ? std::abs(x) : 0.0);
  // The tipping angle stays in view (a flat line at 0 then means: it does not tip); a motion at
  // the onset of uplift lifts by far less, so its scale is magnified and the title says so.
  const bool magnified = peak > 0 && peak < 0.05;
  plot::Figure tilt = panel("Tilt of " + m.name + " at mu_s = " + fmt(mu) + (magnified ? " (scale magnified)" : ""),
                            "tilt theta/alpha (-)", 240);
  tilt.series.push_back(plot::Series{"theta / alpha", t, theta, "#ff7f0e", true, false, {}, false});
  tilt.axes.y_min = magnified ? -1.1 * peak : -1.05;
  tilt.axes.y_max = magnified ? 1.1 * peak : 1.05;
  plot::Figure ground = panel("Ground acceleration of " + m.name, "a_g (g)", 220);
  ground.series.push_back(plot::Series{"ground", t, ag, "#7f7f7f", true, false, {}, false});
  ground.footer = footer;
  return plot::render_svg(slide) + "\n" + plot::render_svg(tilt) + "\n" + plot::render_svg(ground);
}

// The window the curator buys against: the object's own, or the plate's.
struct BuyWindow {
  bool exists = false;
  double lo = NAN, hi = NAN, aim = NAN;
  bool on_plate = false;
};

BuyWindow buy_window(const Recommendation& r) {
  if (r.feasible()) return {true, r.mu_lo, r.mu_hi, r.recommended_mu_s, r.base_plate.has_value()};
  if (r.safeguard_plate && r.safeguard_plate->window.feasible) {
    const SafeguardPlate& p = *r.safeguard_plate;
    return {true, p.window.mu_lo, p.window.mu_hi, p.recommended_mu_s, true};
  }
  return {};
}

std::string pad_names(const Recommendation& r, std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < std::min(n, r.pads_ranked.size()); ++i) {
    const RankedPad& p = r.pads_ranked[i];
    s += (i ? (i + 1 == std::min(n, r.pads_ranked.size()) ? " or " : ", ") : "") + esc(p.pad.name) + " (" +
         fixed(p.pad.mu_s_min, 2) + "&ndash;" + fixed(p.pad.mu_s_max, 2) + ")";
  }
  return s;
}

std::string acceptance_sentence(const AcceptanceTest& t, bool top_is_search_bound) {
  return "Check the pad before use: put the object, or a sample of its base material, on the pad and tilt it slowly; "
         "it must start to slide at a tilt between <strong>" + fixed(t.angle_lo_deg, 1) + "&deg; and " +
         fixed(t.angle_hi_deg, 1) + "&deg;</strong>" +
         (top_is_search_bound ? " (the upper angle is only the end of the range searched)" : "") + ".";
}

}  // namespace

std::string what_to_do_html(const RecommendSpec& spec, const Recommendation& r) {
  const RecommendProblem& p = spec.problem;
  const BuyWindow w = buy_window(r);
  const double cl = std::min(p.clearance_left_m, p.clearance_right_m);
  const RecommendationText text = report::recommendation_text(p, r);
  std::ostringstream h;
  h << "<p><strong>What to put under it.</strong> ";
  if (r.feasible()) {
    if (r.base_plate && r.base_plate->half_width_m > std::min(p.body.half_width_left_m, p.body.half_width_right_m)) {
      h << "Mount it on a base plate " << cm(2 * r.base_plate->half_width_m) << " wide, then put under the plate ";
    } else {
      h << "Put under it ";
    }
    h << "a pad whose static friction coefficient is between " << fixed(w.lo, 2) << " and " << fixed(w.hi, 2)
      << "; aim for " << fixed(w.aim, 2) << ". ";
  } else if (r.safeguard_plate) {
    const SafeguardPlate& sp = *r.safeguard_plate;
    h << "No pad alone can keep it from tipping. Mount it on a stiff base plate at least " << cm(2 * sp.half_width_m)
      << " wide (" << cm(sp.half_width_m) << " from the centre to each edge)";
    if (w.exists) {
      h << ", with a pad between " << fixed(w.lo, 2) << " and " << fixed(w.hi, 2) << " under the plate (aim for "
        << fixed(w.aim, 2) << ")";
    }
    h << "; or fix it to its support with a restraint or mount; or stand it on a base isolator. ";
  } else {
    h << "No pad alone works: " << esc(text.reason) << ". What would: ";
    for (std::size_t i = 0; i < text.remedies.size(); ++i) h << (i ? "; or " : "") << esc(text.remedies[i]);
    h << ". ";
  }
  if (w.exists) {
    std::size_t fits = 0;
    for (const auto& rp : r.pads_ranked) fits += rp.fits ? 1 : 0;
    if (fits > 0) {
      h << "From the catalogue: " << pad_names(r, std::min<std::size_t>(fits, 3)) << ". ";
    } else if (!r.pads_ranked.empty()) {
      h << "No catalogue pad is sure to fit; the nearest are " << pad_names(r, 3)
        << ": buy samples and keep one only if it passes the tilt test. ";
    }
    const bool search_top = r.feasible() ? r.upper.motion < 0
                                       : r.safeguard_plate && r.safeguard_plate->window.upper_motion < 0;
    if (r.acceptance_test) h << acceptance_sentence(*r.acceptance_test, search_top);
  }
  h << "</p>\n<p><strong>Why.</strong> ";
  if (r.feasible()) {
    h << "The pad must grip enough that the object slides less than its clearance (" << cm(cl) << ")";
    h << (r.lower.motion >= 0 ? " under the record that slides it most (" + esc(motion_name(spec, r.lower.motion)) + ")"
                              : std::string());
    h << ", so at least " << fixed(w.lo, 2) << ". ";
    if (r.upper.motion >= 0) {
      h << "And it must let the object slip before it can tip: above " << fixed(w.hi, 2) << " record "
        << esc(motion_name(spec, r.upper.motion)) << " " << plain_limit(r.upper.limit) << ". ";
    } else {
      h << "None of the " << p.motions.size() << " records pushes it hard enough to tip at any friction (the strongest "
        << "demand is below the " << fmt(r.safeguard_limit_ratio) << " g its footprint safely resists), so "
        << fixed(w.hi, 2) << " is only the end of the range searched; the aim is the lowest friction with a margin, "
           "because a pad that grips less passes less shaking on to the object. ";
    }
  } else if (r.safeguard_plate) {
    const SafeguardPlate& sp = *r.safeguard_plate;
    h << "Record " << esc(motion_name(spec, sp.motion)) << " pushes it sideways with " << fmt(sp.demand_ratio)
      << " times its weight, more than its footprint safely resists (" << fmt(r.safeguard_limit_ratio)
      << ", with a safety factor of " << fmt(r.safeguard.safety_factor)
      << "). Objects on real supports have tipped at such pushes whatever the friction (the seed's tests), so a pad "
         "cannot help; a wider base can: on the plate it withstands "
      << fmt(sp.demand_margin, 3) << " times that record's push. ";
  } else {
    h << esc(text.reason) << ". ";
  }
  h << "</p>\n<p><strong>How sure.</strong> ";
  if (r.feasible()) {
    // In the curator's terms: how far the aim is from each edge, relative to that edge.
    if (r.upper.motion >= 0) {
      h << "The aim is " << percent(r.margin_upper / (1 + r.margin_upper)) << " below the tipping side and "
        << percent(r.margin_lower / (1 - r.margin_lower)) << " above the sliding side";
    } else {
      h << "Nothing tips it in the range searched; the aim is " << percent(r.margin_lower / (1 - r.margin_lower))
        << " above the sliding side";
    }
    h << ", after allowing for a pad that differs from its nominal friction by &plusmn;" << percent(p.pad.mu_s_scatter)
      << ". ";
    if (!r.sensitivity.empty()) {
      if (r.robust) {
        h << "It stays right when the object's size, its proportions, the clearance, the earthquakes' strength or the "
             "pad's sliding friction are &plusmn;" << percent(spec.options.sensitivity_step) << " off. ";
      } else {
        h << "<strong>It is not robust:</strong> it fails when ";
        for (std::size_t i = 0; i < r.failing_rows.size(); ++i) h << (i ? ", " : "") << esc(r.failing_rows[i]);
        h << " (see Sensitivity). ";
      }
    }
  } else if (r.safeguard_plate) {
    h << "The plate is sized with the safety factor and with the earthquakes and the object "
      << percent(spec.options.sensitivity_step) << " stronger and larger. ";
  }
  h << p.motions.size() << " earthquake records, " << r.required_motions << " of them required to pass. ";
  if (r.warnings.empty()) {
    h << "No warnings.";
  } else {
    h << r.warnings.size() << (r.warnings.size() == 1 ? " warning" : " warnings") << " below: read "
      << (r.warnings.size() == 1 ? "it" : "them") << " before acting.";
  }
  h << "</p>\n";
  return h.str();
}

std::string recommend_report_html(const RecommendSpec& spec, const Recommendation& r, const RunRecord& run) {
  const RecommendProblem& p = spec.problem;
  const RecommendationText text = report::recommendation_text(p, r);
  const std::string footer = provenance_line(run.spec_file);
  const ConservationRecordText rec = cli::conservation_record_text(spec, r, run);
  const std::string& description = rec.description;
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
    << "<title>plinth recommend" << (description.empty() ? "" : ": " + esc(description)) << "</title>\n<style>\n"
    << "body{font-family:system-ui,sans-serif;max-width:900px;margin:2em auto;padding:0 1em;color:#222}\n"
    << "h1{font-size:1.5em}h2{font-size:1.15em;margin-top:2em}\n"
    << ".todo{font-size:1.05em;padding:.6em 1em;border-left:6px solid #2ca02c;background:#f3faf3}\n"
    << ".todo.no{border-color:#d62728;background:#fdf3f3}\n"
    << ".answer{font-size:.95em;color:#333}\n"
    << "table{border-collapse:collapse;margin:1em 0;font-size:.9em}td,th{border:1px solid #ccc;padding:.25em .6em;"
       "text-align:left;vertical-align:top}th{background:#f4f4f4}\n"
    << "code.hash{font-size:.8em;word-break:break-all}\n"
    << ".small{color:#555;font-size:.85em}\nsvg{max-width:100%;height:auto}\n"
    << ".warnings{padding:.5em 1em;border-left:6px solid #ff7f0e;background:#fff7ef}\n"
    // A printed report keeps its tables and plots whole on A4.
    << "@page{size:A4;margin:14mm}\n"
    << "@media print{body{max-width:none;margin:0;padding:0;font-size:10pt}h2{break-after:avoid}"
       "figure,table,tr,.todo,.warnings{break-inside:avoid}figure{margin:.5em 0}}\n"
    << "</style></head><body>\n";
  h << "<h1>Pad recommendation" << (description.empty() ? "" : " for " + esc(description)) << "</h1>\n";
  h << "<section id=\"what-to-do\" class=\"todo" << (r.feasible() ? "" : " no") << "\">\n<h2>What to do</h2>\n"
    << what_to_do_html(spec, r) << "</section>\n";
  if (!r.warnings.empty()) {
    h << "<div class=\"warnings\"><strong>Warnings</strong><ul>\n";
    for (const auto& w : r.warnings) h << "<li><code>" << esc(w.code) << "</code>: " << esc(w.message) << "</li>\n";
    h << "</ul></div>\n";
  }
  h << "<p class=\"answer\">In the model's words: " << esc(text.message) << "</p>\n";

  // Pads to buy and the acceptance test.
  h << "<h2 id=\"pads\">Pads to buy, and how to check one</h2>\n";
  std::size_t test_only = 0;
  for (const auto& pad : p.catalogue) test_only += pad.purchasable ? 0 : 1;
  if (r.pads_ranked.empty()) {
    h << "<p>The catalogue has no purchasable pad.</p>\n";
  } else {
    const BuyWindow w = buy_window(r);
    h << "<p class=\"small\">"
      << (w.exists ? "Ranked by how much of the pad's friction range lies inside the window " + fixed(w.lo, 2) +
                         "&ndash;" + fixed(w.hi, 2) + (w.on_plate ? " (of the object on its base plate)" : "") +
                         ", then by how far outside it is."
                   : std::string("No window to fit: ranked by closeness to mu_s = ") + fixed(r.reference_mu_s, 2) + ".")
      << (test_only > 0 ? " " + std::to_string(test_only) + " test-only catalogue entries (the seed's test supports) "
                                                          "cannot be bought and are left out."
                        : std::string())
      << "</p>\n<table class=\"pads\"><tr><th>rank</th><th>pad</th><th>mu_s range</th><th>fits the window</th>"
         "<th>inside the window</th><th>gap</th><th>source</th></tr>\n";
    const std::size_t shown = std::min<std::size_t>(r.pads_ranked.size(), 8);
    for (std::size_t i = 0; i < shown; ++i) {
      const RankedPad& rp = r.pads_ranked[i];
      h << "<tr><td>" << i + 1 << "</td><td>" << esc(rp.pad.name) << "</td><td>" << fixed(rp.pad.mu_s_min, 2)
        << "&ndash;" << fixed(rp.pad.mu_s_max, 2) << "</td><td>" << (w.exists ? (rp.fits ? "yes" : "no") : "&ndash;")
        << "</td><td>" << (w.exists ? percent(rp.overlap_fraction) : "&ndash;") << "</td><td>"
        << (rp.gap > 0 ? (w.exists ? percent(rp.gap) : "&times;" + fixed(std::exp(rp.gap), 2)) : std::string("&ndash;"))
        << "</td><td class=\"small\">" << esc(rp.pad.source) << "</td></tr>\n";
    }
    h << "</table>\n";
    if (shown < r.pads_ranked.size())
      h << "<p class=\"small\">" << r.pads_ranked.size() - shown << " more in the JSON result (pads_ranked).</p>\n";
  }
  if (r.acceptance_test) {
    const AcceptanceTest& t = *r.acceptance_test;
    h << "<h3>Tilting-plane acceptance test</h3>\n<ol id=\"acceptance-test\">\n"
      << "<li>Lay the pad on a flat board; stand the object on it (or a sample of its base material, loaded to the "
         "same pressure).</li>\n"
      << "<li>Raise one end of the board slowly (about a degree a second) and note the tilt at which it starts to "
         "slide.</li>\n"
      << "<li>Repeat " << t.repeats << " times, moving the sample to a fresh place each time.</li>\n"
      << "<li>The pad passes when every tilt lies between <strong><span class=\"angle-lo\">" << fixed(t.angle_lo_deg, 2)
      << "</span>&deg;</strong> (mu_s = tan = " << fixed(t.mu_lo, 3) << ") and <strong><span class=\"angle-hi\">"
      << fixed(t.angle_hi_deg, 2) << "</span>&deg;</strong> (mu_s = " << fixed(t.mu_hi, 3) << ")"
      << (t.on_base_plate ? ", tested under the base plate" : "") << ".</li>\n"
      << "<li>Use the spread as the scatter: compute tan of each tilt; half the range of those values over their mean "
         "is the pad's scatter. If it exceeds the &plusmn;" << percent(t.scatter)
      << " this answer assumed, run the recommendation again with <code>\"pad\": {\"scatter\": that value}</code>.</li>\n"
      << "</ol>\n";
  }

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

  if (!r.feasible()) {
    h << "<h2>Why no friction works, and what would</h2>\n<p>" << esc(text.reason) << ".</p>\n<ul>\n";
    for (const auto& rem : text.remedies) h << "<li>" << esc(rem) << "</li>\n";
    h << "</ul>\n";
  }

  h << "<h2>Response against friction</h2>\n";
  if (r.curves) {
    h << "<p class=\"small\">Each line is one motion, simulated with the nominal pad at each mu_s; the shaded band "
         "is the window (which also covers the pad scatter, so it is narrower than where the lines pass). Points "
         "above the axis (overturned, or far slides) are triangles at the top.</p>\n";
    h << "<figure>" << friction_plot(spec, r, true) << "</figure>\n";
    h << "<figure>" << friction_plot(spec, r, false) << "</figure>\n";
  } else {
    h << "<p>(No friction curves were computed: set options.curve_points.)</p>\n";
  }

  h << "<h2>Governing motions</h2>\n";
  for (const GoverningCase& g : governing_cases(spec, r)) {
    std::string caption;
    const std::string hist = history_plots(spec, r, g, footer, caption);
    h << "<p class=\"small\">" << esc(caption) << "</p>\n<figure>" << hist << "</figure>\n";
  }

  h << "<h2>Motions</h2>\n<table><tr><th>motion</th><th>PGA (g)</th><th>rocks above mu_s</th><th>limit</th>"
       "<th>slides too far below mu_s</th><th>mode at mu_s = " << fmt(r.reference_mu_s) << "</th><th>max slide (m)</th>"
       "<th>max |theta|/alpha</th><th>peak accel. (g)</th><th>demand ratio (g)</th><th>above safeguard limit</th></tr>\n";
  for (const auto& m : r.per_motion) {
    h << "<tr><td>" << esc(m.name) << "</td><td>" << fmt(m.pga_mps2 / run.gravity_mps2) << "</td><td>"
      << fmt(m.rock_bound) << "</td><td>" << esc(to_string(m.rock_limit)) << "</td><td>" << fmt(m.slide_bound) << "</td>";
    h << "<td>" << esc(reached_text(m.at_reference)) << "</td><td>" << fmt(m.at_reference.max_slide_m) << "</td><td>"
      << fmt(m.at_reference.max_theta_over_alpha) << "</td><td>"
      << fmt(m.at_reference.peak_abs_acceleration_mps2 / run.gravity_mps2) << "</td>";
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

  if (run.site || !run.floors.empty()) {
    h << "<h2 id=\"site\">Site hazard and floor</h2>\n";
    if (run.site) {
      const SpectrumCompliance& c = run.site->compliance;
      h << "<p>The motions were made for " << esc(run.site->target.label()) << " (" << esc(run.site->method)
        << "). Their mean spectrum is " << fmt(c.min_ratio, 3) << "&ndash;" << fmt(c.max_ratio, 3)
        << " times the target over the period band: "
        << (c.passes_90 ? "it meets" : "<strong>it does not meet</strong>")
        << " the 90 % rule; their mean PGA is " << (c.mean_pga_mps2 >= c.design_pga_mps2 ? "at least" : "<strong>below</strong>")
        << " the design value (" << fmt(c.mean_pga_mps2 / run.gravity_mps2) << " g against "
        << fmt(c.design_pga_mps2 / run.gravity_mps2) << " g)"
        << (run.site->second_compliance ? " (the first components of the pairs)" : "") << ".</p>\n";
    }
    if (run.site && run.site->second_compliance) {
      const SpectrumCompliance& c = *run.site->second_compliance;
      h << "<p>The second components: mean spectrum " << fmt(c.min_ratio, 3) << "&ndash;" << fmt(c.max_ratio, 3)
        << " times the target, " << (c.passes_90 ? "meeting" : "<strong>not meeting</strong>")
        << " the 90 % rule; mean PGA " << fmt(c.mean_pga_mps2 / run.gravity_mps2) << " g ("
        << (c.mean_pga_mps2 >= c.design_pga_mps2 ? "at least" : "<strong>below</strong>") << " the design value).</p>\n";
    }
    if (!run.floors.empty()) {
      h << "<table><tr><th>motion</th><th>ground PGA (g)</th><th>floor PFA (g)</th><th>amplification</th>"
           "<th>demand ratio (g)</th><th>largest code formula (g)</th><th>code above the safeguard limit "
        << fmt(r.safeguard_limit_ratio) << "</th></tr>\n";
      for (const FloorCheck& f : run.floors) {
        const bool above = std::isfinite(r.safeguard_limit_ratio) && cli::code_demand_ratio(f) > r.safeguard_limit_ratio;
        h << "<tr><td>" << esc(f.motion) << "</td><td>" << fmt(f.ground_pga_mps2 / run.gravity_mps2) << "</td><td>"
          << fmt(f.floor_pfa_mps2 / run.gravity_mps2) << "</td><td>" << fmt(f.amplification) << "</td><td>"
          << fmt(f.demand_ratio) << "</td><td>" << fmt(cli::code_demand_ratio(f)) << "</td><td>" << (above ? "yes" : "no")
          << "</td></tr>\n";
      }
      h << "</table>\n<p class=\"small\">The answer rests on the floor's time histories; the code formulas "
           "(ASCE 7-16, ASCE 7-22, EN 1998-1) are the check beside them: where one is above the safeguard limit "
           "and the time history is not, the building model is the optimistic one.</p>\n";
    }
  }

  // The conservation-file record.
  h << "<h2 id=\"record\">Record for the conservation file</h2>\n<table class=\"record\">\n";
  auto row = [&](const std::string& k, const std::string& v) { h << "<tr><th>" << k << "</th><td>" << v << "</td></tr>\n"; };
  row("object", description.empty() ? "(no description in the spec)" : esc(description));
  for (const auto& [k, v] : rec.object) row("object." + esc(k) + " (as typed)", esc(v));
  if (!rec.clearance.empty()) row("clearance (as typed)", esc(rec.clearance));
  row("derived", "half-widths " + fmt(p.body.half_width_left_m) + " / " + fmt(p.body.half_width_right_m) +
                     " m, centre of mass " + fmt(p.body.cg_height_m) + " m up, " + fmt(p.body.mass_kg) + " kg");
  row("criterion", esc(rec.criterion));
  row("plinth", esc(rec.provenance.plinth_version) + ", commit <code>" + esc(rec.provenance.plinth_commit) + "</code>");
  row("date", esc(rec.provenance.date));
  row("spec file", run.spec_file.empty() ? "&ndash;" : "<code>" + esc(run.spec_file) + "</code>");
  for (std::size_t i = 0; i < run.files.size(); ++i) {
    const InputFileRecord& f = run.files[i];
    row(i == 0 ? "spec sha256" : "record file", (i == 0 ? std::string() : "<code>" + esc(f.path) + "</code><br>") +
                                                    "<code class=\"hash\">" + f.sha256 + "</code> (" +
                                                    std::to_string(f.bytes) + " bytes)");
  }
  h << "</table>\n";
  h << "<p class=\"small\">" << r.simulations << " simulations, " << fmt(r.wall_time_s, 2) << " s; bounds to &plusmn;"
    << fmt(r.mu_tol) << " in mu_s. Method and criteria in docs/recommend.md.</p>\n";
  h << "<footer class=\"small\">Generated by " << esc(footer) << ".</footer>\n";
  h << "</body></html>\n";
  return h.str();
}

}  // namespace plinth::report
