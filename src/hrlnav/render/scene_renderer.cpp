#include "hrlnav/render/scene_renderer.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace hrlnav {

namespace {

struct CairoDeleter {
  void operator()(cairo_surface_t* s) const noexcept { cairo_surface_destroy(s); }
  void operator()(cairo_t* c) const noexcept { cairo_destroy(c); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, CairoDeleter>;
using ContextPtr = std::unique_ptr<cairo_t, CairoDeleter>;

constexpr int kMaxPixels = 64'000'000;

/// The map as a 1-pixel-per-cell image (row 0 at the top, as images are).
SurfacePtr map_surface(const OccupancyGrid& map) {
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, map.width(), map.height()));
  cairo_surface_flush(surface.get());
  unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  for (int y = 0; y < map.height(); ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(map.height() - 1 - y) * stride);
    for (int x = 0; x < map.width(); ++x) {
      const std::int8_t v = map.at({x, y});
      std::uint32_t grey = 0;
      if (v < 0)
        grey = 0xB4;
      else
        grey = static_cast<std::uint32_t>(255 - (v * 215) / 100);  // free white, occupied dark grey
      row[x] = (grey << 16U) | (grey << 8U) | grey;
    }
  }
  cairo_surface_mark_dirty(surface.get());
  return surface;
}

void polygon(cairo_t* cr, const Pose2& pose, const Rect& r) {
  const auto corners = r.corners();
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Vec2 p = pose.transform(corners[i]);
    if (i == 0)
      cairo_move_to(cr, p.x, p.y);
    else
      cairo_line_to(cr, p.x, p.y);
  }
  cairo_close_path(cr);
}

void polyline(cairo_t* cr, const std::vector<Vec2>& pts) {
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i == 0)
      cairo_move_to(cr, pts[i].x, pts[i].y);
    else
      cairo_line_to(cr, pts[i].x, pts[i].y);
  }
}

}  // namespace

