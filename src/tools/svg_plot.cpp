#include "tools/svg_plot.h"

#include "core/atomic_file.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>

#include "core/error.h"
#include "tools/discrepancy.h"

namespace pathlab {

namespace {

std::string escapeXml(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string svgHeader(double width, double height) {
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{0:.0f}\" "
      "height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"sans-serif\">\n"
      "<rect x=\"0\" y=\"0\" width=\"{0:.0f}\" height=\"{1:.0f}\" fill=\"white\"/>\n",
      width, height);
}

std::string text(double x, double y, const std::string& s, const char* anchor = "middle",
                 int fontSize = 12, const std::string& extra = "") {
  return fmt::format(
      "<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"{}\" text-anchor=\"{}\"{}>{}</text>\n", x, y,
      fontSize, anchor, extra, escapeXml(s));
}

std::string line(double x0, double y0, double x1, double y1, const std::string& style) {
  return fmt::format("<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" {}/>\n", x0, y0,
                     x1, y1, style);
}

// Distinguishable on white and in greyscale order (Okabe-Ito palette).
const char* seriesColor(size_t i) {
  static const char* colors[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                 "#E69F00", "#56B4E9", "#000000", "#F0E442"};
  return colors[i % 8];
}

// A short label for a tick value: 1, 20, 0.005, 1e-04 ...
std::string tickLabel(double v) {
  double a = std::abs(v);
  if (a >= 1e-3 && a < 1e5) return fmt::format("{:g}", v);
  return fmt::format("{:.0e}", v);
}

// Tick positions (in log10 units) for a log axis spanning [lo, hi] (log10 units).
std::vector<double> decadeTicks(double lo, double hi) {
  // Under about a decade every 1..9 multiple, up to 2.5 decades 1-2-5, beyond that decades:
  // enough labels to read values off, never crowded.
  static const std::vector<double> all = {1, 2, 3, 4, 5, 6, 7, 8, 9}, some = {1, 2, 5}, one = {1};
  const std::vector<double>& mantissas = hi - lo < 1.2 ? all : hi - lo < 2.5 ? some : one;
  std::vector<double> ticks;
  for (int e = int(std::floor(lo)); e <= int(std::ceil(hi)); ++e)
    for (double m : mantissas) {
      double t = e + std::log10(m);
      if (t >= lo - 1e-9 && t <= hi + 1e-9) ticks.push_back(t);
    }
  return ticks;
}

}  // namespace

GridCells scatterGridCells(size_t n) {
  GridCells g;
  if (n == 0) return g;
  if ((n & (n - 1)) == 0) {
    int m = 0;
    while ((size_t(1) << m) < n) ++m;
    g.x = 1 << ((m + 1) / 2);
    g.y = 1 << (m / 2);
  } else {
    g.x = g.y = std::max(1, int(std::lround(std::sqrt(double(n)))));
  }
  if (g.x > 128 || g.y > 128) g = {};
  return g;
}

std::string scatterPlotSvg(const std::vector<float>& xy, const ScatterPlotOptions& o) {
  const size_t n = xy.size() / 2;
  const double s = o.size, left = 20, top = o.title.empty() ? 20 : 40;
  const double width = s + 2 * left, height = s + top + 20;
  GridCells g = o.gridX > 0 && o.gridY > 0 ? GridCells{o.gridX, o.gridY} : scatterGridCells(n);
  double r = o.dotRadius > 0
                 ? o.dotRadius
                 : std::clamp(0.3 * s / std::sqrt(double(std::max<size_t>(n, 1))), 0.7, 4.0);

  std::string svg = svgHeader(width, height);
  if (!o.title.empty()) svg += text(width / 2, 26, o.title, "middle", 15);
  svg += "<g stroke=\"#c8c8c8\" stroke-width=\"0.6\">\n";
  for (int i = 1; i < g.x; ++i) {
    double x = left + s * i / g.x;
    svg += line(x, top, x, top + s, "");
  }
  for (int j = 1; j < g.y; ++j) {
    double y = top + s * j / g.y;
    svg += line(left, y, left + s, y, "");
  }
  svg += "</g>\n";
  svg += fmt::format(
      "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" "
      "stroke=\"black\" stroke-width=\"1\"/>\n",
      left, top, s, s);
  svg += "<g fill=\"#1a1a1a\">\n";
  for (size_t i = 0; i < n; ++i)
    svg += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\"/>\n", left + s * xy[2 * i],
                       top + s * (1.0 - xy[2 * i + 1]), r);
  svg += "</g>\n</svg>\n";
  return svg;
}

