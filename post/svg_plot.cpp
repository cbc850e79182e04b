#include "post/svg_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hbm::post {

namespace {

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

constexpr const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                    "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};

/// At most ~2 points per pixel column: the first, min, max and last of each bucket, in order.
void decimate(const PlotSeries& s, std::size_t columns, std::vector<double>& x, std::vector<double>& y) {
  const std::size_t n = std::min(s.x.size(), s.y.size());
  if (n <= 4 * columns) {
    x.assign(s.x.begin(), s.x.begin() + static_cast<long>(n)),
        y.assign(s.y.begin(), s.y.begin() + static_cast<long>(n));
    return;
  }
  const std::size_t per = n / columns + 1;
  for (std::size_t b = 0; b < n; b += per) {
    const std::size_t e = std::min(n, b + per);
    std::size_t lo = b, hi = b;
    for (std::size_t i = b; i < e; ++i) {
      if (s.y[i] < s.y[lo]) lo = i;
      if (s.y[i] > s.y[hi]) hi = i;
    }
    std::size_t idx[4] = {b, std::min(lo, hi), std::max(lo, hi), e - 1};
    for (int k = 0; k < 4; ++k)
      if (k == 0 || idx[k] != idx[k - 1]) x.push_back(s.x[idx[k]]), y.push_back(s.y[idx[k]]);
  }
}

std::string tick_label(double v, double step) {
  if (std::abs(v) < 1e-12 * step) v = 0;
  return fmt::format("{:g}", std::round(v / step) * step);
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / std::max(target, 1);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  double step = p;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) {
      step = m * p;
      break;
    }
  std::vector<double> t;
  const double k0 = std::ceil(lo / step - 1e-9), k1 = std::floor(hi / step + 1e-9);
  for (double k = k0; k <= k1; ++k) t.push_back(k * step);  // integer multiples: no drift
  return t;
}

