// The SVG plotting helper: structure (balanced tags), geometry (log axes, skipped points) and
// escaping. Coordinates are parsed back from the output, so the tests check what a viewer sees.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_helpers.hpp"
#include "plinth/report/svg_plot.hpp"

namespace plinth::plot {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// Checks that every <tag> is closed by a matching </tag> in nesting order (self-closing tags
// excepted) and that there is no stray '<' or '&' in text; returns "" when well formed.
std::string check_balanced(const std::string& svg) {
  std::vector<std::string> stack;
  std::size_t i = 0;
  while (i < svg.size()) {
    const std::size_t lt = svg.find('<', i);
    const std::string text = svg.substr(i, lt == std::string::npos ? std::string::npos : lt - i);
    for (std::size_t a = text.find('&'); a != std::string::npos; a = text.find('&', a + 1)) {
      const std::size_t semi = text.find(';', a);
      const std::string entity = text.substr(a, semi == std::string::npos ? 8 : semi - a + 1);
      if (entity != "&amp;" && entity != "&lt;" && entity != "&gt;" && entity != "&quot;" && entity != "&apos;")
        return "bad entity " + entity;
    }
    if (text.find('>') != std::string::npos) return "stray '>' in text: " + text;
    if (lt == std::string::npos) break;
    const std::size_t gt = svg.find('>', lt);
    if (gt == std::string::npos) return "unterminated tag";
    std::string tag = svg.substr(lt + 1, gt - lt - 1);
    if (tag.find('<') != std::string::npos) return "'<' inside a tag: " + tag;
    // Attribute values must not hold raw '<' or '&' either; quotes must pair.
    if (std::count(tag.begin(), tag.end(), '"') % 2 != 0) return "unpaired quote in " + tag;
    if (tag.empty()) return "empty tag";
    if (tag.front() == '/') {
      const std::string name = tag.substr(1);
      if (stack.empty() || stack.back() != name) return "mismatched </" + name + ">";
      stack.pop_back();
    } else if (tag.back() != '/') {
      stack.push_back(tag.substr(0, tag.find_first_of(" \n\t")));
    }
    i = gt + 1;
  }
  if (!stack.empty()) return "unclosed <" + stack.back() + ">";
  return "";
}

struct Point {
  double x, y;
};

// The point lists of every <polyline>.
std::vector<std::vector<Point>> polylines(const std::string& svg) {
  std::vector<std::vector<Point>> out;
  const std::regex re("<polyline[^>]*points=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it) {
    std::vector<Point> pts;
    std::istringstream in((*it)[1].str());
    std::string pair;
    while (in >> pair) {
      const auto comma = pair.find(',');
      pts.push_back({std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1))});
    }
    out.push_back(pts);
  }
  return out;
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

Figure simple_figure() {
  Figure f;
  f.axes.title = "Test";
  f.axes.x_label = "t [s]";
  f.axes.y_label = "theta [rad]";
  Series s;
  s.label = "a";
  for (int i = 0; i < 7; ++i) s.x.push_back(i), s.y.push_back(std::sin(i));
  f.series.push_back(s);
  return f;
}

TEST(SvgPlot, WellFormedWithOnePolylinePerSeriesAndAllPoints) {
  Figure f = simple_figure();
  Series m;
  m.label = "markers";
  m.line = false;
  m.markers = true;
  m.x = {1, 2, 3};
  m.y = {0.1, 0.2, 0.3};
  m.point_colors = {"red", "", "blue"};
  f.series.push_back(m);
  f.bands.push_back({.x0 = 1.5, .x1 = 2.5, .label = "window"});
  const std::string svg = render_svg(f);
  EXPECT_EQ(check_balanced(svg), "");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_THAT(svg, HasSubstr("</svg>"));
  const auto lines = polylines(svg);
  ASSERT_EQ(lines.size(), 1u);  // the marker-only series draws no line
  EXPECT_EQ(lines[0].size(), 7u);
  EXPECT_EQ(count(svg, "<circle"), 3u + 1u);  // three markers, one legend swatch
  EXPECT_THAT(svg, HasSubstr("fill=\"red\""));
  EXPECT_THAT(svg, HasSubstr("fill=\"blue\""));
  EXPECT_THAT(svg, HasSubstr("class=\"band\""));
  EXPECT_THAT(svg, HasSubstr(">window<"));
  EXPECT_THAT(svg, HasSubstr(">Test<"));
  EXPECT_THAT(svg, HasSubstr("theta [rad]"));
}

