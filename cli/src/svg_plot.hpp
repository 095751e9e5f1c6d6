#pragma once
// Small self-contained SVG plots (no network, no dependencies) for reports and benchmarks:
// line/marker series on linear or log axes, shaded vertical bands (e.g. a friction window),
// and per-point colours (e.g. a Shenton-plane map coloured by mode).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace plinth::plot {

struct Series {
  std::string label;               // legend entry ("" = none)
  std::vector<double> x, y;        // same length; non-finite points are skipped (line breaks)
  std::string color;               // CSS colour; "" = next of the default palette
  bool line = true;
  bool markers = false;
  std::vector<std::string> point_colors;  // optional per-point marker colours (same length)
  bool dashed = false;
};

struct Band {  // a shaded x-interval across the whole plot
  double x0 = 0.0, x1 = 0.0;
  std::string color = "#2ca02c";
  std::string label;
  double opacity = 0.15;
};

struct Axes {
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  std::optional<double> x_min, x_max, y_min, y_max;  // default: data range with 5 % margin
};

enum class LegendPosition { TopRight, TopLeft, BottomRight, BottomLeft, None };

struct Figure {
  Axes axes;
  std::vector<Series> series;
  std::vector<Band> bands;
  int width = 640, height = 400;  // px
  LegendPosition legend = LegendPosition::TopRight;  // a corner inside the plot area
};

// A complete <svg ...>...</svg> element (embeddable inline in HTML, or a file on its own).
std::string render_svg(const Figure& figure);
// Writes render_svg(figure) to path (throws std::runtime_error when it cannot).
void write_svg(const std::filesystem::path& path, const Figure& figure);

}  // namespace plinth::plot
