#include "hrlnav/map/slam_artifacts.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "hrlnav/map/distance_transform.hpp"

namespace hrlnav {

namespace {

void check(bool ok, const char* field, const std::string& problem) {
  if (!ok) throw std::invalid_argument(std::string("SlamArtifactsConfig: ") + field + ": " + problem);
}

/// Whether a 4-neighbour of `c` is an obstacle in `cells`, laid out as `g`.
bool touches_wall(const std::vector<std::int8_t>& cells, const GridGeometry& g, CellIndex c) {
  for (const CellIndex n :
       {CellIndex{c.x - 1, c.y}, CellIndex{c.x + 1, c.y}, CellIndex{c.x, c.y - 1}, CellIndex{c.x, c.y + 1}}) {
    if (g.contains(n) && cells[g.index(n)] == OccupancyGrid::kOccupied) return true;
  }
  return false;
}

}  // namespace

void SlamArtifactsConfig::validate() const {
  check(probability >= 0.0 && probability <= 1.0, "probability", "must be in [0, 1]");
  check(ragged >= 0.0 && ragged <= 1.0, "ragged", "must be in [0, 1]");
  check(ragged_passes >= 0 && ragged_passes <= 10, "ragged_passes", "must be in 0..10");
  check(speckle >= 0.0 && speckle <= 1.0, "speckle", "must be in [0, 1]");
  check(speckle_band_m > 0.0 && speckle_band_m <= 10.0, "speckle_band_m", "must be in (0, 10] m");
  check(clutter_per_100m2 >= 0.0 && clutter_per_100m2 <= 100.0, "clutter_per_100m2", "must be in [0, 100]");
  check(clutter_size_min_m > 0.0 && clutter_size_min_m <= clutter_size_max_m && clutter_size_max_m <= 5.0,
        "clutter_size_min_m", "need 0 < min <= max <= 5 m");
  check(clutter_clearance_m >= 0.0 && clutter_clearance_m <= 20.0, "clutter_clearance_m", "must be in [0, 20] m");
}

void add_slam_artifacts(OccupancyGrid& grid, const SlamArtifactsConfig& config, Rng& rng) {
  if (!config.any()) return;
  config.validate();
  if (config.probability < 1.0 && !rng.bernoulli(config.probability)) return;
  const GridGeometry& g = grid.geometry();
  const double res = g.resolution;
  auto& cells = grid.cells();
  // Ragged edges: each pass decides from the walls as they were before it.
  for (int pass = 0; config.ragged > 0.0 && pass < config.ragged_passes; ++pass) {
    const std::vector<std::int8_t> before = cells;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (before[i] == OccupancyGrid::kOccupied || !touches_wall(before, g, g.cell_of(i))) continue;
      if (rng.bernoulli(config.ragged)) cells[i] = OccupancyGrid::kOccupied;
    }
  }
  // Distances (cells) to the (now ragged) walls, for the speckle's band and the
  // clutter's clearance.
  std::vector<float> clearance;
  if (config.speckle > 0.0 || config.clutter_per_100m2 > 0.0) clearance = distance_to_obstacles(grid);
  // Speckle: lone cells within the band beside the walls.
  if (config.speckle > 0.0) {
    const auto band = static_cast<float>(config.speckle_band_m / res);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (clearance[i] > 0.0F && clearance[i] <= band && rng.bernoulli(config.speckle))
        cells[i] = OccupancyGrid::kOccupied;
    }
  }
  // Clutter: small squares dropped on free cells.
  if (config.clutter_per_100m2 > 0.0) {
    const auto open = static_cast<float>(config.clutter_clearance_m / res);
    std::vector<CellIndex> free;
    std::size_t free_cells = 0;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (cells[i] == OccupancyGrid::kOccupied) continue;
      ++free_cells;
      if (clearance[i] >= open) free.push_back(g.cell_of(i));
    }
    if (free.empty()) return;
    const double free_m2 = static_cast<double>(free_cells) * res * res;
    const auto blobs = static_cast<int>(std::lround(config.clutter_per_100m2 * free_m2 / 100.0));
    for (int b = 0; b < blobs; ++b) {
      const CellIndex c =
          free[static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(free.size()) - 1))];
      const int side = std::max(
          1, static_cast<int>(std::lround(rng.uniform(config.clutter_size_min_m, config.clutter_size_max_m) / res)));
      grid.fill_rect(c, {std::min(g.width - 1, c.x + side - 1), std::min(g.height - 1, c.y + side - 1)},
                     OccupancyGrid::kOccupied);
    }
  }
}

}  // namespace hrlnav