TEST(SvgPlot, LinearAxisIsMonotoneAndInsideThePlot) {
  const Figure f = simple_figure();
  const auto pts = polylines(render_svg(f)).at(0);
  for (std::size_t i = 1; i < pts.size(); ++i) EXPECT_GT(pts[i].x, pts[i - 1].x);
  // Screen y grows downwards: sin(1) > sin(0) so point 1 is above point 0.
  EXPECT_LT(pts[1].y, pts[0].y);
  for (const Point& p : pts) {
    EXPECT_GT(p.x, 0.0);
    EXPECT_LT(p.x, f.width);
    EXPECT_GT(p.y, 0.0);
    EXPECT_LT(p.y, f.height);
  }
}

TEST(SvgPlot, LogAxesPutDecadesAtEqualSpacing) {
  Figure f;
  f.axes.log_x = true;
  f.axes.log_y = true;
  Series s;
  s.x = {1, 10, 100};
  s.y = {1e-6, 1e-3, 1.0};
  f.series.push_back(s);
  const std::string svg = render_svg(f);
  EXPECT_EQ(check_balanced(svg), "");
  const auto pts = polylines(svg).at(0);
  ASSERT_EQ(pts.size(), 3u);
  // Coordinates are written with two decimals: equal to 0.02 px.
  EXPECT_NEAR(pts[1].x - pts[0].x, pts[2].x - pts[1].x, 0.02);
  EXPECT_GT(pts[1].x - pts[0].x, 50.0);
  EXPECT_NEAR(pts[0].y - pts[1].y, pts[1].y - pts[2].y, 0.02);
  // Decade ticks: plain 1, 10 and 100 on x (all within 1e-3..1e4); powers of ten on y, which
  // reaches 1e-6 (one notation per axis, so 1 is 10^0 there).
  EXPECT_THAT(svg, HasSubstr("class=\"xtick\""));
  EXPECT_THAT(svg, HasSubstr(">1</text>"));
  EXPECT_THAT(svg, HasSubstr(">10</text>"));
  EXPECT_THAT(svg, HasSubstr(">100</text>"));
  EXPECT_THAT(svg, HasSubstr("10<tspan dy=\"-0.45em\" font-size=\"75%\">-3</tspan>"));
  EXPECT_THAT(svg, HasSubstr(">0</tspan>"));
}

