#pragma once
// Plots of sweeps (Shenton-plane maps, output-vs-axis spectra) and fragility curves, as SVG
// through svg_plot.hpp.
#include <filesystem>
#include <string>
#include <vector>

#include "plinth/optimizer/sweep.hpp"
#include "svg_plot.hpp"
#include "sweep_run.hpp"

namespace plinth::cli {

// Shenton (1996) for a uniform block under a uniform base acceleration A (in g), gamma = b/h,
// mu = mu_s = mu_k (derived in docs/physics.md "Leaving rest"; tests/solver/test_shenton.cpp):
// rest if A <= mu and A <= gamma; else slide if mu < gamma; else rock if A <= A_sr, else
// slide-rock, with A_sr = (mu (4 + gamma^2) - 3 gamma) / (1 + 4 gamma^2 - 3 gamma mu)
// (infinite when the denominator is not positive).
double shenton_rock_slide_rock_boundary(double gamma, double mu);
Mode shenton_mode(double gamma, double mu, double A_g);
// The seed's eq. 3.2 (harmonic input): slide-rock where A > gamma and A > A_sr(mu), for any
// mu; returns the lower edge of that region, max(gamma, A_sr(mu)).
double seed_enlarged_slide_rock_edge(double gamma, double mu);

// One figure per distinct gamma (b/h of the point's body): the simulated first modes as
// coloured markers at (mu_s, PGA/g) with Shenton's boundaries and the eq. 3.2 edge drawn over.
std::vector<std::pair<double, plot::Figure>> shenton_figures(const SweepSpec& sweep, const SweepTable& table);
// The spec's "plots": one figure each.
std::vector<std::pair<std::string, plot::Figure>> sweep_figures(const SweepSpec& sweep, const SweepTable& table);
// Writes every map and plot of the spec into dir (created); returns the files written. Each
// figure carries `footer` (provenance_line()) under it.
std::vector<std::filesystem::path> write_sweep_plots(const SweepSpec& sweep, const SweepTable& table,
                                                     const std::filesystem::path& dir, const std::string& footer = "");

std::string mode_color(const std::string& mode_name);

}  // namespace plinth::cli
