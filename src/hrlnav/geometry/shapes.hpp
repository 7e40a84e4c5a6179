#pragma once
// Shapes the LiDAR can see besides the static map (pedestrian bodies, legs, other
// robots), and analytic ray intersection with them.
#include <array>
#include <cmath>
#include <limits>

#include "hrlnav/geometry/pose.hpp"

namespace hrlnav {

inline constexpr double kNoHit = std::numeric_limits<double>::infinity();

/// Axis-aligned rectangle in some local frame: x in [x_min, x_max], y in [y_min, y_max].
struct Rect {
  double x_min = 0.0;
  double x_max = 0.0;
  double y_min = 0.0;
  double y_max = 0.0;

  constexpr bool contains(Vec2 p) const noexcept {
    return p.x >= x_min && p.x <= x_max && p.y >= y_min && p.y <= y_max;
  }
  /// Corners in counter-clockwise order, starting at (x_min, y_min).
  std::array<Vec2, 4> corners() const noexcept {
    return {Vec2{x_min, y_min}, Vec2{x_max, y_min}, Vec2{x_max, y_max}, Vec2{x_min, y_max}};
  }
};

struct Circle {
  Vec2 center;
  double radius = 0.0;
};

/// A rectangle `local` (in its own frame) placed at `pose` in the world.
struct OrientedBox {
  Pose2 pose;
  Rect local;
};

/// Distance along the unit direction `dir` from `origin` to the first point of the
/// circle; 0 if the origin is inside; kNoHit if the ray misses.
double ray_intersect(Vec2 origin, Vec2 dir, const Circle& c) noexcept;

/// Same for an oriented box.
double ray_intersect(Vec2 origin, Vec2 dir, const OrientedBox& b) noexcept;

/// For an origin inside `r`, the distance along unit `dir` to where the ray leaves
/// `r` (its boundary). Used to turn footprints into per-ray threshold scans.
double ray_exit_distance(Vec2 origin, Vec2 dir, const Rect& r) noexcept;

/// Squared distance from p to the rectangle (0 inside or on it); cheap enough for
/// hot loops that only compare distances.
inline double squared_distance_to_rect(Vec2 p, const Rect& r) noexcept {
  const double dx = p.x < r.x_min ? r.x_min - p.x : (p.x > r.x_max ? p.x - r.x_max : 0.0);
  const double dy = p.y < r.y_min ? r.y_min - p.y : (p.y > r.y_max ? p.y - r.y_max : 0.0);
  return dx * dx + dy * dy;
}

/// Distance from p to the rectangle (0 inside or on it).
inline double distance_to_rect(Vec2 p, const Rect& r) noexcept { return std::sqrt(squared_distance_to_rect(p, r)); }

/// A circle around the box's four corners: cheap culling of rays.
Circle bounding_circle(const OrientedBox& b) noexcept;

}  // namespace hrlnav