std::string logLogPlotSvg(const std::vector<LogLogSeries>& series, const LogLogPlotOptions& o) {
  const double left = 72, right = 200, top = o.title.empty() ? 20 : 40, bottom = 56;
  const double pw = o.width - left - right, ph = o.height - top - bottom;

  // Data range in log10 units over every positive value.
  double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
  std::set<double> xValues;
  for (const auto& s : series)
    for (size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!(s.x[i] > 0) || !(s.y[i] > 0)) continue;
      double lx = std::log10(s.x[i]), ly = std::log10(s.y[i]);
      xlo = std::min(xlo, lx), xhi = std::max(xhi, lx);
      ylo = std::min(ylo, ly), yhi = std::max(yhi, ly);
      xValues.insert(s.x[i]);
    }
  if (xValues.empty()) xlo = 0, xhi = 1, ylo = 0, yhi = 1;
  if (xhi - xlo < 1e-9) xlo -= 0.5, xhi += 0.5;
  if (yhi - ylo < 1e-9) ylo -= 0.5, yhi += 0.5;
  const double xpad = 0.04 * (xhi - xlo), ypad = 0.06 * (yhi - ylo);
  xlo -= xpad, xhi += xpad, ylo -= ypad, yhi += ypad;
  auto px = [&](double lx) { return left + pw * (lx - xlo) / (xhi - xlo); };
  auto py = [&](double ly) { return top + ph * (1 - (ly - ylo) / (yhi - ylo)); };

  std::string svg = svgHeader(o.width, o.height);
  if (!o.title.empty()) svg += text(left + pw / 2, 26, o.title, "middle", 15);

  // Ticks: grid line, tick mark and label.
  // Ticks at the data's x values when they are few and whole numbers (spp counts: 1, 4, 16 ...);
  // measured x values (render times) get decade ticks, which read as numbers.
  std::vector<double> xt;
  const bool wholeX = std::all_of(xValues.begin(), xValues.end(),
                                  [](double v) { return v == std::round(v); });
  if (!xValues.empty() && xValues.size() <= 12 && wholeX)
    for (double v : xValues) xt.push_back(std::log10(v));
  else
    xt = decadeTicks(xlo, xhi);
  std::vector<double> yt = decadeTicks(ylo, yhi);
  svg += "<g stroke=\"#e0e0e0\" stroke-width=\"0.8\">\n";
  for (double t : xt) svg += line(px(t), top, px(t), top + ph, "");
  for (double t : yt) svg += line(left, py(t), left + pw, py(t), "");
  svg += "</g>\n<g stroke=\"black\" stroke-width=\"1\">\n";
  for (double t : xt) svg += line(px(t), top + ph, px(t), top + ph + 5, "");
  for (double t : yt) svg += line(left - 5, py(t), left, py(t), "");
  svg += "</g>\n";
  double lastLabelX = -1e9;  // labels closer than 36 px to the previous one are left out
  for (double t : xt) {
    if (px(t) - lastLabelX < 36) continue;
    svg += text(px(t), top + ph + 18, tickLabel(std::pow(10.0, t)), "middle", 11);
    lastLabelX = px(t);
  }
  for (double t : yt) {
    // With 1..9 ticks only 1, 2, 3, 5 are labelled: the others are too close together at the top
    // of a decade to carry a label.
    int mantissa = int(std::lround(std::pow(10.0, t - std::floor(t + 1e-9))));
    if (yt.size() > 8 && mantissa != 1 && mantissa != 2 && mantissa != 3 && mantissa != 5) continue;
    svg += text(left - 8, py(t) + 4, tickLabel(std::pow(10.0, t)), "end", 11);
  }
  svg += fmt::format(
      "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" "
      "stroke=\"black\" stroke-width=\"1\"/>\n",
      left, top, pw, ph);
  svg += text(left + pw / 2, o.height - 14, o.xLabel, "middle", 13);
  svg += text(18, top + ph / 2, o.yLabel, "middle", 13,
              fmt::format(" transform=\"rotate(-90 18 {:.1f})\"", top + ph / 2));
  svg += fmt::format(
      "<defs><clipPath id=\"plotarea\"><rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" "
      "height=\"{:.1f}\"/></clipPath></defs>\n",
      left, top, pw, ph);

  for (size_t si = 0; si < series.size(); ++si) {
    const LogLogSeries& s = series[si];
    const char* color = seriesColor(si);
    std::vector<double> fx, fy;
    std::string points;
    for (size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!(s.x[i] > 0) || !(s.y[i] > 0)) continue;
      fx.push_back(s.x[i]);
      fy.push_back(s.y[i]);
      points += fmt::format("{:.2f},{:.2f} ", px(std::log10(s.x[i])), py(std::log10(s.y[i])));
    }
    svg += fmt::format(
        "<g clip-path=\"url(#plotarea)\">\n<polyline points=\"{}\" fill=\"none\" "
        "stroke=\"{}\" stroke-width=\"1.8\"/>\n",
        points, color);
    for (size_t i = 0; i < fx.size(); ++i)
      svg += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"6\" height=\"6\" fill=\"{}\"/>\n",
                         px(std::log10(fx[i])) - 3, py(std::log10(fy[i])) - 3, color);
    std::string legend = s.name;
    std::set<double> distinct(fx.begin(), fx.end());
    if (o.fitSlopes && distinct.size() >= 2) {
      LogLogFit f = fitLogLog(fx, fy);
      double x0 = *distinct.begin(), x1 = *distinct.rbegin();
      auto fitY = [&](double x) {
        return std::log10(std::exp(f.intercept) * std::pow(x, f.slope));
      };
      svg += line(px(std::log10(x0)), py(fitY(x0)), px(std::log10(x1)), py(fitY(x1)),
                  fmt::format("stroke=\"{}\" stroke-width=\"1\" stroke-dasharray=\"5,4\"", color));
      legend += fmt::format("  slope {:.2f}", f.slope);
    }
    svg += "</g>\n";
    double ly = top + 14 + 20 * double(si);
    svg += line(left + pw + 14, ly - 4, left + pw + 38, ly - 4,
                fmt::format("stroke=\"{}\" stroke-width=\"2.5\"", color));
    svg += text(left + pw + 44, ly, legend, "start", 12);
  }
  svg += "</svg>\n";
  return svg;
}

void writeTextFileAtomic(const std::string& path, const std::string& contents) {
  writeFileAtomic(path, contents);
}

}  // namespace pathlab
