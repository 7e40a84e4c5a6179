#include "hrlnav/map/cost_map.hpp"

#include <cmath>
#include <stdexcept>

#include "hrlnav/map/distance_transform.hpp"

namespace hrlnav {

CostMap::CostMap(const OccupancyGrid& grid, const CostMapConfig& config) {
  if (!(config.resolution > 0.0)) throw std::invalid_argument("CostMap: resolution must be positive");
  const GridGeometry& fine = grid.geometry();
  geometry_.resolution = config.resolution;
  geometry_.origin = fine.origin;
  geometry_.width = std::max(1, static_cast<int>(std::ceil(fine.width_m() / config.resolution - 1e-9)));
  geometry_.height = std::max(1, static_cast<int>(std::ceil(fine.height_m() / config.resolution - 1e-9)));

  // A cost cell is an obstacle if the centre of any obstacle cell falls in it.
  std::vector<std::uint8_t> obstacle(geometry_.size(), 0);
  const double ratio = fine.resolution / config.resolution;
  std::vector<int> column_of(static_cast<std::size_t>(fine.width));
  for (int x = 0; x < fine.width; ++x) {
    column_of[static_cast<std::size_t>(x)] = std::min(geometry_.width - 1, static_cast<int>((x + 0.5) * ratio));
  }
  const auto& cells = grid.cells();
  for (int y = 0; y < fine.height; ++y) {
    const int cy = std::min(geometry_.height - 1, static_cast<int>((y + 0.5) * ratio));
    const std::int8_t* row = cells.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(fine.width);
    std::uint8_t* out = obstacle.data() + static_cast<std::size_t>(cy) * static_cast<std::size_t>(geometry_.width);
    for (int x = 0; x < fine.width; ++x) {
      if (row[x] == OccupancyGrid::kOccupied) out[column_of[static_cast<std::size_t>(x)]] = 1;
    }
  }

  clearance_ = distance_transform(geometry_.width, geometry_.height, obstacle);
  blocked_.resize(geometry_.size());
  const auto radius_cells = static_cast<float>(config.inflation_radius / config.resolution);
  for (std::size_t i = 0; i < blocked_.size(); ++i) {
    blocked_[i] = (obstacle[i] != 0 || clearance_[i] < radius_cells) ? 1 : 0;
    clearance_[i] *= static_cast<float>(config.resolution);
    if (blocked_[i] == 0) free_cells_.push_back(static_cast<std::uint32_t>(i));
  }
}

Vec2 CostMap::random_free_point(Rng& rng) const {
  if (free_cells_.empty()) throw std::logic_error("CostMap::random_free_point: no free cell");
  const CellIndex c = geometry_.cell_of(
      free_cells_[static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(free_cells_.size()) - 1))]);
  // Braced initialisation: the two draws happen in this order on every compiler.
  return Vec2{geometry_.origin.x + (c.x + rng.uniform()) * geometry_.resolution,
              geometry_.origin.y + (c.y + rng.uniform()) * geometry_.resolution};
}

}  // namespace hrlnav