Image render_scene(const Scene& scene, const RenderOptions& options) {
  if (scene.map == nullptr) throw std::invalid_argument("render_png: scene has no map");
  if (!(options.pixels_per_metre > 0.0)) throw std::invalid_argument("render_png: pixels_per_metre must be positive");
  const OccupancyGrid& map = *scene.map;
  const Rect view = options.view.value_or(Rect{map.origin().x, map.origin().x + map.geometry().width_m(),
                                               map.origin().y, map.origin().y + map.geometry().height_m()});
  const double s = options.pixels_per_metre;
  const double w_px = std::ceil((view.x_max - view.x_min) * s);
  const double h_px = std::ceil((view.y_max - view.y_min) * s);
  if (!(w_px >= 1 && h_px >= 1) || w_px * h_px > kMaxPixels) {
    throw std::invalid_argument("render_png: image size " + std::to_string(w_px) + "x" + std::to_string(h_px) +
                                " is empty or too large; lower the scale");
  }
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(w_px), static_cast<int>(h_px)));
  ContextPtr ctx(cairo_create(surface.get()));
  cairo_t* cr = ctx.get();
  cairo_set_source_rgb(cr, 0.55, 0.55, 0.58);
  cairo_paint(cr);

  // World frame: x right, y up, metres.
  cairo_translate(cr, -view.x_min * s, view.y_max * s);
  cairo_scale(cr, s, -s);

  {  // The map, one image pixel per cell, flipped back since images grow downwards.
    SurfacePtr img = map_surface(map);
    cairo_save(cr);
    cairo_translate(cr, map.origin().x, map.origin().y + map.geometry().height_m());
    cairo_scale(cr, map.resolution(), -map.resolution());
    cairo_set_source_surface(cr, img.get(), 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr),
                             s * map.resolution() >= 1.0 ? CAIRO_FILTER_NEAREST : CAIRO_FILTER_GOOD);
    cairo_paint(cr);
    cairo_restore(cr);
  }
  const double px = 1.0 / s;  // one pixel in metres
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);

  for (const Overlay& o : scene.overlays) {
    if (o.points.size() < 2) continue;
    polyline(cr, o.points);
    cairo_set_source_rgba(cr, o.r, o.g, o.b, o.a);
    cairo_set_line_width(cr, o.width_px * px);
    cairo_stroke(cr);
  }
  if (options.draw_planned_path && scene.planned_path.size() > 1) {
    polyline(cr, scene.planned_path);
    cairo_set_source_rgba(cr, 0.2, 0.5, 0.95, 0.6);
    const double dash[] = {6 * px, 4 * px};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_line_width(cr, 2 * px);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  if (scene.trail.size() > 1) {
    polyline(cr, scene.trail);
    cairo_set_source_rgb(cr, 0.95, 0.55, 0.1);
    cairo_set_line_width(cr, 3 * px);
    cairo_stroke(cr);
  }
  if (scene.goal) {
    const double r = std::max(scene.goal_tolerance, 4 * px);
    cairo_arc(cr, scene.goal->x, scene.goal->y, r, 0, 2 * std::numbers::pi);
    cairo_set_source_rgba(cr, 0.1, 0.75, 0.25, 0.35);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.05, 0.55, 0.15);
    cairo_set_line_width(cr, 2 * px);
    cairo_stroke(cr);
  }
  for (const Circle& c : scene.circles) {  // legs: at least a few pixels wide
    cairo_arc(cr, c.center.x, c.center.y, std::max(c.radius, 2.5 * px), 0, 2 * std::numbers::pi);
    cairo_set_source_rgb(cr, 0.6, 0.2, 0.7);
    cairo_fill(cr);
  }
  for (const OrientedBox& b : scene.boxes) {
    polygon(cr, b.pose, b.local);
    cairo_set_source_rgb(cr, 0.6, 0.2, 0.7);
    cairo_fill(cr);
  }
  if (scene.robot) {
    const RobotView& rv = *scene.robot;
    if (options.draw_outlines) {
      cairo_set_line_width(cr, 1.5 * px);
      polygon(cr, rv.pose, rv.discomfort);
      cairo_set_source_rgba(cr, 0.95, 0.75, 0.1, 0.9);
      cairo_stroke(cr);
      polygon(cr, rv.pose, rv.collision);
      cairo_set_source_rgba(cr, 0.9, 0.15, 0.1, 0.9);
      cairo_stroke(cr);
    }
    polygon(cr, rv.pose, rv.body);
    cairo_set_source_rgb(cr, 0.15, 0.3, 0.75);
    cairo_fill(cr);
    // Heading tick from the base origin.
    const Vec2 o = rv.pose.position();
    const Vec2 tip = rv.pose.transform({rv.body.x_max, 0.0});
    cairo_move_to(cr, o.x, o.y);
    cairo_line_to(cr, tip.x, tip.y);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_set_line_width(cr, 2 * px);
    cairo_stroke(cr);
  }
  if (options.draw_scan) {
    cairo_set_source_rgb(cr, 0.9, 0.1, 0.1);
    for (const Vec2& h : scene.scan_hits) {
      cairo_arc(cr, h.x, h.y, 1.5 * px, 0, 2 * std::numbers::pi);
      cairo_fill(cr);
    }
  }
  // Labels in pixel space, so that the text stays upright and legible.
  for (const Label& label : scene.labels) {
    double x = label.at.x, y = label.at.y;
    cairo_user_to_device(cr, &x, &y);
    cairo_save(cr);
    cairo_identity_matrix(cr);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    cairo_set_font_size(cr, 13);
    cairo_text_extents_t ext;
    cairo_text_extents(cr, label.text.c_str(), &ext);
    const double r = std::max(ext.width, ext.height) / 2 + 5;
    cairo_arc(cr, x, y, r, 0, 2 * std::numbers::pi);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
    cairo_move_to(cr, x - ext.width / 2 - ext.x_bearing, y - ext.height / 2 - ext.y_bearing);
    cairo_show_text(cr, label.text.c_str());
    cairo_restore(cr);
  }
  return image_from_surface(surface.get());
}

double fit_pixels_per_metre(const GridGeometry& map, double target_px) {
  return std::clamp(target_px / std::max(map.width_m(), map.height_m()), 2.0, 50.0);
}

void render_png(const Scene& scene, const RenderOptions& options, const std::filesystem::path& path) {
  write_png(render_scene(scene, options), path);
}

}  // namespace hrlnav