std::string render_svg(const PlotSpec& plot) {
  const double W = plot.width, H = plot.height;
  const double ml = 78, mr = 20, mt = 34, mb = 52;  // margins: room for tick labels and axis titles
  const double pw = W - ml - mr, ph = H - mt - mb;
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& s : plot.series)
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
        x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]), y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
  if (!std::isfinite(x0)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (x1 <= x0) x1 = x0 + 1;
  if (y1 <= y0) y0 -= 0.5 * std::max(1.0, std::abs(y0)), y1 += 0.5 * std::max(1.0, std::abs(y1));
  const double pad = 0.05 * (y1 - y0);
  y0 -= pad, y1 += pad;
  auto X = [&](double x) { return ml + (x - x0) / (x1 - x0) * pw; };
  auto Y = [&](double y) { return mt + (y1 - y) / (y1 - y0) * ph; };

  // Legend inside the plot, as wide as its longest label (about 6.6 px a character at 12 px), in
  // the corner that covers no curve point (top right first); when every corner covers some, the
  // y axis is raised so that the curves pass below a top-right legend.
  std::size_t longest = 0;
  for (const auto& s : plot.series) longest = std::max(longest, s.label.size());
  const double lw = std::min(pw - 12, 52 + 6.6 * static_cast<double>(longest)),
               lh = 18.0 * static_cast<double>(plot.series.size()) + 8;
  const double corners[4][2] = {
      {ml + pw - lw - 6, mt + 6}, {ml + 6, mt + 6}, {ml + pw - lw - 6, mt + ph - lh - 6}, {ml + 6, mt + ph - lh - 6}};
  std::size_t corner = 0;
  if (!plot.series.empty()) {
    std::size_t best_count = std::numeric_limits<std::size_t>::max();
    for (std::size_t k = 0; k < 4 && best_count > 0; ++k) {
      std::size_t count = 0;
      for (const auto& s : plot.series)
        for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
          const double px = X(s.x[i]), py = Y(s.y[i]);
          count += px >= corners[k][0] && px <= corners[k][0] + lw && py >= corners[k][1] && py <= corners[k][1] + lh;
        }
      if (count < best_count) corner = k, best_count = count;
    }
    if (best_count > 0) {
      const double f = (lh + 12) / ph;
      if (f < 0.6) y1 += f / (1 - f) * (y1 - y0);
      corner = 0;
    }
  }

  std::string o = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"{0}\" height=\"{1}\" fill=\"white\"/>\n",
      W, H);
  o += fmt::format("<text x=\"{}\" y=\"20\" text-anchor=\"middle\" font-size=\"14\" font-weight=\"bold\">{}</text>\n",
                   ml + pw / 2, escape(plot.title));
  // grid and ticks
  const auto xt = nice_ticks(x0, x1), yt = nice_ticks(y0, y1);
  const double xs = xt.size() > 1 ? xt[1] - xt[0] : 1, ys = yt.size() > 1 ? yt[1] - yt[0] : 1;
  for (double v : xt) {
    o += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\" stroke=\"#e0e0e0\"/>\n", X(v),
                     mt, mt + ph);
    o += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\">{}</text>\n", X(v), mt + ph + 16,
                     tick_label(v, xs));
  }
  for (double v : yt) {
    o += fmt::format("<line x1=\"{1:.2f}\" y1=\"{0:.2f}\" x2=\"{2:.2f}\" y2=\"{0:.2f}\" stroke=\"#e0e0e0\"/>\n", Y(v),
                     ml, ml + pw);
    o += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"end\">{}</text>\n", ml - 6, Y(v) + 4,
                     tick_label(v, ys));
  }
  o += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>\n", ml, mt, pw,
                   ph);
  o += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", ml + pw / 2, H - 12,
                   escape(plot.x_label));
  o += fmt::format("<text transform=\"translate(16 {}) rotate(-90)\" text-anchor=\"middle\">{}</text>\n", mt + ph / 2,
                   escape(plot.y_label));
  // curves, clipped to the plot area
  o += fmt::format(
      "<clipPath id=\"clip-{0}\"><rect x=\"{1}\" y=\"{2}\" width=\"{3}\" height=\"{4}\"/></clipPath>\n"
      "<g clip-path=\"url(#clip-{0})\">\n",
      escape(plot.id), ml, mt, pw, ph);
  std::size_t run_index = 0;
  std::vector<std::string> legend_style;
  for (const auto& s : plot.series) {
    std::string style;
    if (s.style == PlotSeries::Style::line)
      style = fmt::format("stroke=\"{}\" stroke-width=\"1.6\"", kColours[run_index++ % std::size(kColours)]);
    else if (s.style == PlotSeries::Style::test)
      style = "stroke=\"black\" stroke-width=\"1.6\" stroke-dasharray=\"6 3\"";
    else
      style = "stroke=\"#888888\" stroke-width=\"1.2\" stroke-dasharray=\"2 3\"";
    legend_style.push_back(style);
    std::vector<double> x, y;
    decimate(s, static_cast<std::size_t>(pw), x, y);
    std::string pts;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (std::isfinite(x[i]) && std::isfinite(y[i])) pts += fmt::format("{:.2f},{:.2f} ", X(x[i]), Y(y[i]));
    o += fmt::format("<polyline fill=\"none\" {} points=\"{}\"/>\n", style, pts);
  }
  for (double m : plot.markers)
    if (std::isfinite(m))
      o += fmt::format(
          "<line x1=\"{0:.2f}\" y1=\"{1}\" x2=\"{0:.2f}\" y2=\"{2}\" stroke=\"#2ca02c\" "
          "stroke-dasharray=\"4 4\"/>\n",
          X(m), mt, mt + ph);
  o += "</g>\n";
  if (!plot.series.empty()) {
    const double lx = corners[corner][0], ly = corners[corner][1];
    o += fmt::format(
        "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"white\" fill-opacity=\"0.85\" "
        "stroke=\"#999999\"/>\n",
        lx, ly, lw, lh);
    for (std::size_t i = 0; i < plot.series.size(); ++i) {
      const double yy = ly + 16 + 18.0 * static_cast<double>(i);
      o += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" {}/>\n", lx + 8, yy - 4, lx + 36, yy - 4,
                       legend_style[i]);
      o += fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", lx + 42, yy, escape(plot.series[i].label));
    }
  }
  o += "</svg>\n";
  return o;
}

}  // namespace hbm::post
