#include "hrlnav/render/image.hpp"

#include <cairo.h>

#include <cstring>
#include <stdexcept>
#include <string>

#include "hrlnav/core/atomic_file.hpp"

namespace hrlnav {

namespace {

/// A Cairo surface over the image's own pixels (ARGB32 rows are width * 4 bytes,
/// always a valid stride); Cairo only reads it here.
cairo_surface_t* surface_over(const Image& image) {
  return cairo_image_surface_create_for_data(
      reinterpret_cast<unsigned char*>(const_cast<std::uint32_t*>(image.argb.data())), CAIRO_FORMAT_ARGB32, image.width,
      image.height, image.width * 4);
}

}  // namespace

void paint_image(cairo_t* cr, const Image& image, double x, double y) {
  cairo_surface_t* surface = surface_over(image);
  cairo_set_source_surface(cr, surface, x, y);
  cairo_paint(cr);
  cairo_surface_destroy(surface);
}

void write_png(const Image& image, const std::filesystem::path& path) {
  cairo_surface_t* surface = surface_over(image);
  try {
    write_atomically(path, [&](const std::filesystem::path& tmp) {
      const cairo_status_t st = cairo_surface_write_to_png(surface, tmp.c_str());
      if (st != CAIRO_STATUS_SUCCESS) {
        throw std::runtime_error(path.string() + ": cannot write PNG: " + cairo_status_to_string(st));
      }
    });
  } catch (...) {
    cairo_surface_destroy(surface);
    throw;
  }
  cairo_surface_destroy(surface);
}

Image image_from_surface(cairo_surface_t* surface) {
  cairo_surface_flush(surface);
  Image image;
  image.width = cairo_image_surface_get_width(surface);
  image.height = cairo_image_surface_get_height(surface);
  image.argb.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height));
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  for (int y = 0; y < image.height; ++y) {
    std::memcpy(&image.argb[static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width)],
                data + static_cast<std::ptrdiff_t>(y) * stride, static_cast<std::size_t>(image.width) * 4);
  }
  return image;
}

}  // namespace hrlnav
