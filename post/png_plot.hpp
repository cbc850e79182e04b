#pragma once
// PNG twins of hbm post's SVG plots: the SVG that render_svg (post/svg_plot.hpp) wrote is
// rendered by librsvg into a cairo image surface and saved as PNG, so that both files come
// from one plotting code path and show the same thing.

#include <filesystem>
#include <string>

namespace hbm::post {

/// Renders `svg` (one standalone <svg> element) onto a white width x height canvas and writes it
/// to `out` as an 8-bit RGBA PNG. Throws std::runtime_error naming `out` and librsvg's / cairo's
/// message when the SVG cannot be parsed or the file cannot be written.
void write_png_from_svg(const std::string& svg, int width, int height, const std::filesystem::path& out);

}  // namespace hbm::post
