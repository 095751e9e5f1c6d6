#pragma once
// `plinth motion info FILE|SPEC [--units g|m/s2|cm/s2] [--format auto|at2|two_column|csmip_v2|geonet_v2a|itaca]
//  [--component K] [--scale S]`
// `plinth motion spectrum FILE|SPEC [--csv F] [--svg F] [--damping z] [--t-min s] [--t-max s] [--points n] ...`
#include <filesystem>
#include <optional>
#include <string>

#include "command_line.hpp"

namespace plinth::cli {

struct MotionInfoCommand {
  std::filesystem::path input;  // a record file, or a spec (".json") whose motion(s) are measured
  std::optional<std::string> units;  // units of a record file's values: "g", "m/s2", "cm/s2"
  std::string format = "auto";       // record file format: "auto", "at2", "two_column", "csmip_v2", ...
  double scale = 1.0;                // record file scale factor
  std::optional<int> component;      // component of a multi-component record file, from 1
};

// Prints the intensity measures as JSON to stdout (with the site compliance and the floor code
// checks when the spec's motions have them); returns the exit code. Bad input throws
// SpecError (main maps it to exit code 2).
int run_motion_info(const MotionInfoCommand& cmd);

struct MotionSpectrumCommand {
  MotionInfoCommand source;          // what to read, as for `motion info`
  std::optional<std::filesystem::path> csv;  // the table; stdout when neither csv nor svg is given
  std::optional<std::filesystem::path> svg;  // the plot (log-log)
  std::optional<double> damping;     // default: the site target's damping, else 0.05
  std::optional<double> t_min_s, t_max_s;  // default: the site's band, else 0.02 and 4 s
  int points = 100;                  // log-spaced periods, ends included
};

// Pseudo-acceleration spectra (exact piecewise-linear oscillator, objects/spectra.hpp) of every
// motion, their mean, and, for a site-defined set, the target and 90 % of it. CSV in g: a row per
// period. Prints a JSON summary on stdout when a file is written.
int run_motion_spectrum(const MotionSpectrumCommand& cmd);

// `plinth motion info` and `plinth motion spectrum` and their options, on the `motion` command.
inline CLI::App* add_motion_info_command(CLI::App& motion, MotionInfoCommand& cmd) {
  CLI::App* c = motion.add_subcommand("info", "Intensity measures (JSON) of a record file or a spec's motions");
  c->add_option("input", cmd.input, "Record file (.AT2, .V2, .V2A, ITACA .cor.acc, two-column text) or spec (.json)")->required();
  c->add_option("--units", cmd.units, "Units of the record's values")->check(CLI::IsMember({"g", "m/s2", "cm/s2"}));
  c->add_option("--format", cmd.format, "Record format")
      ->check(CLI::IsMember({"auto", "at2", "two_column", "csmip_v2", "geonet_v2a", "itaca"}));
  c->add_option("--component", cmd.component, "Component of a multi-component file (CSMIP V2, GeoNet V2A), from 1")
      ->check(CLI::PositiveNumber);
  c->add_option("--scale", cmd.scale, "Scale factor applied to the record");
  return c;
}

inline CLI::App* add_motion_spectrum_command(CLI::App& motion, MotionSpectrumCommand& cmd) {
  CLI::App* c = motion.add_subcommand(
      "spectrum", "Pseudo-acceleration spectra (CSV, SVG) of a record or a spec's motions, with the site's target");
  c->add_option("input", cmd.source.input, "Record file (.AT2, two-column text) or spec (.json)")->required();
  c->add_option("--units", cmd.source.units, "Units of the record's values")->check(CLI::IsMember({"g", "m/s2", "cm/s2"}));
  c->add_option("--format", cmd.source.format, "Record format")->check(CLI::IsMember({"auto", "at2", "two_column"}));
  c->add_option("--scale", cmd.source.scale, "Scale factor applied to the record");
  c->add_option("--csv", cmd.csv, "Write the table (period_s, Sa in g per motion, mean, target) here");
  c->add_option("--svg", cmd.svg, "Write the log-log plot here");
  c->add_option("--damping", cmd.damping, "Damping ratio (default: the site target's, else 0.05)");
  c->add_option("--t-min", cmd.t_min_s, "Shortest period, s (default: the site band's, else 0.02)");
  c->add_option("--t-max", cmd.t_max_s, "Longest period, s (default: the site band's, else 4)");
  c->add_option("--points", cmd.points, "Log-spaced periods, ends included (default 100)");
  return c;
}

}  // namespace plinth::cli
