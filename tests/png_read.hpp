#pragma once
// Test helper: a PNG file decoded by cairo into 8-bit RGB pixels, for checks that a plot or a
// screenshot is not blank (the PNG signature is checked on the file's bytes).
#include <cairo.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace hbm::test {

struct Rgb {
  int r, g, b;
};

struct PngImage {
  int width = 0, height = 0;
  bool signature = false;   ///< the file starts with the 8 PNG signature bytes
  std::vector<Rgb> pixels;  ///< row-major, alpha composited on white
  const Rgb& at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

inline PngImage read_png(const std::filesystem::path& p) {
  PngImage img;
  {
    std::ifstream in(p, std::ios::binary);
    char head[8] = {};
    in.read(head, 8);
    img.signature = in.gcount() == 8 && std::string(head, 8) == std::string("\x89PNG\r\n\x1a\n", 8);
  }
  cairo_surface_t* s = cairo_image_surface_create_from_png(p.c_str());
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    img.width = cairo_image_surface_get_width(s), img.height = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const cairo_format_t f = cairo_image_surface_get_format(s);
    const unsigned char* d = cairo_image_surface_get_data(s);
    img.pixels.reserve(static_cast<std::size_t>(img.width) * img.height);
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        std::uint32_t v = *reinterpret_cast<const std::uint32_t*>(d + y * stride + 4 * x);
        const int a = f == CAIRO_FORMAT_ARGB32 ? static_cast<int>(v >> 24) : 255;
        // premultiplied ARGB over white: c + (255 - a)
        img.pixels.push_back({static_cast<int>((v >> 16) & 255) + 255 - a, static_cast<int>((v >> 8) & 255) + 255 - a,
                              static_cast<int>(v & 255) + 255 - a});
      }
  }
  cairo_surface_destroy(s);
  return img;
}

}  // namespace hbm::test
