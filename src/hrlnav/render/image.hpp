#pragma once
// A rendered picture and the files it can become.
#include <cstdint>
#include <filesystem>
#include <vector>

typedef struct _cairo_surface cairo_surface_t;  // NOLINT: Cairo's own declarations
typedef struct _cairo cairo_t;                  // NOLINT

namespace hrlnav {

/// Pixels as 0xAARRGGBB, row 0 at the top (Cairo's ARGB32, premultiplied alpha).
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint32_t> argb;
  std::uint32_t at(int x, int y) const {
    return argb[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
  }
};

/// Writes a PNG atomically (temporary file + rename).
void write_png(const Image& image, const std::filesystem::path& path);

/// A copy of an ARGB32 Cairo image surface's pixels (flushed first).
Image image_from_surface(cairo_surface_t* surface);

/// Draws `image` with its top-left corner at (x, y) of `cr`'s user space,
/// composited over what is there.
void paint_image(cairo_t* cr, const Image& image, double x, double y);

}  // namespace hrlnav
