#pragma once
// A small SVG line-plot writer for hbm post: axes with 1-2-5 ticks, axis labels
// with units, a legend; run curves solid, test curves dashed black, corridor
// bounds dashed grey.

#include <string>
#include <vector>

namespace hbm::post {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;
  enum class Style { line, test, corridor } style = Style::line;
};

struct PlotSpec {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  std::vector<double> markers;  ///< x positions marked by thin vertical lines (e.g. a HIC window)
  int width = 720, height = 420;
  std::string id = "plot";  ///< unique within a page (names the clip path)
};

/// Tick positions covering [lo, hi] with a 1, 2 or 5 x 10^k step, about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

/// The plot as one standalone <svg> element (no XML prolog, so it can be inlined in HTML).
std::string render_svg(const PlotSpec& plot);

}  // namespace hbm::post
