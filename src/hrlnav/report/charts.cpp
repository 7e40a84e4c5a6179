#include "hrlnav/report/charts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "hrlnav/render/image.hpp"

namespace hrlnav {

namespace {

constexpr double kPalette[][3] = {{0.0, 0.45, 0.70},  {0.90, 0.62, 0.0}, {0.0, 0.62, 0.45},  {0.80, 0.47, 0.65},
                                  {0.34, 0.71, 0.91}, {0.84, 0.37, 0.0}, {0.94, 0.89, 0.26}, {0.4, 0.4, 0.4}};

void text(cairo_t* cr, double x, double y, const std::string& s, double size, double align = 0.0, bool bold = false) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, s.c_str(), &ext);
  cairo_move_to(cr, x - align * ext.x_advance, y);
  cairo_show_text(cr, s.c_str());
}

std::string tick_label(double v) {
  char buf[32];
  if (std::abs(v) >= 100 || v == std::floor(v))
    std::snprintf(buf, sizeof buf, "%.0f", v);
  else
    std::snprintf(buf, sizeof buf, "%.2g", v);
  return buf;
}

/// A tick on an axis stepping by `step`: as many decimals as the step needs, so
/// that neighbouring ticks never print the same.
std::string tick_label(double v, double step) {
  int decimals = 0;
  while (decimals < 6 &&
         std::abs(step * std::pow(10.0, decimals) - std::round(step * std::pow(10.0, decimals))) > 1e-6) {
    ++decimals;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

/// A "nice" step for about `ticks` intervals up to `max`.
double nice_step(double max, int ticks) {
  const double raw = max / ticks;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (raw <= m * mag) return m * mag;
  }
  return 10 * mag;
}

/// Axes frame with y ticks; returns the plot area.
ChartBox axes(cairo_t* cr, const ChartBox& box, const std::string& title, const std::string& y_label, double y_min,
              double y_max) {
  const ChartBox plot{box.x + 58, box.y + 30, box.width - 72, box.height - 70};
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, box.x + box.width / 2, box.y + 18, title, 14, 0.5, true);
  if (!(std::isfinite(y_min) && std::isfinite(y_max) && y_max > y_min)) {
    throw std::invalid_argument("chart '" + title + "': the y axis needs a finite range");
  }
  const double step = nice_step(y_max - y_min, 5);
  cairo_set_line_width(cr, 1.0);
  // Counted, not stepped by addition: a step too small for y_min's magnitude cannot stall it.
  const int ticks = static_cast<int>(std::floor((y_max - y_min) / step + 1e-9));
  for (int i = 0; i <= ticks; ++i) {
    const double v = y_min + i * step;
    const double y = plot.y + plot.height * (1.0 - (v - y_min) / (y_max - y_min));
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, plot.x, y);
    cairo_line_to(cr, plot.x + plot.width, y);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    text(cr, plot.x - 6, y + 4, tick_label(v, step), 11, 1.0);
  }
  cairo_save(cr);
  cairo_translate(cr, box.x + 14, plot.y + plot.height / 2);
  cairo_rotate(cr, -std::numbers::pi / 2);
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  text(cr, 0, 0, y_label, 11, 0.5);
  cairo_restore(cr);
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_rectangle(cr, plot.x, plot.y, plot.width, plot.height);
  cairo_stroke(cr);
  return plot;
}

}  // namespace

std::array<double, 3> series_rgb(std::size_t i) {
  const auto& c = kPalette[i % (sizeof kPalette / sizeof kPalette[0])];
  return {c[0], c[1], c[2]};
}

void series_colour(cairo_t* cr, std::size_t i, double alpha) {
  const auto c = series_rgb(i);
  cairo_set_source_rgba(cr, c[0], c[1], c[2], alpha);
}

void write_figure_png(const std::filesystem::path& path, int w, int h, const std::function<void(cairo_t*)>& draw) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  draw(cr);
  cairo_destroy(cr);
  const Image img = image_from_surface(surface);
  cairo_surface_destroy(surface);
  write_png(img, path);
}

