#include "plinth/report/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace plinth::plot {
namespace {

// Tableau 10 (matplotlib's default cycle): distinct, and readable for most colour-blind readers.
constexpr const char* kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                    "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
constexpr int kPaletteSize = sizeof(kPalette) / sizeof(kPalette[0]);

// Plot-area margins in px: room for tick labels and axis labels (left, bottom) and the title.
constexpr double kMarginLeft = 72.0, kMarginRight = 20.0, kMarginTop = 36.0, kMarginBottom = 52.0;


// Coordinates with two decimals: sub-pixel exact, and short files.
std::string px(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// One axis: the data interval in the transformed space (log10 for log axes) and its pixel span.
struct Scale {
  bool log = false;
  double lo = 0.0, hi = 1.0;    // transformed
  double p0 = 0.0, p1 = 1.0;    // pixels of lo and hi
  [[nodiscard]] double transform(double v) const { return log ? std::log10(v) : v; }
  [[nodiscard]] bool usable(double v) const { return std::isfinite(v) && (!log || v > 0.0); }
  [[nodiscard]] double to_px(double v) const { return p0 + (transform(v) - lo) / (hi - lo) * (p1 - p0); }
};

// The transformed range of an axis: explicit limits where given (and valid), else the finite
// data with a 5 % margin on each side.
void fit_range(Scale& scale, const std::vector<double>& values, std::optional<double> min,
               std::optional<double> max) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const double v : values) {
    if (!scale.usable(v)) continue;
    lo = std::min(lo, scale.transform(v));
    hi = std::max(hi, scale.transform(v));
  }
  if (!(lo <= hi)) lo = 0.0, hi = 1.0;  // no data: a unit interval (a decade on log axes)
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(lo))) {
    const double pad = scale.log ? 0.5 : std::max(std::abs(lo) * 0.1, 0.5);
    lo -= pad, hi += pad;
  }
  const double margin = 0.05 * (hi - lo);
  lo -= margin, hi += margin;
  if (min && scale.usable(*min)) lo = scale.transform(*min);
  if (max && scale.usable(*max)) hi = scale.transform(*max);
  if (!(lo < hi)) hi = lo + 1.0;
  scale.lo = lo, scale.hi = hi;
}

struct Tick {
  double value;       // in data units
  std::string label;  // SVG text content (may contain a <tspan> for exponents)
};

// One notation per axis: exponent form (as many mantissa decimals as the step needs against the
// axis' largest value) when the axis reaches 1e5 or its step is below 1e-3, fixed decimals (as
// many as the step needs) otherwise.
std::string format_linear(double v, double step, double largest, bool exponent) {
  if (std::abs(v) < step * 1e-9) v = 0.0;  // no "-0" or 1e-17 at the origin
  char buf[32];
  if (exponent) {
    const int decimals = std::max(0, static_cast<int>(std::floor(std::log10(largest) + 1e-9) -
                                                      std::floor(std::log10(step) + 1e-9)));
    std::snprintf(buf, sizeof buf, "%.*e", decimals, v);
  } else {
    const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  }
  return buf;
}

// "Nice" steps 1, 2, 5 x 10^k giving about target ticks over [lo, hi].
std::vector<Tick> linear_ticks(double lo, double hi, int target) {
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  const double largest = std::max(std::abs(lo), std::abs(hi));
  const bool exponent = largest >= 1e5 || step < 1e-3;
  std::vector<Tick> ticks;
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + step * 1e-9; k += 1.0)
    ticks.push_back({k * step, format_linear(k * step, step, largest, exponent)});
  return ticks;
}

std::string power_label(double mantissa, int k) {
  const std::string m = mantissa == 1.0 ? std::string() : (mantissa == 2.0 ? "2×" : "5×");
  return m + "10<tspan dy=\"-0.45em\" font-size=\"75%\">" + std::to_string(k) + "</tspan>";
}

