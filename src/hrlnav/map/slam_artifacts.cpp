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

/// Whether a 4-neighbour of (x, y) is occupied in `cells` (w x h).
bool touches_wall(const std::vector<std::int8_t>& cells, int w, int h, int x, int y) {
  const auto occupied = [&](int cx, int cy) {
    return cx >= 0 && cy >= 0 && cx < w && cy < h &&
           cells[static_cast<std::size_t>(cy) * static_cast<std::size_t>(w) + static_cast<std::size_t>(cx)] ==
               OccupancyGrid::kOccupied;
  };
  return occupied(x - 1, y) || occupied(x + 1, y) || occupied(x, y - 1) || occupied(x, y + 1);
}

}  // namespace

void SlamArtifactsConfig::validate() const {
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
  const int w = grid.width();
  const int h = grid.height();
  const double res = grid.resolution();
  auto& cells = grid.cells();
  const auto at = [&](int x, int y) -> std::int8_t& {
    return cells[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)];
  };
  // Ragged edges: each pass decides from the walls as they were before it.
  for (int pass = 0; config.ragged > 0.0 && pass < config.ragged_passes; ++pass) {
    const std::vector<std::int8_t> before = cells;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        if (before[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)] ==
                OccupancyGrid::kOccupied ||
            !touches_wall(before, w, h, x, y)) {
          continue;
        }
        if (rng.bernoulli(config.ragged)) at(x, y) = OccupancyGrid::kOccupied;
      }
    }
  }
  // Distances (cells) to the (now ragged) walls, for the speckle's band and the
  // clutter's clearance.
  std::vector<float> clearance;
  if (config.speckle > 0.0 || config.clutter_per_100m2 > 0.0) {
    std::vector<std::uint8_t> wall(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) wall[i] = cells[i] == OccupancyGrid::kOccupied ? 1 : 0;
    clearance = distance_transform(w, h, wall);
  }
  // Speckle: lone cells within the band beside the walls.
  if (config.speckle > 0.0) {
    const auto band = static_cast<float>(config.speckle_band_m / res);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const float d = clearance[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)];
        if (d > 0.0F && d <= band && rng.bernoulli(config.speckle)) at(x, y) = OccupancyGrid::kOccupied;
      }
    }
  }
  // Clutter: small squares dropped on free cells.
  if (config.clutter_per_100m2 > 0.0) {
    const auto open = static_cast<float>(config.clutter_clearance_m / res);
    std::vector<CellIndex> free;
    std::size_t free_cells = 0;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        if (at(x, y) == OccupancyGrid::kOccupied) continue;
        ++free_cells;
        const float d = clearance[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)];
        if (d >= open) free.push_back({x, y});
      }
    }
    if (free.empty()) return;
    const double free_m2 = static_cast<double>(free_cells) * res * res;
    const auto blobs = static_cast<int>(std::lround(config.clutter_per_100m2 * free_m2 / 100.0));
    for (int b = 0; b < blobs; ++b) {
      const CellIndex c = free[static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(free.size()) - 1))];
      const int side = std::max(1, static_cast<int>(std::lround(rng.uniform(config.clutter_size_min_m,
                                                                             config.clutter_size_max_m) / res)));
      grid.fill_rect(c, {std::min(w - 1, c.x + side - 1), std::min(h - 1, c.y + side - 1)}, OccupancyGrid::kOccupied);
    }
  }
}

}  // namespace hrlnav
