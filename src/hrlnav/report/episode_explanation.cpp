#include "hrlnav/report/episode_explanation.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "hrlnav/render/scene_renderer.hpp"
#include "hrlnav/report/charts.hpp"
#include "hrlnav/report/notable_moments.hpp"

namespace hrlnav {

namespace {

constexpr int kWidth = 1000;

std::size_t dominant(const std::vector<double>& values) {
  return values.empty() ? 0 : static_cast<std::size_t>(std::max_element(values.begin(), values.end()) - values.begin());
}

/// The path on the map around it, one line per stretch with the same dominant value.
Image map_panel(const EpisodeExplanation& e, const std::vector<NotableMoment>& moments) {
  Rect box{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
           std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  auto extend = [&](Vec2 p) {
    box = {std::min(box.x_min, p.x), std::max(box.x_max, p.x), std::min(box.y_min, p.y), std::max(box.y_max, p.y)};
  };
  for (const Vec2& p : e.path) extend(p);
  if (e.goal) extend(*e.goal);
  const GridGeometry& g = e.map->geometry();
  const double margin = 3.0;
  box = {std::max(g.origin.x, box.x_min - margin), std::min(g.origin.x + g.width_m(), box.x_max + margin),
         std::max(g.origin.y, box.y_min - margin), std::min(g.origin.y + g.height_m(), box.y_max + margin)};
  const double w = box.x_max - box.x_min, h = box.y_max - box.y_min;
  Scene scene;
  scene.map = e.map;
  scene.goal = e.goal;
  scene.goal_tolerance = e.goal_tolerance;
  const std::size_t steps = std::min(e.explanations.size(), e.path.size() - 1);
  for (std::size_t i = 0; i < steps;) {
    const std::size_t k = dominant(e.explanations[i]);
    std::size_t j = i;
    while (j < steps && dominant(e.explanations[j]) == k) ++j;
    Overlay o;
    o.points.assign(e.path.begin() + static_cast<std::ptrdiff_t>(i),
                    e.path.begin() + static_cast<std::ptrdiff_t>(j + 1));
    const auto c = series_rgb(k);
    o.r = c[0], o.g = c[1], o.b = c[2];
    o.width_px = 4.0;
    scene.overlays.push_back(std::move(o));
    i = j;
  }
  for (std::size_t m = 0; m < moments.size() && moments[m].pose < e.path.size(); ++m) {
    scene.labels.push_back({e.path[moments[m].pose], std::string(1, static_cast<char>('A' + m))});
  }
  RenderOptions options;
  options.pixels_per_metre = std::clamp(std::min((kWidth - 40) / w, 520.0 / h), 2.0, 40.0);
  options.view = box;
  return render_scene(scene, options);
}

}  // namespace

void write_episode_explanation(const EpisodeExplanation& e, const std::filesystem::path& path) {
  if (e.explanations.empty() || e.names.empty()) throw std::invalid_argument("episode explanation: nothing to draw");
  const std::vector<NotableMoment> moments = notable_moments(e.context);
  const std::optional<Image> map =
      e.map != nullptr && e.path.size() > 1 ? std::optional(map_panel(e, moments)) : std::nullopt;
  double value_max = 0.0;
  for (const auto& step : e.explanations) {
    for (const double v : step) value_max = std::max(value_max, v);
  }

  const int title_h = 40, legend_h = 30, bars_h = moments.empty() ? 0 : 250, series_h = 320;
  const int map_h = map ? map->height + 10 : 0;
  write_figure_png(path, kWidth, title_h + map_h + legend_h + bars_h + series_h, [&](cairo_t* cr) {
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    cairo_set_font_size(cr, 16);
    cairo_move_to(cr, 20, 26);
    cairo_show_text(cr, e.title.c_str());
    double y = title_h;
    if (map) {
      paint_image(cr, *map, (kWidth - map->width) / 2.0, y);
      y += map_h;
    }
    draw_legend(cr, 20, y + 18, e.names);
    y += legend_h;
    if (!moments.empty()) {
      const double w = static_cast<double>(kWidth) / static_cast<double>(moments.size());
      for (std::size_t m = 0; m < moments.size(); ++m) {
        const std::size_t pose = moments[m].pose;
        const std::vector<double>& values = e.explanations[std::min(pose, e.explanations.size() - 1)];
        std::vector<BarSeries> series;
        for (std::size_t k = 0; k < e.names.size(); ++k) {
          series.push_back(
              {e.names[k], {k < values.size() ? values[k] : std::numeric_limits<double>::quiet_NaN()}, {}, {}});
        }
        char title[96];
        std::snprintf(title, sizeof title, "%c: %s, t = %.1f s", static_cast<char>('A' + m), moments[m].what.c_str(),
                      e.dt * static_cast<double>(pose));
        draw_bar_chart(cr, {w * static_cast<double>(m), y, w, bars_h - 10.0}, title, "", {""}, series, value_max);
      }
      y += bars_h;
    }
    std::vector<LineSeries> lines;
    for (std::size_t k = 0; k < e.names.size(); ++k) {
      LineSeries s{e.names[k], {}, {}};
      for (std::size_t i = 0; i < e.explanations.size(); ++i) {
        s.x.push_back(e.dt * static_cast<double>(i));
        s.y.push_back(k < e.explanations[i].size() ? e.explanations[i][k] : std::numeric_limits<double>::quiet_NaN());
      }
      lines.push_back(std::move(s));
    }
    draw_line_chart(cr, {0, y, static_cast<double>(kWidth), series_h - 10.0}, "Along the episode", "time (s)", lines,
                    0.0, value_max * 1.05);
  });
}

}  // namespace hrlnav