// Decade ticks 10^k (every n-th decade when there are many); within less than two decades add
// 2x and 5x so the axis is never bare. One notation for the whole axis: plain decimals ("0.05,
// 0.1, 0.2") when every tick lies in [1e-3, 1e4], powers of ten otherwise.
std::vector<Tick> log_ticks(double lo, double hi) {
  const int k0 = static_cast<int>(std::ceil(lo - 1e-9)), k1 = static_cast<int>(std::floor(hi + 1e-9));
  std::vector<std::pair<double, int>> marks;  // (mantissa, exponent)
  if (k1 - k0 >= 2) {
    const int every = std::max(1, (k1 - k0 + 7) / 8);
    for (int k = k0; k <= k1; ++k)
      if ((k - k0) % every == 0) marks.emplace_back(1.0, k);
  } else {
    for (int k = static_cast<int>(std::floor(lo)); k <= k1; ++k) {
      for (const double m : {1.0, 2.0, 5.0}) {
        const double t = std::log10(m) + k;
        if (t < lo - 1e-9 || t > hi + 1e-9) continue;
        marks.emplace_back(m, k);
      }
    }
  }
  bool plain = true;
  for (const auto& [m, k] : marks) plain = plain && k >= -3 && m * std::pow(10.0, k) <= 1e4;
  std::vector<Tick> ticks;
  for (const auto& [m, k] : marks) {
    const double v = m * std::pow(10.0, k);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    ticks.push_back({v, plain ? std::string(buf) : power_label(m, k)});
  }
  return ticks;
}

std::vector<Tick> ticks_for(const Scale& s, int target) {
  return s.log ? log_ticks(s.lo, s.hi) : linear_ticks(s.lo, s.hi, target);
}

}  // namespace

namespace {

// A legend entry: series with a label, then bands.
struct Entry {
  std::string label, color;
  bool line, marker, dashed, band;
  double opacity;
  MarkerShape shape;
};

struct Box {
  double x, y, w, h;
};

// Liang-Barsky: does the segment a-b meet the box (edges included)?
bool segment_meets(const Box& r, double ax, double ay, double bx, double by) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = bx - ax, dy = by - ay;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {ax - r.x, r.x + r.w - ax, ay - r.y, r.y + r.h - ay};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0) return false;
    } else {
      const double t = q[i] / p[i];
      if (p[i] < 0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
      if (t0 > t1) return false;
    }
  }
  return true;
}

void marker(std::ostringstream& o, MarkerShape shape, double x, double y, const std::string& color) {
  if (shape == MarkerShape::TriangleUp) {
    o << "<path class=\"marker\" d=\"M" << px(x) << ' ' << px(y - 5) << " L" << px(x + 4.5) << ' ' << px(y + 3.5)
      << " L" << px(x - 4.5) << ' ' << px(y + 3.5) << " Z\" fill=\"" << escape(color) << "\"/>\n";
  } else {
    o << "<circle cx=\"" << px(x) << "\" cy=\"" << px(y) << "\" r=\"3\" fill=\"" << escape(color) << "\"/>\n";
  }
}

}  // namespace

