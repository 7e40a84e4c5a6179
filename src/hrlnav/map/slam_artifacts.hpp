#pragma once
// What a SLAM map has and a drawn world lacks, added to a generated world so that
// policies trained on it meet real maps' clutter in training: ragged wall edges,
// single-pixel speckle near walls, and small blobs of clutter in the open. Drawn
// from a generator owned by the caller.
#include "hrlnav/core/random.hpp"
#include "hrlnav/map/occupancy_grid.hpp"

namespace hrlnav {

struct SlamArtifactsConfig {
  /// Share of the worlds that get the artifacts (drawn per world): below 1 a training
  /// distribution mixes clean drawn worlds with SLAM-like ones.
  double probability = 1.0;
  /// Probability that a free cell beside a wall becomes wall, per growth pass (the
  /// edge grows by a cell in places: a ragged line rather than a ruled one).
  double ragged = 0.0;
  int ragged_passes = 2;
  /// Probability per free cell within `speckle_band_m` of a wall of becoming a lone
  /// obstacle cell (a scan's stray returns).
  double speckle = 0.0;
  double speckle_band_m = 1.0;
  /// Small clutter blobs per 100 m² of free space (chairs, bins, plants), each a
  /// square of `clutter_size_m` drawn per blob, only where the walls are at least
  /// `clutter_clearance_m` away: clutter narrows the open, it does not close
  /// corridors (which would leave start/goal sampling searching for routes).
  double clutter_per_100m2 = 0.0;
  double clutter_size_min_m = 0.1;
  double clutter_size_max_m = 0.4;
  double clutter_clearance_m = 1.5;

  bool any() const noexcept { return ragged > 0.0 || speckle > 0.0 || clutter_per_100m2 > 0.0; }
  /// Throws std::invalid_argument naming the field if a value is out of range.
  void validate() const;
};

/// Adds the artifacts to `grid` in place, to a share `config.probability` of the worlds.
/// Draws nothing when `config.any()` is false, and no extra number when the share is 1.
void add_slam_artifacts(OccupancyGrid& grid, const SlamArtifactsConfig& config, Rng& rng);

}  // namespace hrlnav