// The labels of one axis ("xtick" or "ytick"), as written.
std::vector<std::string> tick_labels(const std::string& svg, const std::string& axis) {
  std::vector<std::string> out;
  const std::regex re("class=\"" + axis + "\"[^>]*>(.*?)</text>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1].str());
  return out;
}

TEST(SvgPlot, EachAxisUsesOneTickNotation) {
  // The case: a friction axis 0.05..0.5 read "0.05, 10^-1, 0.2".
  Figure f;
  f.axes.log_x = true;
  f.axes.x_min = 0.05;
  f.axes.x_max = 0.5;
  f.series.push_back(Series{"", {0.05, 0.5}, {0.0, 1.0}, "", true, false, {}, false});
  const std::vector<std::string> x = tick_labels(render_svg(f), "xtick");
  EXPECT_EQ(x, (std::vector<std::string>{"0.05", "0.1", "0.2", "0.5"}));
  // A log axis beyond 1e-3..1e4: every label a power of ten, mantissas included.
  f.axes.x_min = 2e-5;
  f.axes.x_max = 1e-4;
  for (const std::string& label : tick_labels(render_svg(f), "xtick")) EXPECT_THAT(label, HasSubstr("10<tspan")) << label;
  // A linear axis of small numbers: all in exponent form, including the origin.
  Figure g;
  g.series.push_back(Series{"", {0.0, 1.0}, {0.0, 4e-4}, "", true, false, {}, false});
  const std::vector<std::string> y = tick_labels(render_svg(g), "ytick");
  ASSERT_GE(y.size(), 3u);
  for (const std::string& label : y) EXPECT_NE(label.find('e'), std::string::npos) << label;  // 0.0e+00 too
}

struct Rect {
  double x, y, w, h;
};

Rect legend_box(const std::string& svg) {
  const std::regex re("<g class=\"legend\">\n<rect x=\"([-0-9.]+)\" y=\"([-0-9.]+)\" width=\"([-0-9.]+)\" height=\"([-0-9.]+)\"");
  std::smatch m;
  if (!std::regex_search(svg, m, re)) return {NAN, NAN, NAN, NAN};
  return {std::stod(m[1]), std::stod(m[2]), std::stod(m[3]), std::stod(m[4])};
}

// Plotted markers (outside the legend group): circle centres.
std::vector<Point> markers(const std::string& svg) {
  const std::string plot = svg.substr(0, svg.find("<g class=\"legend\">"));
  std::vector<Point> out;
  const std::regex re("<circle cx=\"([-0-9.]+)\" cy=\"([-0-9.]+)\"");
  for (auto it = std::sregex_iterator(plot.begin(), plot.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back({std::stod((*it)[1]), std::stod((*it)[2])});
  return out;
}

bool inside(const Rect& r, const Point& p) { return p.x >= r.x && p.x <= r.x + r.w && p.y >= r.y && p.y <= r.y + r.h; }

TEST(SvgPlot, AutomaticLegendCoversNoPointOrLine) {
  // High at both ends (the top corners are taken), low in the middle: the legend must go to a
  // bottom corner. The points of the line, sampled every 0.5 px, and every marker stay clear.
  Figure f;
  Series s;
  s.label = "curve";
  s.markers = true;
  for (int i = 0; i <= 40; ++i) {
    const double x = i / 40.0;
    s.x.push_back(x);
    s.y.push_back(4 * (x - 0.5) * (x - 0.5) + 0.5);
  }
  f.series.push_back(s);
  const std::string svg = render_svg(f);
  const Rect box = legend_box(svg);
  ASSERT_TRUE(std::isfinite(box.x));
  EXPECT_GT(box.y, f.height / 2.0);  // a bottom corner
  for (const Point& p : markers(svg)) EXPECT_FALSE(inside(box, p)) << p.x << "," << p.y;
  for (const auto& line : polylines(svg)) {
    for (std::size_t i = 1; i < line.size(); ++i) {
      for (double t = 0; t <= 1.0; t += 0.01) {
        const Point q{line[i - 1].x + t * (line[i].x - line[i - 1].x), line[i - 1].y + t * (line[i].y - line[i - 1].y)};
        EXPECT_FALSE(inside(box, q)) << q.x << "," << q.y;
      }
    }
  }
}

TEST(SvgPlot, LegendGoesOutsideWhenEveryCornerIsTaken) {
  // A scatter over the whole area: no corner is free, so the legend goes right of the plot
  // and the figure grows by its width.
  Figure f;
  Series s;
  s.label = "scatter";
  s.line = false;
  s.markers = true;
  for (int i = 0; i <= 30; ++i)
    for (int j = 0; j <= 30; ++j) s.x.push_back(i), s.y.push_back(j);
  f.series.push_back(s);
  const std::string svg = render_svg(f);
  const Rect box = legend_box(svg);
  EXPECT_GT(box.x, f.width - 20.0);  // right of the plot area (its right edge is width - 20)
  for (const Point& p : markers(svg)) EXPECT_FALSE(inside(box, p));
  const std::regex w("<svg[^>]* width=\"([0-9.]+)\"");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, w));
  EXPECT_GE(std::stod(m[1]), box.x + box.w);
}

TEST(SvgPlot, FooterAndTriangleMarkersAreDrawn) {
  Figure f = simple_figure();
  f.footer = "plinth 0.1.0 (commit abc), 2026-12-17";
  Series t;
  t.label = "overturned";
  t.line = false;
  t.markers = true;
  t.marker_shape = MarkerShape::TriangleUp;
  t.x = {1, 2};
  t.y = {1, 1};
  f.series.push_back(t);
  const std::string svg = render_svg(f);
  EXPECT_EQ(check_balanced(svg), "");
  EXPECT_THAT(svg, HasSubstr("class=\"footer\""));
  EXPECT_THAT(svg, HasSubstr(">plinth 0.1.0 (commit abc), 2026-12-17<"));
  EXPECT_EQ(count(svg, "<path class=\"marker\""), 3u);  // two points and the legend swatch
  EXPECT_THAT(svg, HasSubstr("height=\"416\""));         // 400 + the footer's 16 px
}

TEST(SvgPlot, NonFinitePointsBreakTheLine) {
  Figure f;
  Series s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  s.x = {0, 1, 2, 3, 4, 5, 6};
  s.y = {0, 1, nan, 3, 4, inf, 6};
  s.markers = true;
  f.series.push_back(s);
  const std::string svg = render_svg(f);
  EXPECT_EQ(check_balanced(svg), "");
  const auto lines = polylines(svg);
  // Segments {0,1} and {3,4}; the lone point 6 is a marker only.
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].size(), 2u);
  EXPECT_EQ(lines[1].size(), 2u);
  EXPECT_EQ(count(svg, "<circle"), 5u);
  EXPECT_THAT(svg, Not(HasSubstr("nan")));
  EXPECT_THAT(svg, Not(HasSubstr("inf")));
}

