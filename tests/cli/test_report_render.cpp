// Every report and plot kind rendered in headless Chromium (skipped when /usr/bin/chromium is
// absent): the recommend report (a feasible window, and an object that needs a base plate), the
// calibrate report, the sweep plots, the fragility plot and the motion spectrum plot. In each, no legend box covers a
// plotted point or line and the page logs no error. The check runs in a copy of the page with
// a script appended (the reports themselves carry none).
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"
#include "plinth/report/svg_plot.hpp"

namespace plinth {
namespace {

namespace fs = std::filesystem;
using namespace plinth::testing;

const fs::path kChromium = "/usr/bin/chromium";

// Error listeners first (resource and script errors, console.error), then, after the content,
// the geometry: for every <svg> with a legend, count the plotted markers (circle centres,
// triangle markers) and polyline points (each segment sampled in 20 steps) inside the legend
// box, in the SVG's own coordinates (getBBox), and write the counts onto <body>.
const char* kHeadScript = R"(<script>
window.plinthErrors = 0;
window.addEventListener('error', function () { window.plinthErrors++; }, true);
console.error = function () { window.plinthErrors++; };
</script>)";
const char* kBodyScript = R"(<script>
(function () {
  var overlaps = 0, legends = 0, svgs = document.querySelectorAll('svg');
  svgs.forEach(function (svg) {
    var rect = svg.querySelector('g.legend > rect');
    if (!rect) return;
    legends++;
    var b = rect.getBBox();
    function inside(x, y) { return x >= b.x && x <= b.x + b.width && y >= b.y && y <= b.y + b.height; }
    svg.querySelectorAll('circle, path.marker').forEach(function (m) {
      if (m.closest('g.legend')) return;
      var q = m.getBBox();
      if (inside(q.x + q.width / 2, q.y + q.height / 2)) overlaps++;
    });
    svg.querySelectorAll('polyline').forEach(function (line) {
      var p = line.points;
      for (var i = 1; i < p.numberOfItems; i++) {
        var a = p.getItem(i - 1), c = p.getItem(i);
        for (var t = 0; t <= 1.0001; t += 0.05) {
          if (inside(a.x + t * (c.x - a.x), a.y + t * (c.y - a.y))) { overlaps++; return; }
        }
      }
    });
  });
  document.body.setAttribute('data-svgs', svgs.length);
  document.body.setAttribute('data-legends', legends);
  document.body.setAttribute('data-overlaps', overlaps);
  document.body.setAttribute('data-errors', window.plinthErrors);
})();
</script>)";

struct Rendered {
  int svgs = -1, legends = -1, overlaps = -1, errors = -1;
  std::string dom, log;
};

int attribute(const std::string& dom, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(dom, m, std::regex(name + "=\"([0-9]+)\""))) return -1;
  return std::stoi(m[1]);
}

// Renders `html` (a whole page) with the check appended.
Rendered render(const std::string& html, const TempDir& dir, const std::string& name) {
  std::string page = html;
  const auto head = page.find("</head>");
  if (head != std::string::npos) page.insert(head, kHeadScript);
  const auto body = page.rfind("</body>");
  page.insert(body == std::string::npos ? page.size() : body, kBodyScript);
  const fs::path file = dir.write(name + ".html", page);
  const fs::path profile = dir.path / ("profile_" + name);
  const RunResult c = run_shell(quote(kChromium.string()) +
                                    " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                                    " --disable-background-networking --disable-component-update --disable-sync"
                                    " --enable-logging=stderr --v=0 --user-data-dir=" + quote(profile.string()) +
                                    " --dump-dom " + quote("file://" + file.string()),
                                dir.path);
  Rendered r;
  r.dom = c.out;
  r.log = c.err;
  r.svgs = attribute(c.out, "data-svgs");
  r.legends = attribute(c.out, "data-legends");
  r.overlaps = attribute(c.out, "data-overlaps");
  r.errors = attribute(c.out, "data-errors");
  return r;
}

// A page around SVG files (the sweep and fragility plots are files on their own).
std::string page_of_svgs(const std::vector<fs::path>& files) {
  std::string html = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>plots</title></head><body>\n";
  for (const auto& f : files) html += read_file(f) + "\n";
  return html + "</body></html>\n";
}

void expect_clean(const Rendered& r, int min_svgs, const std::string& what) {
  EXPECT_GE(r.svgs, min_svgs) << what << "\n" << r.log;
  EXPECT_GE(r.legends, 1) << what;
  EXPECT_EQ(r.overlaps, 0) << what << ": a legend box covers a plotted point or line";
  EXPECT_EQ(r.errors, 0) << what << "\n" << r.log;
  // Chromium's own log of the page's console (--enable-logging): no console errors either.
  EXPECT_EQ(r.log.find(":ERROR:CONSOLE"), std::string::npos) << what << "\n" << r.log;
}