void draw_bar_chart(cairo_t* cr, const ChartBox& box, const std::string& title, const std::string& y_label,
                    const std::vector<std::string>& groups, const std::vector<BarSeries>& series, double y_max) {
  if (y_max <= 0.0) {
    for (const BarSeries& s : series) {
      for (std::size_t g = 0; g < s.values.size(); ++g) {
        if (!std::isfinite(s.values[g])) continue;
        const double top = g < s.upper.size() && std::isfinite(s.upper[g]) ? s.upper[g] : s.values[g];
        y_max = std::max({y_max, s.values[g], top});
      }
    }
    y_max = y_max > 0.0 ? nice_step(y_max * 1.1, 5) * std::ceil(y_max * 1.1 / nice_step(y_max * 1.1, 5)) : 1.0;
  }
  const ChartBox plot = axes(cr, box, title, y_label, 0.0, y_max);
  const double group_w = plot.width / static_cast<double>(std::max<std::size_t>(1, groups.size()));
  const double bar_w = group_w * 0.8 / static_cast<double>(std::max<std::size_t>(1, series.size()));
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const double gx = plot.x + static_cast<double>(g) * group_w + group_w * 0.1;
    for (std::size_t s = 0; s < series.size(); ++s) {
      if (g >= series[s].values.size() || !std::isfinite(series[s].values[g])) continue;
      const double v = std::min(series[s].values[g], y_max);
      const double h = plot.height * v / y_max;
      const double x = gx + static_cast<double>(s) * bar_w;
      series_colour(cr, s);
      cairo_rectangle(cr, x + 1, plot.y + plot.height - h, bar_w - 2, h);
      cairo_fill(cr);
      const auto& lo = series[s].lower;
      const auto& hi = series[s].upper;
      if (g < lo.size() && g < hi.size() && std::isfinite(lo[g]) && std::isfinite(hi[g]) && hi[g] > lo[g]) {
        const auto to_y = [&](double value) {
          return plot.y + plot.height * (1.0 - std::clamp(value, 0.0, y_max) / y_max);
        };
        const double cx = x + bar_w / 2;
        cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
        cairo_set_line_width(cr, 1.2);
        cairo_move_to(cr, cx, to_y(lo[g]));
        cairo_line_to(cr, cx, to_y(hi[g]));
        cairo_move_to(cr, cx - 4, to_y(lo[g]));
        cairo_line_to(cr, cx + 4, to_y(lo[g]));
        cairo_move_to(cr, cx - 4, to_y(hi[g]));
        cairo_line_to(cr, cx + 4, to_y(hi[g]));
        cairo_stroke(cr);
      }
    }
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    text(cr, plot.x + (static_cast<double>(g) + 0.5) * group_w, plot.y + plot.height + 16, groups[g], 12, 0.5);
  }
}

void draw_line_chart(cairo_t* cr, const ChartBox& box, const std::string& title, const std::string& x_label,
                     const std::vector<LineSeries>& series, double y_min, double y_max) {
  double x_min = 0.0;
  double x_max = 1.0;
  bool first = true;
  double lo = 1e300;
  double hi = -1e300;
  for (const LineSeries& s : series) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (first) {
        x_min = x_max = s.x[i];
        first = false;
      }
      x_min = std::min(x_min, s.x[i]);
      x_max = std::max(x_max, s.x[i]);
      lo = std::min(lo, s.y[i]);
      hi = std::max(hi, s.y[i]);
    }
  }
  if (x_max <= x_min) x_max = x_min + 1.0;
  if (y_max <= y_min) {
    y_min = lo < 1e300 ? lo : 0.0;
    y_max = hi > -1e300 ? hi : 1.0;
    if (y_max <= y_min) y_max = y_min + 1.0;
  }
  const ChartBox plot = axes(cr, box, title, "", y_min, y_max);
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  text(cr, plot.x + plot.width / 2, plot.y + plot.height + 30, x_label, 11, 0.5);
  text(cr, plot.x, plot.y + plot.height + 14, tick_label(x_min), 10, 0.0);
  text(cr, plot.x + plot.width, plot.y + plot.height + 14, tick_label(x_max), 10, 1.0);
  for (std::size_t s = 0; s < series.size(); ++s) {
    const LineSeries& ls = series[s];
    for (std::size_t i = 0; i < ls.x.size() && i < ls.y.size(); ++i) {
      const double x = plot.x + plot.width * (ls.x[i] - x_min) / (x_max - x_min);
      const double y = plot.y + plot.height * (1.0 - (std::clamp(ls.y[i], y_min, y_max) - y_min) / (y_max - y_min));
      if (i == 0)
        cairo_move_to(cr, x, y);
      else
        cairo_line_to(cr, x, y);
    }
    series_colour(cr, s);
    cairo_set_line_width(cr, 1.8);
    cairo_stroke(cr);
  }
}

void draw_legend(cairo_t* cr, double x, double y, const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    series_colour(cr, i);
    cairo_rectangle(cr, x, y - 10, 12, 12);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 12);
    cairo_move_to(cr, x + 16, y);
    cairo_show_text(cr, names[i].c_str());
    cairo_text_extents_t ext;
    cairo_text_extents(cr, names[i].c_str(), &ext);
    x += 16 + ext.x_advance + 18;
  }
}

}  // namespace hrlnav
