// libFuzzer target for the ray caster: a small random map, origins and directions
// from the fuzzer's bytes. Every cast must end (this build aborts where a scan
// exceeds its step bound), return a range in [0, max_range] (NaN only for a
// non-finite origin or direction), and, from inside the grid, agree with the
// textbook cell-by-cell traversal.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "hrlnav/sensor/grid_ray_caster.hpp"

#include "support/reference_ray_caster.hpp"

namespace {

/// Reads the fuzzer's bytes in order; zeros once they run out.
struct ByteReader {
  const std::uint8_t* data;
  std::size_t size;
  std::size_t pos = 0;
  std::uint8_t byte() { return pos < size ? data[pos++] : 0; }
  double raw_double() {
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits = (bits << 8) | byte();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  /// Mostly tame coordinates (multiples of 1/64, which put origins on cell and tile
  /// boundaries, or fractions of `span`), sometimes any bit pattern (huge, tiny,
  /// subnormal, inf, NaN).
  double coordinate(double span) {
    const std::uint8_t mode = byte();
    if (mode < 16) return raw_double();
    const int q = static_cast<std::int16_t>(static_cast<std::uint16_t>(byte() << 8 | byte()));
    return mode < 128 ? q / 64.0 : q / 32768.0 * span;
  }
};

/// Prints the case (map, ray) so that it can be turned into a unit test, and aborts.
[[noreturn]] void fail(const char* what, double got, double expected, const hrlnav::OccupancyGrid& grid, hrlnav::Vec2 o,
                       hrlnav::Vec2 d, double max_range) {
  const hrlnav::GridGeometry& g = grid.geometry();
  std::fprintf(stderr, "ray caster fuzz: %s (got %.17g, expected %.17g)\n", what, got, expected);
  std::fprintf(stderr, "  map %d x %d, resolution %.17g, origin (%.17g, %.17g)\n", g.width, g.height, g.resolution,
               g.origin.x, g.origin.y);
  std::fprintf(stderr, "  ray from (%.17g, %.17g) along (%.17g, %.17g), max range %.17g\n", o.x, o.y, d.x, d.y,
               max_range);
  for (int y = g.height - 1; y >= 0; --y) {
    for (int x = 0; x < g.width; ++x) std::fputc(grid.is_obstacle(hrlnav::CellIndex{x, y}) ? '#' : '.', stderr);
    std::fputc('\n', stderr);
  }
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ByteReader in{data, size};
  const int w = 1 + in.byte() % 48;
  const int h = 1 + in.byte() % 48;
  const double resolutions[] = {0.05, 0.1, 0.06, 1.0 / 3.0, 1.0};
  const double res = resolutions[in.byte() % 5];
  const hrlnav::Vec2 map_origin{in.coordinate(10.0), in.coordinate(10.0)};
  if (!std::isfinite(map_origin.x) || !std::isfinite(map_origin.y)) return 0;  // the map loader refuses these
  hrlnav::OccupancyGrid grid(hrlnav::GridGeometry{w, h, res, map_origin});
  // A density byte, then one byte per cell: open maps and clutter both occur.
  const std::uint8_t density = in.byte();
  for (auto& c : grid.cells()) {
    c = in.byte() < density / 4 ? hrlnav::OccupancyGrid::kOccupied : hrlnav::OccupancyGrid::kFree;
  }
  const hrlnav::GridRayCaster caster(std::make_shared<const hrlnav::OccupancyGrid>(grid));
  const double span = std::max(w, h) * res;
  for (int ray = 0; ray < 8 && in.pos < in.size; ++ray) {
    const hrlnav::Vec2 o{map_origin.x + in.coordinate(span), map_origin.y + in.coordinate(span)};
    hrlnav::Vec2 d{in.coordinate(1.0), in.coordinate(1.0)};
    const double n = std::hypot(d.x, d.y);
    if (n > 0.0 && std::isfinite(n)) d = {d.x / n, d.y / n};
    const double max_range = 0.1 + (in.byte() % 64) * span / 32.0;
    const double got = caster.cast(o, d, max_range);
    const bool finite_input = std::isfinite(o.x) && std::isfinite(o.y) && std::isfinite(d.x) && std::isfinite(d.y);
    if (!finite_input) {
      if (!std::isnan(got)) fail("non-finite input gave a range", got, NAN, grid, o, d, max_range);
      continue;
    }
    if (!(got >= 0.0 && got <= max_range)) fail("range outside [0, max_range]", got, max_range, grid, o, d, max_range);
    // The caster's own test for "inside" (cell units by multiplying with 1/res).
    const double px = (o.x - map_origin.x) * (1.0 / res);
    const double py = (o.y - map_origin.y) * (1.0 / res);
    const bool inside = px >= 0.0 && py >= 0.0 && px < w && py < h;
    if (inside && n > 0.5) {
      const double expected = hrlnav::testing::textbook_cast(grid, o, d, max_range);
      if (std::abs(got - expected) > 1e-9)
        fail("differs from the textbook traversal", got, expected, grid, o, d, max_range);
    }
  }
  return 0;
}