const char* kRigidSpec = R"({
  "description": "test block, 20 x 50 cm",
  "object": {"shape": "block", "width": 0.2, "height": 0.5, "mass": 10},
  "criterion": "rigid",
  "clearance": 0.1,
  "motions": [{"type": "harmonic", "acceleration_amplitude": 0.5, "units": "g", "frequency": 2, "duration": 3},
              {"type": "inline", "dt": 0.4, "accel": [0.3, 0.3], "units": "g", "name": "step"}],
  "pad": {"scatter": 0.1},
  "options": {"sensitivity": false, "after_motion": 3, "curve_points": 8}
})";

TEST(ReportRender, TheCheckSeesAnOverlapAndAConsoleError) {
  // Negative control: a legend forced into a corner full of points, and a page that logs an
  // error, must be caught (otherwise the checks below could not fail).
  if (!fs::exists(kChromium)) GTEST_SKIP() << "chromium is not installed";
  TempDir dir;
  plot::Figure f;
  plot::Series s;
  s.label = "scatter";
  s.line = false;
  s.markers = true;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j) s.x.push_back(i), s.y.push_back(j);
  f.series.push_back(s);
  f.legend = plot::LegendPosition::TopLeft;
  const std::string page = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>t</title></head><body>\n" +
                           plot::render_svg(f) + "<script>console.error('broken');</script>\n</body></html>\n";
  const Rendered d = render(page, dir, "control");
  EXPECT_EQ(d.legends, 1) << d.log;
  EXPECT_GT(d.overlaps, 0);
  EXPECT_GE(d.errors, 1);
}

TEST(ReportRender, RecommendReportsFeasibleAndOnAPlate) {
  if (!fs::exists(kChromium)) GTEST_SKIP() << "chromium is not installed";
  TempDir dir;
  // Feasible (rigid criterion), and infeasible under the safeguard criterion (the 0.5 g harmonic
  // is above b/(1.3 h) = 0.31: the answer is a base plate).
  nlohmann::json plate = nlohmann::json::parse(kRigidSpec);
  plate.erase("criterion");
  for (const auto& [name, spec] : {std::pair{std::string("feasible"), nlohmann::json::parse(kRigidSpec)},
                                   std::pair{std::string("plate"), plate}}) {
    const fs::path p = dir.write(name + ".json", spec.dump());
    const fs::path report = dir.path / (name + ".html");
    const RunResult r = run_plinth("recommend " + quote(p.string()) + " --out " + quote((dir.path / "r.json").string()) +
                                       " --report " + quote(report.string()),
                                   dir.path);
    ASSERT_EQ(r.code, 0) << r.err;
    const Rendered d = render(read_file(report), dir, name);
    // Two friction plots and three panels per governing motion.
    expect_clean(d, 5, "recommend " + name);
    EXPECT_NE(d.dom.find("What to do"), std::string::npos);
  }
}

TEST(ReportRender, CalibrateReport) {
  if (!fs::exists(kChromium)) GTEST_SKIP() << "chromium is not installed";
  TempDir dir;
  const fs::path report = dir.path / "cal.html";
  const RunResult r = run_plinth("calibrate " + quote((kSource / "examples/calibrate_seed_cp.json").string()) + " --out " +
                                     quote((dir.path / "c.json").string()) + " --report " + quote(report.string()),
                                 dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  expect_clean(render(read_file(report), dir, "calibrate"), 1, "calibrate");
}

TEST(ReportRender, SweepAndFragilityPlots) {
  if (!fs::exists(kChromium)) GTEST_SKIP() << "chromium is not installed";
  TempDir dir;
  const fs::path plots = dir.path / "plots";
  RunResult r = run_plinth("sweep " + quote((kSource / "examples/sweep_mu_gamma.json").string()) + " --out-csv " +
                               quote((dir.path / "s.csv").string()) + " --plots " + quote(plots.string()),
                           dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<fs::path> svgs;
  for (const auto& e : fs::directory_iterator(plots)) svgs.push_back(e.path());
  std::sort(svgs.begin(), svgs.end());
  ASSERT_FALSE(svgs.empty());
  expect_clean(render(page_of_svgs(svgs), dir, "sweep"), static_cast<int>(svgs.size()), "sweep plots");
  // Each plot names the plinth and the spec that made it.
  for (const auto& f : svgs) EXPECT_NE(read_file(f).find("class=\"footer\""), std::string::npos) << f;

  const fs::path fplots = dir.path / "fplots";
  r = run_plinth("fragility " + quote((kSource / "examples/fragility_default.json").string()) + " --out-json " +
                     quote((dir.path / "f.json").string()) + " --plots " + quote(fplots.string()),
                 dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  expect_clean(render(page_of_svgs({fplots / "fragility.svg"}), dir, "fragility"), 1, "fragility plot");

  // The response spectra of a site-defined set (plinth motion spectrum --svg).
  const fs::path sa = dir.path / "sa.svg";
  r = run_plinth("motion spectrum " + quote((kSource / "examples/recommend_site_floor.json").string()) + " --svg " +
                     quote(sa.string()),
                 dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  expect_clean(render(page_of_svgs({sa}), dir, "spectrum"), 1, "motion spectrum plot");
}

}  // namespace
}  // namespace plinth
