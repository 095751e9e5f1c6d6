#pragma once
// The HTML report of `plinth calibrate`: one self-contained page (inline SVG and CSS, no
// external files) with the estimates, their standard errors and correlation, and one
// measured-vs-fitted plot per channel.
#include <string>

#include "plinth/optimizer/calibrate.hpp"
#include "plinth/spec/calibrate_spec.hpp"

namespace plinth::report {

// The HTML report: tables and one measured-vs-fitted SVG plot per channel, no external files.
std::string calibration_report_html(const cli::CalibrateSpec& spec, const CalibrationResult& r);

}  // namespace plinth::report
