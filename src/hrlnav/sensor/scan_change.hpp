#pragma once
// Whether something moved near a robot that stands (nearly) still: each scan's
// points are carried back into the frame of the scan taken when the robot came to
// rest (a stopped robot may still creep a few centimetres and turn a little) and
// compared with the ranges it saw there. A door jamb does not move; a person stepping
// round the robot does. No tracking: the robot is at rest, which is when it matters.
#include <vector>

#include "hrlnav/geometry/pose.hpp"
#include "hrlnav/geometry/shapes.hpp"
#include "hrlnav/sensor/lidar.hpp"

namespace hrlnav {

struct ScanChangeConfig {
  /// Where changes count, in the robot (sensor) frame: by default the 1.5 m ahead of
  /// the collision footprint's nose, 1 m to either side (where it would drive next).
  Rect region{0.6, 2.1, -1.0, 1.0};
  double change_m = 0.3;  ///< a ray has changed if its range differs by more (noise is <= 0.05 m)
  int min_rays = 3;       ///< this many changed rays in the region (a leg 2 m off spans about 8)
};

/// Throws std::invalid_argument naming the field if a value is out of range.
void validate(const ScanChangeConfig& config);

class ScanChangeDetector {
 public:
  explicit ScanChangeDetector(const LidarConfig& lidar, const ScanChangeConfig& config = {});

  /// Takes `scan` as the reference: the robot has come to rest where it was taken.
  void rest(const std::vector<float>& scan);
  void clear() noexcept { reference_.clear(); }
  bool has_reference() const noexcept { return !reference_.empty(); }

  /// Whether `scan`, taken with the robot at `moved` in the frame of the reference
  /// (where it was at rest()), shows a change in the region: at least min_rays rays
  /// whose point (now or in the reference) lies in it and lies more than change_m off
  /// what the reference saw in that direction (or a ray either side of it: an edge
  /// may move by a ray). False without a reference or for a scan of another size.
  bool changed(const std::vector<float>& scan, const Pose2& moved) const;

  const ScanChangeConfig& config() const noexcept { return config_; }

 private:
  bool in_region(Vec2 p) const { return config_.region.contains(p); }
  /// Ray index `j` round the circle for a full field of view, else clamped to it.
  int wrapped(int j) const noexcept;
  /// The reference ray nearest `bearing`, or -1 outside a partial field of view.
  int ray_towards(double bearing) const;

  ScanChangeConfig config_;
  Lidar lidar_;
  bool full_circle_ = false;
  std::vector<float> reference_;
};

}  // namespace hrlnav
