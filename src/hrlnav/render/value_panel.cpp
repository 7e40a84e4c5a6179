#include "hrlnav/render/value_panel.hpp"

#include <cairo.h>

#include <algorithm>
#include <memory>
#include <stdexcept>

#include <fmt/core.h>

namespace hrlnav {

Image with_value_panel(const Image& frame, const std::string& title, const std::vector<std::string>& names,
                       const std::vector<double>& values, double max_value, int panel_px) {
  if (names.size() != values.size() || panel_px < 60 || !(max_value > 0)) {
    throw std::invalid_argument("with_value_panel: one name per value, a panel of >= 60 px and max_value > 0");
  }
  const int width = frame.width + panel_px;
  const int height = std::max(frame.height, 60 + 34 * static_cast<int>(values.size()));
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height), cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), cairo_destroy);
  cairo_set_source_rgb(cr.get(), 1, 1, 1);
  cairo_paint(cr.get());
  paint_image(cr.get(), frame, 0, 0);

  const double x0 = frame.width + 12.0, label_w = 92.0, bar_w = panel_px - label_w - 64.0;
  cairo_select_font_face(cr.get(), "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(cr.get(), 15);
  cairo_set_source_rgb(cr.get(), 0.1, 0.1, 0.1);
  cairo_move_to(cr.get(), x0, 28);
  cairo_show_text(cr.get(), title.c_str());
  cairo_select_font_face(cr.get(), "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr.get(), 13);
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double y = 52.0 + 34.0 * static_cast<double>(i);
    const double share = std::clamp(values[i] / max_value, 0.0, 1.0);
    cairo_set_source_rgb(cr.get(), 0.2, 0.2, 0.2);
    cairo_move_to(cr.get(), x0, y + 14);
    cairo_show_text(cr.get(), names[i].c_str());
    // Colours on the GIF writer's 6 x 7 x 6 cube, so bars stay the same in animations.
    cairo_set_source_rgb(cr.get(), 0.8, 5.0 / 6.0, 0.8);
    cairo_rectangle(cr.get(), x0 + label_w, y, bar_w, 18);
    cairo_fill(cr.get());
    cairo_set_source_rgb(cr.get(), 0.2, 0.5, 0.8);
    cairo_rectangle(cr.get(), x0 + label_w, y, bar_w * share, 18);
    cairo_fill(cr.get());
    cairo_set_source_rgb(cr.get(), 0.2, 0.2, 0.2);
    cairo_move_to(cr.get(), x0 + label_w + bar_w + 6, y + 14);
    cairo_show_text(cr.get(), fmt::format("{:.2f}", values[i]).c_str());
  }
  return image_from_surface(surface.get());
}

}  // namespace hrlnav