std::string render_svg(const Figure& figure) {
  const Axes& axes = figure.axes;
  const double width = std::max(figure.width, 120), height = std::max(figure.height, 100);
  const double left = kMarginLeft, right = width - kMarginRight;
  const double top = kMarginTop, bottom = height - kMarginBottom;

  Scale sx{.log = axes.log_x, .p0 = left, .p1 = right};
  Scale sy{.log = axes.log_y, .p0 = bottom, .p1 = top};
  std::vector<double> xs, ys;
  for (const Series& s : figure.series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (sx.usable(s.x[i]) && sy.usable(s.y[i])) xs.push_back(s.x[i]), ys.push_back(s.y[i]);
    }
  }
  for (const Band& b : figure.bands) xs.push_back(b.x0), xs.push_back(b.x1);
  fit_range(sx, xs, axes.x_min, axes.x_max);
  fit_range(sy, ys, axes.y_min, axes.y_max);

  std::vector<std::string> colors;
  int next_palette = 0;
  for (const Series& s : figure.series)
    colors.push_back(s.color.empty() ? kPalette[next_palette++ % kPaletteSize] : s.color);

  // Where every series is drawn, in px: polyline runs (broken at unusable points) and markers.
  std::vector<std::vector<std::vector<std::pair<double, double>>>> runs(figure.series.size());
  for (std::size_t k = 0; k < figure.series.size(); ++k) {
    const Series& s = figure.series[k];
    const std::size_t n = std::min(s.x.size(), s.y.size());
    std::vector<std::pair<double, double>> run;
    for (std::size_t i = 0; i < n; ++i) {
      if (!sx.usable(s.x[i]) || !sy.usable(s.y[i])) {
        if (!run.empty()) runs[k].push_back(std::move(run));
        run.clear();
        continue;
      }
      run.emplace_back(sx.to_px(s.x[i]), sy.to_px(s.y[i]));
    }
    if (!run.empty()) runs[k].push_back(std::move(run));
  }

  std::vector<Entry> entries;
  for (std::size_t k = 0; k < figure.series.size(); ++k) {
    const Series& s = figure.series[k];
    if (!s.label.empty())
      entries.push_back({s.label, colors[k], s.line, s.markers, s.dashed, false, 1.0, s.marker_shape});
  }
  for (const Band& b : figure.bands)
    if (!b.label.empty()) entries.push_back({b.label, b.color, false, false, false, true, b.opacity, MarkerShape::Circle});
  const bool legend = !entries.empty() && figure.legend != LegendPosition::None;
  std::size_t longest = 0;
  for (const Entry& e : entries) longest = std::max(longest, e.label.size());
  const double row = 16, box_w = 34 + 6.5 * static_cast<double>(longest), box_h = row * entries.size() + 8;

  // A box is free when no marker (radius 3 px, plus 2 px of air) and no drawn segment meets it.
  auto covers_nothing = [&](const Box& b) {
    const Box grown{b.x - 5, b.y - 5, b.w + 10, b.h + 10};
    for (std::size_t k = 0; k < figure.series.size(); ++k) {
      const Series& s = figure.series[k];
      for (const auto& run : runs[k]) {
        for (std::size_t i = 0; i < run.size(); ++i) {
          if (s.markers && segment_meets(grown, run[i].first, run[i].second, run[i].first, run[i].second)) return false;
          if (s.line && i > 0 && segment_meets(b, run[i - 1].first, run[i - 1].second, run[i].first, run[i].second))
            return false;
        }
      }
    }
    return true;
  };
  auto corner_box = [&](LegendPosition pos) {
    const bool at_left = pos == LegendPosition::TopLeft || pos == LegendPosition::BottomLeft;
    const bool at_bottom = pos == LegendPosition::BottomRight || pos == LegendPosition::BottomLeft;
    return Box{at_left ? left + 6 : right - box_w - 6, at_bottom ? bottom - box_h - 6 : top + 6, box_w, box_h};
  };
  LegendPosition where = figure.legend;
  if (legend && where == LegendPosition::Auto) {
    where = LegendPosition::Outside;
    for (const LegendPosition c : {LegendPosition::TopRight, LegendPosition::TopLeft, LegendPosition::BottomRight,
                                   LegendPosition::BottomLeft}) {
      if (covers_nothing(corner_box(c))) {
        where = c;
        break;
      }
    }
  }
  const bool outside = legend && where == LegendPosition::Outside;
  // Outside: to the right of the plot area, the figure widened by the box.
  const double total_width = outside ? width + box_w + 4 : width;
  const double total_height =
      std::max(height, outside ? top + box_h + 8 : 0.0) + (figure.footer.empty() ? 0.0 : 16.0);
  const Box box = outside ? Box{right + 12, top, box_w, box_h} : corner_box(where);

  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << total_width << "\" height=\"" << total_height
    << "\" viewBox=\"0 0 " << total_width << ' ' << total_height
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  // The clip id must be unique when several plots are inlined in one HTML page; derive it from
  // the figure's content so the output stays deterministic.
  const std::string clip_id =
      "plot-area-" + std::to_string(std::hash<std::string>{}(axes.title + axes.x_label + axes.y_label +
                                                              std::to_string(figure.series.size())) %
                                    1000000007);
  o << "<defs><clipPath id=\"" << clip_id << "\"><rect x=\"" << px(left) << "\" y=\"" << px(top)
    << "\" width=\"" << px(right - left) << "\" height=\"" << px(bottom - top)
    << "\"/></clipPath></defs>\n";
  o << "<rect x=\"0\" y=\"0\" width=\"" << total_width << "\" height=\"" << total_height << "\" fill=\"white\"/>\n";

  // Bands under everything else.
  o << "<g clip-path=\"url(#" << clip_id << ")\">\n";
  for (const Band& b : figure.bands) {
    if (!sx.usable(b.x0) || !sx.usable(b.x1)) continue;
    const double a = sx.to_px(b.x0), c = sx.to_px(b.x1);
    o << "<rect class=\"band\" x=\"" << px(std::min(a, c)) << "\" y=\"" << px(top) << "\" width=\""
      << px(std::abs(c - a)) << "\" height=\"" << px(bottom - top) << "\" fill=\"" << escape(b.color)
      << "\" fill-opacity=\"" << b.opacity << "\"/>\n";
  }
  o << "</g>\n";

  // Grid, ticks and tick labels.
  o << "<g class=\"axes\" stroke=\"#000\" stroke-width=\"1\">\n";
  for (const Tick& t : ticks_for(sx, 6)) {
    const double x = sx.to_px(t.value);
    if (x < left - 0.5 || x > right + 0.5) continue;
    o << "<line x1=\"" << px(x) << "\" y1=\"" << px(top) << "\" x2=\"" << px(x) << "\" y2=\"" << px(bottom)
      << "\" stroke=\"#ddd\"/>\n";
    o << "<line x1=\"" << px(x) << "\" y1=\"" << px(bottom) << "\" x2=\"" << px(x) << "\" y2=\""
      << px(bottom + 5) << "\"/>\n";
    o << "<text class=\"xtick\" x=\"" << px(x) << "\" y=\"" << px(bottom + 18)
      << "\" text-anchor=\"middle\" stroke=\"none\">" << t.label << "</text>\n";
  }
  for (const Tick& t : ticks_for(sy, 5)) {
    const double y = sy.to_px(t.value);
    if (y < top - 0.5 || y > bottom + 0.5) continue;
    o << "<line x1=\"" << px(left) << "\" y1=\"" << px(y) << "\" x2=\"" << px(right) << "\" y2=\"" << px(y)
      << "\" stroke=\"#ddd\"/>\n";
    o << "<line x1=\"" << px(left - 5) << "\" y1=\"" << px(y) << "\" x2=\"" << px(left) << "\" y2=\""
      << px(y) << "\"/>\n";
    o << "<text class=\"ytick\" x=\"" << px(left - 8) << "\" y=\"" << px(y + 4)
      << "\" text-anchor=\"end\" stroke=\"none\">" << t.label << "</text>\n";
  }
  o << "<rect x=\"" << px(left) << "\" y=\"" << px(top) << "\" width=\"" << px(right - left)
    << "\" height=\"" << px(bottom - top) << "\" fill=\"none\"/>\n";
  o << "</g>\n";

  // Series: polylines broken at unusable points, then markers on top.
  o << "<g clip-path=\"url(#" << clip_id << ")\">\n";
  for (std::size_t k = 0; k < figure.series.size(); ++k) {
    const Series& s = figure.series[k];
    if (s.line) {
      for (const auto& run : runs[k]) {
        if (run.size() < 2) continue;
        o << "<polyline fill=\"none\" stroke=\"" << escape(colors[k]) << "\" stroke-width=\"1.5\""
          << (s.dashed ? " stroke-dasharray=\"6,4\"" : "") << " points=\"";
        for (std::size_t i = 0; i < run.size(); ++i) o << (i ? " " : "") << px(run[i].first) << ',' << px(run[i].second);
        o << "\"/>\n";
      }
    }
    if (s.markers) {
      const std::size_t n = std::min(s.x.size(), s.y.size());
      for (std::size_t i = 0; i < n; ++i) {
        if (!sx.usable(s.x[i]) || !sy.usable(s.y[i])) continue;
        const std::string& c =
            i < s.point_colors.size() && !s.point_colors[i].empty() ? s.point_colors[i] : colors[k];
        marker(o, s.marker_shape, sx.to_px(s.x[i]), sy.to_px(s.y[i]), c);
      }
    }
  }
  o << "</g>\n";

  // Title and axis labels.
  if (!axes.title.empty()) {
    o << "<text class=\"title\" x=\"" << px((left + right) / 2) << "\" y=\"" << px(top - 14)
      << "\" text-anchor=\"middle\" font-size=\"14\" font-weight=\"bold\">" << escape(axes.title)
      << "</text>\n";
  }
  if (!axes.x_label.empty()) {
    o << "<text class=\"xlabel\" x=\"" << px((left + right) / 2) << "\" y=\"" << px(height - 10)
      << "\" text-anchor=\"middle\">" << escape(axes.x_label) << "</text>\n";
  }
  if (!axes.y_label.empty()) {
    const double cx = 16, cy = (top + bottom) / 2;
    o << "<text class=\"ylabel\" x=\"" << px(cx) << "\" y=\"" << px(cy) << "\" text-anchor=\"middle\""
      << " transform=\"rotate(-90 " << px(cx) << ' ' << px(cy) << ")\">" << escape(axes.y_label)
      << "</text>\n";
  }
  if (!figure.footer.empty()) {
    o << "<text class=\"footer\" x=\"4\" y=\"" << px(total_height - 4) << "\" font-size=\"9\" fill=\"#777\">"
      << escape(figure.footer) << "</text>\n";
  }

  if (legend) {
    const double bx = box.x, by = box.y;
    o << "<g class=\"legend\">\n<rect x=\"" << px(bx) << "\" y=\"" << px(by) << "\" width=\"" << px(box_w)
      << "\" height=\"" << px(box_h) << "\" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#999\"/>\n";
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const Entry& e = entries[i];
      const double y = by + 4 + row * (i + 0.5);
      const std::string c = escape(e.color);
      if (e.band) {
        o << "<rect x=\"" << px(bx + 6) << "\" y=\"" << px(y - 5) << "\" width=\"20\" height=\"10\" fill=\""
          << c << "\" fill-opacity=\"" << std::max(e.opacity, 0.3) << "\"/>\n";
      }
      if (e.line) {
        o << "<line x1=\"" << px(bx + 6) << "\" y1=\"" << px(y) << "\" x2=\"" << px(bx + 26) << "\" y2=\""
          << px(y) << "\" stroke=\"" << c << "\" stroke-width=\"1.5\""
          << (e.dashed ? " stroke-dasharray=\"6,4\"" : "") << "/>\n";
      }
      if (e.marker) marker(o, e.shape, bx + 16, y, e.color);
      o << "<text x=\"" << px(bx + 30) << "\" y=\"" << px(y + 4) << "\">" << escape(e.label) << "</text>\n";
    }
    o << "</g>\n";
  }
  o << "</svg>\n";
  return o.str();
}

void write_svg(const std::filesystem::path& path, const Figure& figure) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write SVG file " + path.string());
  out << render_svg(figure);
  out.close();
  if (!out) throw std::runtime_error("error while writing SVG file " + path.string());
}

std::string escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace plinth::plot
