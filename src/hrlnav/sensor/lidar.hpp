#pragma once
// A planar LiDAR: ray directions, scans against the map plus moving shapes, range
// noise, and per-ray "threshold scans" of robot footprints for collision checks.
#include <numbers>
#include <span>
#include <vector>

#include "hrlnav/core/random.hpp"
#include "hrlnav/geometry/shapes.hpp"
#include "hrlnav/sensor/grid_ray_caster.hpp"

namespace hrlnav {

struct LidarConfig {
  int rays = 512;
  double fov = 2.0 * std::numbers::pi;     ///< field of view (rad)
  double first_angle = -std::numbers::pi;  ///< angle of ray 0 in the sensor frame (rad)
  double max_range = 25.0;                 ///< m; rays that hit nothing report this
};

/// Moving things the LiDAR sees besides the map (pedestrian bodies and legs, robots).
struct DynamicObstacles {
  std::span<const Circle> circles;
  std::span<const OrientedBox> boxes;
};

class Lidar {
 public:
  explicit Lidar(const LidarConfig& config = {});

  const LidarConfig& config() const noexcept { return config_; }
  int rays() const noexcept { return config_.rays; }
  /// Angle between neighbouring rays: fov/rays for a full circle (no duplicate
  /// ray), fov/(rays-1) otherwise.
  double increment() const noexcept { return increment_; }
  double angle(int i) const noexcept { return config_.first_angle + i * increment_; }
  /// The point `range` metres along ray `i` (0 <= i < rays()), in the sensor frame.
  Vec2 ray_point(int i, double range) const noexcept {
    return {range * cos_[static_cast<std::size_t>(i)], range * sin_[static_cast<std::size_t>(i)]};
  }

  /// Ranges (m) from `sensor_pose` into `out` (size rays()).
  void scan(const GridRayCaster& map, const Pose2& sensor_pose, const DynamicObstacles& dynamic,
            std::span<float> out) const;

  /// Adds N(0, stddev) to every ray that returned before max range, then clips to [0, max_range].
  void add_noise(std::span<float> ranges, double stddev, Rng& rng) const;

  /// For each ray, the distance from the sensor (at `sensor_in_base`, in the
  /// footprint's frame) to the footprint's boundary. A range shorter than this
  /// means something is inside the footprint.
  std::vector<float> threshold_scan(const Rect& footprint, Vec2 sensor_in_base = {}) const;

 private:
  void cast_dynamic(Vec2 origin, double heading, const Circle& bound, std::span<float> out,
                    const auto& intersect) const;

  LidarConfig config_;
  double increment_ = 0.0;
  std::vector<double> cos_;  ///< of the ray angles in the sensor frame
  std::vector<double> sin_;
};

}  // namespace hrlnav
