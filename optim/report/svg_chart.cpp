#include "optim/report/svg_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "optim/report/html_text.hpp"

namespace sptune::report {

namespace {

constexpr int kLeft = 78, kRight = 16, kTop = 30, kBottom = 46, kLegendWidth = 150;

const char* const kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2"};

std::string fmt(double v) {  // a pixel coordinate
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

double to_axis(double v, bool log) { return log ? std::log10(v) : v; }
bool usable(double v, bool log) { return std::isfinite(v) && (!log || v > 0.0); }

// Round ticks inside [lo, hi] (axis units: log10 on a log axis).
std::vector<double> ticks(double lo, double hi, bool log) {
  std::vector<double> t;
  if (log) {
    const double first = std::ceil(lo - 1e-9), last = std::floor(hi + 1e-9);
    const double step = std::max(1.0, std::ceil((last - first + 1) / 7.0));
    for (double d = first; d <= last + 1e-9; d += step) t.push_back(d);
    if (t.size() < 3) {  // less than a few decades: 1, 2, 5 of each
      t.clear();
      for (double d = std::floor(lo); d <= hi; d += 1.0)
        for (double m : {1.0, 2.0, 5.0}) {
          const double v = d + std::log10(m);
          if (v >= lo - 1e-9 && v <= hi + 1e-9) t.push_back(v);
        }
    }
    return t;
  }
  const double span = hi - lo;
  if (!(span > 0)) return {lo};
  const double raw = span / 6.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  for (double v = std::ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) t.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  return t;
}

// The <svg> element's opening and the chart's title, centred over [x0, x1].
std::string svg_open(int width, int height, const std::string& title, const std::string& id, double x0, double x1) {
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"chart\"";
  if (!id.empty()) s += " id=\"" + escape(id) + "\"";
  s += " viewBox=\"0 0 " + std::to_string(width) + " " + std::to_string(height) + "\" width=\"" + std::to_string(width) +
       "\" height=\"" + std::to_string(height) + "\" role=\"img\" aria-label=\"" + escape(title) + "\">\n";
  return s + "<text class=\"title\" x=\"" + fmt((x0 + x1) / 2) + "\" y=\"18\" text-anchor=\"middle\">" + escape(title) +
         "</text>\n";
}

std::string tick_label(double v, bool log) { return log ? number(std::pow(10.0, v), 6) : number(v, 4); }

}  // namespace

const char* chart_colour(int i) { return kPalette[static_cast<std::size_t>(i) % (sizeof kPalette / sizeof *kPalette)]; }

SvgChart::SvgChart(int width, int height, std::string title) : width_(width), height_(height), title_(std::move(title)) {}

void SvgChart::x_axis(std::string label, bool log) {
  x_.label = std::move(label);
  x_.log = log;
}
void SvgChart::y_axis(std::string label, bool log) {
  y_.label = std::move(label);
  y_.log = log;
}
void SvgChart::x_range(double lo, double hi) { x_.fixed = true, x_.lo = lo, x_.hi = hi; }
void SvgChart::y_range(double lo, double hi) { y_.fixed = true, y_.lo = lo, y_.hi = hi; }

void SvgChart::line(const std::vector<double>& x, const std::vector<double>& y, std::string name, int colour) {
  lines_.push_back({x, y, std::move(name), colour});
}
void SvgChart::marker(ChartMarker m) { markers_.push_back(std::move(m)); }
void SvgChart::dots(const std::vector<double>& x, const std::vector<double>& y, std::string name, int colour) {
  dots_.push_back({x, y, std::move(name), colour});
}
void SvgChart::bars(const std::vector<double>& edges, const std::vector<double>& heights, int colour) {
  bars_.push_back({edges, heights, colour});
}
void SvgChart::vertical_mark(double x, std::string label, std::string css_class) {
  marks_.push_back({x, std::move(label), std::move(css_class)});
}
void SvgChart::legend_entry(std::string name, std::string css_class) { legend_.emplace_back(std::move(name), std::move(css_class)); }

void SvgChart::fit(Axis& a, bool horizontal) const {
  if (a.fixed) {
    a.lo = to_axis(a.lo, a.log), a.hi = to_axis(a.hi, a.log);
    return;
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  const auto take = [&](double v) {
    if (!usable(v, a.log)) return;
    lo = std::min(lo, to_axis(v, a.log));
    hi = std::max(hi, to_axis(v, a.log));
  };
  for (const Line& l : lines_)
    for (double v : horizontal ? l.x : l.y) take(v);
  for (const ChartMarker& m : markers_)
    if (m.fits_axes) take(horizontal ? m.x : m.y);
  for (const Dots& d : dots_)
    for (double v : horizontal ? d.x : d.y) take(v);
  for (const Bars& b : bars_) {
    if (horizontal) {
      for (double v : b.edges) take(v);
    } else {
      take(0.0);
      for (double v : b.heights) take(v);
    }
  }
  if (horizontal)
    for (const Mark& m : marks_) take(m.x);
  if (!std::isfinite(lo)) lo = 0.0, hi = 1.0;
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(lo))) {
    const double pad = a.log ? 0.5 : std::max(std::abs(lo) * 0.1, 1e-12);
    lo -= pad, hi += pad;
  }
  const double pad = 0.04 * (hi - lo);
  // Bars stand on zero; a histogram's counts start at the axis.
  const bool from_zero = !horizontal && !bars_.empty() && lo == 0.0;
  a.lo = from_zero ? 0.0 : lo - pad;
  a.hi = hi + pad;
}

std::string SvgChart::render(const std::string& id) const {
  Axis xa = x_, ya = y_;
  fit(xa, true);
  fit(ya, false);
  const int right = kRight + (legend_.empty() && lines_.size() < 2 && dots_.empty() ? 0 : kLegendWidth);
  const double x0 = kLeft, x1 = width_ - right, y0 = height_ - kBottom, y1 = kTop;
  const auto px = [&](double v) {
    const double p = x0 + (to_axis(v, xa.log) - xa.lo) / (xa.hi - xa.lo) * (x1 - x0);
    return std::clamp(p, x0 - 2.0, x1 + 2.0);  // a fixed range clips at the frame
  };
  const auto outside = [&](double x, double y) {
    const double tx = to_axis(x, xa.log), ty = to_axis(y, ya.log);
    return tx < xa.lo || tx > xa.hi || ty < ya.lo || ty > ya.hi;
  };
  const auto py = [&](double v) {
    const double p = y0 - (to_axis(v, ya.log) - ya.lo) / (ya.hi - ya.lo) * (y0 - y1);
    return std::clamp(p, y1 - 2.0, y0 + 2.0);  // a fixed range clips at the frame
  };

  std::string s = svg_open(width_, height_, title_, id, x0, x1);
  s += "<rect class=\"frame\" x=\"" + fmt(x0) + "\" y=\"" + fmt(y1) + "\" width=\"" + fmt(x1 - x0) + "\" height=\"" +
       fmt(y0 - y1) + "\"/>\n";
  // Grid and tick labels.
  for (double t : ticks(xa.lo, xa.hi, xa.log)) {
    const double p = x0 + (t - xa.lo) / (xa.hi - xa.lo) * (x1 - x0);
    s += "<line class=\"grid\" x1=\"" + fmt(p) + "\" y1=\"" + fmt(y1) + "\" x2=\"" + fmt(p) + "\" y2=\"" + fmt(y0) + "\"/>";
    s += "<text class=\"tick\" x=\"" + fmt(p) + "\" y=\"" + fmt(y0 + 15) + "\" text-anchor=\"middle\">" +
         tick_label(t, xa.log) + "</text>\n";
  }
  for (double t : ticks(ya.lo, ya.hi, ya.log)) {
    const double p = y0 - (t - ya.lo) / (ya.hi - ya.lo) * (y0 - y1);
    s += "<line class=\"grid\" x1=\"" + fmt(x0) + "\" y1=\"" + fmt(p) + "\" x2=\"" + fmt(x1) + "\" y2=\"" + fmt(p) + "\"/>";
    s += "<text class=\"tick\" x=\"" + fmt(x0 - 5) + "\" y=\"" + fmt(p + 4) + "\" text-anchor=\"end\">" +
         tick_label(t, ya.log) + "</text>\n";
  }
  s += "<text class=\"label\" x=\"" + fmt((x0 + x1) / 2) + "\" y=\"" + fmt(height_ - 8.0) + "\" text-anchor=\"middle\">" +
       escape(x_.label) + (xa.log ? " (log)" : "") + "</text>\n";
  s += "<text class=\"label\" transform=\"translate(14," + fmt((y0 + y1) / 2) + ") rotate(-90)\" text-anchor=\"middle\">" +
       escape(y_.label) + (ya.log ? " (log)" : "") + "</text>\n";

  for (const Bars& b : bars_)
    for (std::size_t i = 0; i + 1 < b.edges.size() && i < b.heights.size(); ++i) {
      if (!(b.heights[i] > 0)) continue;
      const double l = px(b.edges[i]), r = px(b.edges[i + 1]), top = py(b.heights[i]), base = py(ya.log ? 1.0 : 0.0);
      s += "<rect class=\"bar\" fill=\"" + std::string(chart_colour(b.colour)) + "\" x=\"" + fmt(l) + "\" y=\"" + fmt(top) +
           "\" width=\"" + fmt(std::max(0.5, r - l - 0.5)) + "\" height=\"" + fmt(std::max(0.0, base - top)) + "\"><title>" +
           number(b.edges[i]) + " to " + number(b.edges[i + 1]) + ": " + number(b.heights[i]) + "</title></rect>\n";
    }

  for (const Line& l : lines_) {
    std::string d;
    bool pen_down = false;
    // Per pixel column: the first, lowest, highest and last sample, in order.
    long column = std::numeric_limits<long>::min();
    std::vector<std::size_t> bucket;
    const auto flush = [&] {
      if (bucket.empty()) return;
      std::size_t lo = bucket.front(), hi = bucket.front();
      for (std::size_t i : bucket) {
        if (l.y[i] < l.y[lo]) lo = i;
        if (l.y[i] > l.y[hi]) hi = i;
      }
      std::vector<std::size_t> keep = {bucket.front(), lo, hi, bucket.back()};
      std::sort(keep.begin(), keep.end());
      keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
      for (std::size_t i : keep) {
        d += pen_down ? 'L' : 'M';
        d += fmt(px(l.x[i]));
        d += ',';
        d += fmt(py(l.y[i]));
        pen_down = true;
      }
      bucket.clear();
    };
    const std::size_t n = std::min(l.x.size(), l.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (!usable(l.x[i], xa.log) || !usable(l.y[i], ya.log)) {
        flush();
        pen_down = false;  // a gap, not a line across it
        continue;
      }
      const long c = std::lround(px(l.x[i]));
      if (c != column) flush(), column = c;
      bucket.push_back(i);
    }
    flush();
    s += "<path class=\"series\" stroke=\"" + std::string(chart_colour(l.colour)) + "\" d=\"" + d + "\"><title>" +
         escape(l.name) + "</title></path>\n";
  }

  for (const Mark& m : marks_) {
    if (!usable(m.x, xa.log)) continue;
    const double p = px(m.x);
    s += "<line class=\"mark " + escape(m.css_class) + "\" x1=\"" + fmt(p) + "\" y1=\"" + fmt(y1) + "\" x2=\"" + fmt(p) +
         "\" y2=\"" + fmt(y0) + "\"/><text class=\"mark-label " + escape(m.css_class) + "\" x=\"" + fmt(p + 3) + "\" y=\"" +
         fmt(y1 + 12) + "\">" + escape(m.label) + "</text>\n";
  }

  for (const Dots& d : dots_) {
    std::string path;
    for (std::size_t i = 0; i < d.x.size() && i < d.y.size(); ++i)
      if (usable(d.x[i], xa.log) && usable(d.y[i], ya.log)) path += "M" + fmt(px(d.x[i])) + "," + fmt(py(d.y[i])) + "h0";
    s += "<path class=\"dots\" stroke=\"" + std::string(chart_colour(d.colour)) + "\" d=\"" + path + "\"><title>" +
         escape(d.name) + "</title></path>\n";
  }

  for (const ChartMarker& m : markers_) {
    if (!usable(m.x, xa.log) || !usable(m.y, ya.log)) continue;
    const bool off = outside(m.x, m.y);
    s += "<circle class=\"" + escape(m.css_class) + (off ? " offscale" : "") + "\" cx=\"" + fmt(px(m.x)) + "\" cy=\"" + fmt(py(m.y)) + "\" r=\"" +
         fmt(m.radius) + "\"";
    for (const auto& [k, v] : m.data) s += " data-" + k + "=\"" + escape(v) + "\"";
    s += ">";
    if (!m.tooltip.empty())
      s += "<title>" + escape(m.tooltip) + (off ? "\n(outside the axes: drawn at their edge)" : "") + "</title>";
    s += "</circle>\n";
  }

  // Legend: the lines, then the marker kinds.
  double ly = y1 + 10;
  const double lx = x1 + 12;
  if (lines_.size() >= 2)
    for (const Line& l : lines_) {
      s += "<line class=\"legend-line\" stroke=\"" + std::string(chart_colour(l.colour)) + "\" x1=\"" + fmt(lx) + "\" y1=\"" +
           fmt(ly) + "\" x2=\"" + fmt(lx + 18) + "\" y2=\"" + fmt(ly) + "\"/><text class=\"legend\" x=\"" + fmt(lx + 24) +
           "\" y=\"" + fmt(ly + 4) + "\">" + escape(l.name) + "</text>\n";
      ly += 16;
    }
  for (const Dots& d : dots_) {
    s += "<path class=\"dots\" stroke=\"" + std::string(chart_colour(d.colour)) + "\" d=\"M" + fmt(lx + 9) + "," + fmt(ly) +
         "h0\"/><text class=\"legend\" x=\"" + fmt(lx + 24) + "\" y=\"" + fmt(ly + 4) + "\">" + escape(d.name) + "</text>\n";
    ly += 16;
  }
  for (const auto& [name, css] : legend_) {
    s += "<circle class=\"legend-mark " + escape(css) + "\" cx=\"" + fmt(lx + 9) + "\" cy=\"" + fmt(ly) + "\" r=\"4\"/><text class=\"legend\" x=\"" +
         fmt(lx + 24) + "\" y=\"" + fmt(ly + 4) + "\">" + escape(name) + "</text>\n";
    ly += 16;
  }
  s += "</svg>\n";
  return s;
}

std::string horizontal_bar_chart(const std::string& title, const std::vector<std::string>& labels,
                                 const std::vector<std::string>& series, const std::vector<std::vector<double>>& values,
                                 const std::string& value_label) {
  const int bar = 9, group_gap = 8, left = 130, right = 230, top = 30, bottom = 40, width = 820;
  const int group = static_cast<int>(series.size()) * bar + group_gap;
  const int height = top + bottom + std::max(1, static_cast<int>(labels.size())) * group;
  double lo = 0.0, hi = 0.0;
  for (const auto& row : values)
    for (double v : row)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (hi - lo <= 0) hi = 1.0;
  const double pad = 0.05 * (hi - lo);
  lo = lo < 0 ? lo - pad : 0.0;
  hi = hi > 0 ? hi + pad : 0.0;
  const double x0 = left, x1 = width - right;
  const auto px = [&](double v) { return x0 + (v - lo) / (hi - lo) * (x1 - x0); };
  std::string s = svg_open(width, height, title, {}, x0, x1);
  for (double t : ticks(lo, hi, false)) {
    s += "<line class=\"grid\" x1=\"" + fmt(px(t)) + "\" y1=\"" + std::to_string(top) + "\" x2=\"" + fmt(px(t)) + "\" y2=\"" +
         std::to_string(height - bottom) + "\"/><text class=\"tick\" x=\"" + fmt(px(t)) + "\" y=\"" +
         std::to_string(height - bottom + 15) + "\" text-anchor=\"middle\">" + number(t) + "</text>\n";
  }
  s += "<line class=\"axis\" x1=\"" + fmt(px(0)) + "\" y1=\"" + std::to_string(top) + "\" x2=\"" + fmt(px(0)) + "\" y2=\"" +
       std::to_string(height - bottom) + "\"/>\n";
  s += "<text class=\"label\" x=\"" + fmt((x0 + x1) / 2) + "\" y=\"" + std::to_string(height - 8) +
       "\" text-anchor=\"middle\">" + escape(value_label) + "</text>\n";
  for (std::size_t g = 0; g < labels.size(); ++g) {
    const int gy = top + static_cast<int>(g) * group + group_gap / 2;
    s += "<text class=\"tick\" x=\"" + std::to_string(left - 6) + "\" y=\"" +
         std::to_string(gy + static_cast<int>(series.size()) * bar / 2 + 4) + "\" text-anchor=\"end\">" + escape(labels[g]) +
         "</text>\n";
    for (std::size_t k = 0; k < series.size() && g < values.size() && k < values[g].size(); ++k) {
      const double v = std::isfinite(values[g][k]) ? values[g][k] : 0.0;
      const double a = px(std::min(0.0, v)), b = px(std::max(0.0, v));
      s += "<rect class=\"bar\" fill=\"" + std::string(chart_colour(static_cast<int>(k))) + "\" x=\"" + fmt(a) + "\" y=\"" +
           std::to_string(gy + static_cast<int>(k) * bar) + "\" width=\"" + fmt(std::max(0.5, b - a)) + "\" height=\"" +
           std::to_string(bar - 1) + "\"><title>" + escape(labels[g] + ", " + series[k] + ": " + number(values[g][k])) +
           "</title></rect>\n";
    }
  }
  for (std::size_t k = 0; k < series.size(); ++k) {
    const int ly = top + 10 + static_cast<int>(k) * 16;
    s += "<rect fill=\"" + std::string(chart_colour(static_cast<int>(k))) + "\" x=\"" + fmt(x1 + 12) + "\" y=\"" +
         std::to_string(ly - 6) + "\" width=\"14\" height=\"9\"/><text class=\"legend\" x=\"" + fmt(x1 + 32) + "\" y=\"" +
         std::to_string(ly + 3) + "\">" + escape(series[k]) + "</text>\n";
  }
  s += "</svg>\n";
  return s;
}

}  // namespace sptune::report
