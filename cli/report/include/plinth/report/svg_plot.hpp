#pragma once
// Small self-contained SVG plots (no network, no dependencies) for reports and benchmarks:
// line/marker series on linear or log axes, shaded vertical bands (e.g. a friction window),
// and per-point colours (e.g. a Shenton-plane map coloured by mode). The legend never covers a
// plotted point or line: by default it takes a free corner of the plot area, else it goes to
// the right of it (the figure grows). Each axis uses one tick notation (plain decimals, or
// powers of ten on a log axis spanning more than 10^-3..10^4).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace plinth::plot {

// & < > and " as entities: text and double-quoted attributes of SVG and HTML alike (the one
// escaper of the plots and reports).
std::string escape(const std::string& text);

enum class MarkerShape { Circle, TriangleUp };

struct Series {
  std::string label;               // legend entry ("" = none)
  std::vector<double> x, y;        // same length; non-finite points are skipped (line breaks)
  std::string color;               // CSS colour; "" = next of the default palette
  bool line = true;
  bool markers = false;
  std::vector<std::string> point_colors;  // optional per-point marker colours (same length)
  bool dashed = false;
  MarkerShape marker_shape = MarkerShape::Circle;  // e.g. a triangle for "overturned, drawn at the cap"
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

// Auto: the first corner (top right, top left, bottom right, bottom left) whose box covers no
// point or line segment, else Outside. The named corners are used as asked.
enum class LegendPosition { Auto, TopRight, TopLeft, BottomRight, BottomLeft, Outside, None };

struct Figure {
  Axes axes;
  std::vector<Series> series;
  std::vector<Band> bands;
  int width = 640, height = 400;  // px
  LegendPosition legend = LegendPosition::Auto;
  std::string footer;  // small grey line under the plot (provenance), "" = none; adds 16 px
};

// A complete <svg ...>...</svg> element (embeddable inline in HTML, or a file on its own).
std::string render_svg(const Figure& figure);
// Writes render_svg(figure) to path (throws std::runtime_error when it cannot).
void write_svg(const std::filesystem::path& path, const Figure& figure);

}  // namespace plinth::plot
