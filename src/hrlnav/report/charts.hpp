#pragma once
// Small, general Cairo charts for reports: grouped bar charts with error bars and
// line charts, each drawn into a rectangle of a larger figure.
#include <cairo.h>

#include <array>
#include <filesystem>
#include <functional>

#include <string>
#include <vector>

namespace hrlnav {

struct ChartBox {
  double x = 0, y = 0, width = 0, height = 0;  ///< pixels, y down
};

struct BarSeries {
  std::string name;
  std::vector<double> values;  ///< one per group; NaN for "no value"
  std::vector<double> lower;   ///< error bar ends, absolute (may be empty; NaN for none)
  std::vector<double> upper;
};

struct LineSeries {
  std::string name;
  std::vector<double> x;
  std::vector<double> y;
};

/// The colour of series i (a fixed, colour-blind friendly cycle), as RGB in [0, 1]
/// and as a Cairo source.
std::array<double, 3> series_rgb(std::size_t i);
void series_colour(cairo_t* cr, std::size_t i, double alpha = 1.0);

/// Runs `draw` on a white w x h canvas and writes it as a PNG (atomically).
void write_figure_png(const std::filesystem::path& path, int w, int h, const std::function<void(cairo_t*)>& draw);

/// Grouped bars: groups along x, one bar per series in each group, y from 0.
void draw_bar_chart(cairo_t* cr, const ChartBox& box, const std::string& title, const std::string& y_label,
                    const std::vector<std::string>& groups, const std::vector<BarSeries>& series, double y_max = 0.0);

/// Lines over a shared x axis; y range [y_min, y_max] (auto when equal).
void draw_line_chart(cairo_t* cr, const ChartBox& box, const std::string& title, const std::string& x_label,
                     const std::vector<LineSeries>& series, double y_min = 0.0, double y_max = 0.0);

/// A horizontal legend of series names starting at (x, y).
void draw_legend(cairo_t* cr, double x, double y, const std::vector<std::string>& names);

}  // namespace hrlnav
