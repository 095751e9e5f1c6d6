#pragma once
// Plots of sweeps (Shenton-plane maps, output-vs-axis spectra) and fragility curves, as SVG
// through svg_plot.hpp, from a sweep's table (plinth/spec/sweep_run.hpp) or a fragility result.
#include <filesystem>
#include <string>
#include <vector>

#include "plinth/objects/criteria.hpp"
#include "plinth/optimizer/sweep.hpp"
#include "plinth/report/svg_plot.hpp"
#include "plinth/spec/fragility_spec.hpp"
#include "plinth/spec/sweep_run.hpp"
#include "plinth/spec/sweep_spec.hpp"

namespace plinth::report {

// The first mode of a uniform block under a uniform base acceleration A (in g), gamma = b/h,
// mu = mu_s = mu_k, by Shenton (1996): the criteria of plinth/objects/criteria.hpp (where
// shenton_slide_rock_boundary and eq. 3.2's seed_enlarged_slide_rock_edge live).
Mode shenton_mode(double gamma, double mu, double A_g);

// One figure per distinct gamma (b/h of the point's body): the simulated first modes as
// coloured markers at (mu_s, PGA/g) with Shenton's boundaries and the eq. 3.2 edge drawn over.
std::vector<std::pair<double, plot::Figure>> shenton_figures(const cli::SweepSpec& sweep,
                                                             const cli::SweepTable& table);
// The spec's "plots": one figure each.
std::vector<std::pair<std::string, plot::Figure>> sweep_figures(const cli::SweepSpec& sweep,
                                                                const cli::SweepTable& table);
// Writes every map and plot of the spec into dir (created); returns the files written. Each
// figure carries `footer` (provenance_line()) under it.
std::vector<std::filesystem::path> write_sweep_plots(const cli::SweepSpec& sweep, const cli::SweepTable& table,
                                                     const std::filesystem::path& dir, const std::string& footer = "");

std::string mode_color(const std::string& mode_name);

// The fragility curves of `plinth fragility --plots`: per limit state the observed fraction at
// each level, the fitted lognormal curve (its bootstrap interval of the median shaded) or, for
// separated data, the step.
plot::Figure fragility_figure(const cli::FragilitySpec& spec, const FragilityResult& r);

}  // namespace plinth::report
