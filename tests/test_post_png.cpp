// PNG plots (post/png_plot): the SVG of render_svg rendered by librsvg; the PNG decoded again
// by cairo: signature, size, curves in the plot area in their colours, text in the margins.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "png_read.hpp"
#include "post/png_plot.hpp"
#include "post/svg_plot.hpp"

namespace hbm::post {
namespace {

namespace fs = std::filesystem;
using test::Rgb;

// The run colour #1f77b4 and its anti-aliased blends with white have blue well above red; white,
// grey, black, the green marker #2ca02c and the test curve (black) do not.
bool run_blue(const Rgb& p) { return p.b - p.r > 60; }
bool dark(const Rgb& p) { return p.r < 110 && p.g < 110 && p.b < 110; }

TEST(PostPlot, PngTwinOfTheSvgHasTheCurvesAxesAndText) {
  PlotSpec p;
  p.title = "head acceleration", p.x_label = "time [ms]", p.y_label = "acceleration [g]";
  std::vector<double> t, a, b;
  for (int i = 0; i <= 300; ++i)
    t.push_back(0.1 * i), a.push_back(80 * std::sin(3.14159265 * i / 300)), b.push_back(0.9 * a.back());
  p.series = {{"run: node 13", t, a}, {"test: head", t, b, PlotSeries::Style::test}};
  p.markers = {15.0};
  const fs::path out = fs::temp_directory_path() / ("hbm_post_png_" + std::to_string(getpid()) + ".png");
  write_png_from_svg(render_svg(p), p.width, p.height, out);
  const test::PngImage img = test::read_png(out);
  EXPECT_TRUE(img.signature);
  ASSERT_EQ(img.width, p.width);
  ASSERT_EQ(img.height, p.height);
  // The plot area of render_svg: margins left 78, right 20, top 34, bottom 52 px.
  const int x0 = 78, x1 = p.width - 20, y0 = 34, y1 = p.height - 52;
  int blue_in = 0, blue_out = 0, dark_in = 0, text_left = 0, text_top = 0, text_bottom = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const Rgb& c = img.at(x, y);
      const bool inside = x > x0 + 1 && x < x1 - 1 && y > y0 + 1 && y < y1 - 1;   // inside the frame line
      const bool outside = x < x0 - 3 || x > x1 + 3 || y < y0 - 3 || y > y1 + 3;  // anti-aliasing of the clip edge
      if (run_blue(c) && inside) ++blue_in;
      if (run_blue(c) && outside) ++blue_out;
      if (dark(c) && inside) ++dark_in;
      if (dark(c) && x < x0 - 2) ++text_left;                        // y tick labels and the y axis title
      if (dark(c) && y < y0 - 2) ++text_top;                         // the title
      if (dark(c) && y > y1 + 2 && x > x0 && x < x1) ++text_bottom;  // x tick labels and the x axis title
    }
  // The half sine spans the plot's width (640 px columns) once: at least one blue pixel a column.
  EXPECT_GT(blue_in, x1 - x0 - 20) << "run curve";
  EXPECT_EQ(blue_out, 0) << "the run curve is clipped to the plot area";
  // The dashed black test curve (about 2/3 of its ~900 px length inked) and the legend text.
  EXPECT_GT(dark_in, 400) << "test curve";
  // Text rendered (a font was found): a few hundred dark pixels per label group at 12-14 px.
  EXPECT_GT(text_left, 150);
  EXPECT_GT(text_top, 150);
  EXPECT_GT(text_bottom, 150);
  std::printf("measured: blue %d px in the plot area, %d outside; dark in plot %d, left %d, top %d, bottom %d\n",
              blue_in, blue_out, dark_in, text_left, text_top, text_bottom);
  if (!std::getenv("HBM_KEEP_TEST_OUTPUT")) fs::remove(out);
}

TEST(PostPlot, PngOfUnreadableSvgIsRefusedByName) {
  const fs::path out = fs::temp_directory_path() / ("hbm_post_png_bad_" + std::to_string(getpid()) + ".png");
  try {
    write_png_from_svg("<svg", 10, 10, out);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(out.string() + ": librsvg"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace hbm::post
