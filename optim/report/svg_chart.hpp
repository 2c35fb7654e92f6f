#pragma once
// An x-y chart as inline SVG text for the run report: axes with round ticks
// (linear, or decades on a log axis), lines, markers, bars and vertical
// marks. A line of many samples is drawn from at most the first, lowest,
// highest and last sample of each pixel column, so a chattering force keeps
// its envelope while the page stays small. Each marker may carry a tooltip
// (an SVG <title>, shown by the browser without script) and data-attributes
// that the page's script reads.
#include <string>
#include <utility>
#include <vector>

namespace sptune::report {

struct ChartMarker {
  double x = 0.0, y = 0.0;
  std::string css_class;  // e.g. "point front", "point chosen"
  std::string tooltip;    // plain text
  std::vector<std::pair<std::string, std::string>> data;  // data-<name>="value"
  double radius = 3.5;
  // false: the axes are not fitted to it (a point far off is drawn on the frame).
  bool fits_axes = true;
};

class SvgChart {
 public:
  SvgChart(int width, int height, std::string title);

  void x_axis(std::string label, bool log = false);
  void y_axis(std::string label, bool log = false);
  // Fixes an axis range instead of fitting it to the data.
  void x_range(double lo, double hi);
  void y_range(double lo, double hi);

  void line(const std::vector<double>& x, const std::vector<double>& y, std::string name, int colour);
  void marker(ChartMarker m);
  // Many small points without tooltips: one path, a few bytes per point.
  void dots(const std::vector<double>& x, const std::vector<double>& y, std::string name, int colour);
  // Bars from edges[i] to edges[i + 1] of height heights[i] (a histogram).
  void bars(const std::vector<double>& edges, const std::vector<double>& heights, int colour);
  void vertical_mark(double x, std::string label, std::string css_class);
  void legend_entry(std::string name, std::string css_class);  // for markers

  // The <svg> element; `id` names it in the page (empty: none).
  std::string render(const std::string& id = {}) const;

 private:
  struct Axis {
    std::string label;
    bool log = false;
    bool fixed = false;
    double lo = 0.0, hi = 0.0;
  };
  struct Line {
    std::vector<double> x, y;
    std::string name;
    int colour;
  };
  struct Dots {
    std::vector<double> x, y;
    std::string name;
    int colour;
  };
  struct Bars {
    std::vector<double> edges, heights;
    int colour;
  };
  struct Mark {
    double x;
    std::string label, css_class;
  };
  void fit(Axis& axis, bool horizontal) const;

  int width_, height_;
  std::string title_;
  Axis x_, y_;
  std::vector<Line> lines_;
  std::vector<ChartMarker> markers_;
  std::vector<Dots> dots_;
  std::vector<Bars> bars_;
  std::vector<Mark> marks_;
  std::vector<std::pair<std::string, std::string>> legend_;
};

// Horizontal bars, one group per label with one bar per series (e.g. the
// elasticity of each metric per gain), zero in the middle when values of both
// signs occur.
std::string horizontal_bar_chart(const std::string& title, const std::vector<std::string>& labels,
                                 const std::vector<std::string>& series,
                                 const std::vector<std::vector<double>>& values /* [label][series] */,
                                 const std::string& value_label);

// The colour of series `i` (CSS hex), the same in every chart of a page.
const char* chart_colour(int i);

}  // namespace sptune::report
