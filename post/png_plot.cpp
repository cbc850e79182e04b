// PNG plots: our own SVG rendered by librsvg (>= 2.46: rsvg_handle_render_document) into cairo.
#include "post/png_plot.hpp"

#include <cairo.h>
#include <fmt/format.h>
#include <librsvg/rsvg.h>

#include <memory>
#include <stdexcept>

namespace hbm::post {

namespace {

struct GErrorFree {
  void operator()(GError* e) const { g_error_free(e); }
};
struct ObjectUnref {
  void operator()(RsvgHandle* h) const { g_object_unref(h); }
};
struct SurfaceDestroy {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct CairoDestroy {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

}  // namespace

void write_png_from_svg(const std::string& svg, int width, int height, const std::filesystem::path& out) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument(fmt::format("{}: PNG size {} x {} must be positive", out.string(), width, height));
  GError* raw_error = nullptr;
  std::unique_ptr<RsvgHandle, ObjectUnref> handle(
      rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()), svg.size(), &raw_error));
  std::unique_ptr<GError, GErrorFree> error(raw_error);
  if (!handle)
    throw std::runtime_error(
        fmt::format("{}: librsvg cannot read the plot's SVG: {}", out.string(), error ? error->message : "?"));
  std::unique_ptr<cairo_surface_t, SurfaceDestroy> surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(
        fmt::format("{}: cairo: {}", out.string(), cairo_status_to_string(cairo_surface_status(surface.get()))));
  std::unique_ptr<cairo_t, CairoDestroy> cr(cairo_create(surface.get()));
  cairo_set_source_rgb(cr.get(), 1, 1, 1);  // white page (the SVG paints its own white rect too)
  cairo_paint(cr.get());
  const RsvgRectangle viewport{0, 0, static_cast<double>(width), static_cast<double>(height)};
  if (!rsvg_handle_render_document(handle.get(), cr.get(), &viewport, &raw_error)) {
    error.reset(raw_error);
    throw std::runtime_error(
        fmt::format("{}: librsvg cannot render the plot: {}", out.string(), error ? error->message : "?"));
  }
  cairo_surface_flush(surface.get());
  const cairo_status_t st = cairo_surface_write_to_png(surface.get(), out.c_str());
  if (st != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(fmt::format("{}: cannot write the PNG: {}", out.string(), cairo_status_to_string(st)));
}

}  // namespace hbm::post
