#include "hrlnav/map/occupancy_grid.hpp"

#include <algorithm>
#include <cstring>

namespace hrlnav {

OccupancyGrid::OccupancyGrid(const GridGeometry& geometry, std::int8_t fill)
    : geometry_(geometry), cells_(geometry.size(), fill) {}

void OccupancyGrid::fill_rect(CellIndex lo, CellIndex hi, std::int8_t v) noexcept {
  const int x0 = std::max(lo.x, 0);
  const int y0 = std::max(lo.y, 0);
  const int x1 = std::min(hi.x, width() - 1);
  const int y1 = std::min(hi.y, height() - 1);
  if (x0 > x1 || y0 > y1) return;
  for (int y = y0; y <= y1; ++y) {
    std::memset(&cells_[geometry_.index({x0, y})], v, static_cast<std::size_t>(x1 - x0 + 1));
  }
}

OccupancyGrid::Counts OccupancyGrid::counts() const noexcept {
  Counts c;
  for (const std::int8_t v : cells_) {
    if (v == kFree)
      ++c.free;
    else if (v == kOccupied)
      ++c.occupied;
    else if (v < 0)
      ++c.unknown;
    else
      ++c.intermediate;
  }
  return c;
}

}  // namespace hrlnav
