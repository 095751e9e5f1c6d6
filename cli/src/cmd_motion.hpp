#pragma once
// `plinth motion info FILE|SPEC [--units g|m/s2|cm/s2] [--format auto|at2|two_column|csmip_v2|geonet_v2a|itaca]
//  [--component K] [--scale S]`
// `plinth motion spectrum FILE|SPEC [--csv F] [--svg F] [--damping z] [--t-min s] [--t-max s] [--points n] ...`
#include <filesystem>
#include <optional>
#include <string>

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

}  // namespace plinth::cli