TEST(SvgPlot, NonPositiveValuesAreSkippedOnLogAxes) {
  Figure f;
  f.axes.log_y = true;
  Series s;
  s.x = {0, 1, 2, 3};
  s.y = {1e-3, 0.0, 1e-2, 1e-1};
  f.series.push_back(s);
  const auto lines = polylines(render_svg(f));
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].size(), 2u);  // {1e-2, 1e-1}; the lone 1e-3 before the zero is no line
}

TEST(SvgPlot, EscapesText) {
  Figure f = simple_figure();
  f.axes.title = "a<b & c>d \"q\"";
  f.series[0].label = "<script>";
  f.series[0].color = "#123456";
  const std::string svg = render_svg(f);
  EXPECT_EQ(check_balanced(svg), "");
  EXPECT_THAT(svg, HasSubstr("a&lt;b &amp; c&gt;d &quot;q&quot;"));
  EXPECT_THAT(svg, HasSubstr("&lt;script&gt;"));
  EXPECT_THAT(svg, Not(HasSubstr("<script>")));
  EXPECT_THAT(svg, HasSubstr("stroke=\"#123456\""));
}

TEST(SvgPlot, ExplicitLimitsAndEmptyFiguresRender) {
  Figure f = simple_figure();
  f.axes.y_min = -2.0;
  f.axes.y_max = 2.0;
  EXPECT_EQ(check_balanced(render_svg(f)), "");
  const Figure empty;
  const std::string svg = render_svg(empty);
  EXPECT_EQ(check_balanced(svg), "");
  EXPECT_EQ(polylines(svg).size(), 0u);
}

TEST(SvgPlot, DefaultPaletteGivesDistinctColoursAndDashedIsDashed) {
  Figure f;
  for (int k = 0; k < 3; ++k) {
    Series s;
    s.x = {0, 1};
    s.y = {double(k), double(k + 1)};
    s.dashed = k == 2;
    f.series.push_back(s);
  }
  const std::string svg = render_svg(f);
  const std::regex re("<polyline[^>]*stroke=\"([^\"]*)\"");
  std::vector<std::string> colors;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it)
    colors.push_back((*it)[1].str());
  ASSERT_EQ(colors.size(), 3u);
  EXPECT_NE(colors[0], colors[1]);
  EXPECT_NE(colors[1], colors[2]);
  EXPECT_EQ(count(svg, "stroke-dasharray"), 1u);
}

// The legend box's top-left corner, parsed from the output.
Point legend_corner(const std::string& svg) {
  const std::regex re("<g class=\"legend\">\n<rect x=\"([-0-9.]+)\" y=\"([-0-9.]+)\"");
  std::smatch m;
  if (!std::regex_search(svg, m, re)) return {NAN, NAN};
  return {std::stod(m[1].str()), std::stod(m[2].str())};
}

TEST(SvgPlot, LegendGoesToTheRequestedCornerOrNowhere) {
  Figure f = simple_figure();
  f.legend = LegendPosition::TopRight;
  const Point top_right = legend_corner(render_svg(f));
  f.legend = LegendPosition::BottomLeft;
  const Point bottom_left = legend_corner(render_svg(f));
  ASSERT_TRUE(std::isfinite(top_right.x) && std::isfinite(bottom_left.x));
  EXPECT_GT(top_right.x, f.width / 2.0);
  EXPECT_LT(top_right.y, f.height / 2.0);
  EXPECT_LT(bottom_left.x, f.width / 2.0);
  EXPECT_GT(bottom_left.y, f.height / 2.0);
  f.legend = LegendPosition::None;
  EXPECT_THAT(render_svg(f), Not(HasSubstr("class=\"legend\"")));
}

TEST(SvgPlot, WriteSvgWritesTheFileAndThrowsWhenItCannot) {
  const auto path = std::filesystem::temp_directory_path() / "plinth_test_svg_plot.svg";
  write_svg(path, simple_figure());
  EXPECT_EQ(plinth::testing::read_file(path), render_svg(simple_figure()));
  std::filesystem::remove(path);
  EXPECT_THROW(write_svg("/nonexistent-dir/x.svg", simple_figure()), std::runtime_error);
}

}  // namespace
}  // namespace plinth::plot
