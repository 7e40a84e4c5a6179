#pragma once
// Drawing scenes with Cairo.
#include <filesystem>
#include <optional>

#include "hrlnav/render/image.hpp"
#include "hrlnav/render/scene.hpp"

namespace hrlnav {

struct RenderOptions {
  double pixels_per_metre = 20.0;
  /// World window to draw; the whole map when unset.
  std::optional<Rect> view;
  bool draw_outlines = true;  ///< collision and discomfort footprints
  bool draw_scan = true;
  bool draw_planned_path = true;
};

/// Renders `scene` into an image. Throws std::invalid_argument for an empty scene or
/// an absurd image size.
Image render_scene(const Scene& scene, const RenderOptions& options);

/// A scale that makes the map about `target_px` pixels on its longer side
/// (within 2..50 px/m).
double fit_pixels_per_metre(const GridGeometry& map, double target_px);

/// Renders `scene` and writes it to `path` as PNG (atomically).
void render_png(const Scene& scene, const RenderOptions& options, const std::filesystem::path& path);

}  // namespace hrlnav
