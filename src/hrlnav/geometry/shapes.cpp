#include "hrlnav/geometry/shapes.hpp"

#include <algorithm>
#include <cmath>

namespace hrlnav {

double ray_intersect(Vec2 origin, Vec2 dir, const Circle& c) noexcept {
  const Vec2 m = origin - c.center;
  const double cc = m.dot(m) - c.radius * c.radius;
  if (cc <= 0.0) return 0.0;
  const double b = m.dot(dir);
  if (b >= 0.0) return kNoHit;  // outside and pointing away
  const double disc = b * b - cc;
  if (disc < 0.0) return kNoHit;
  return -b - std::sqrt(disc);
}

double ray_intersect(Vec2 origin, Vec2 dir, const OrientedBox& box) noexcept {
  // Slab test in the box frame.
  const Vec2 o = box.pose.inverse_transform(origin);
  const double c = std::cos(box.pose.theta);
  const double s = std::sin(box.pose.theta);
  const Vec2 d{c * dir.x + s * dir.y, -s * dir.x + c * dir.y};
  if (box.local.contains(o)) return 0.0;
  double t_near = 0.0;
  double t_far = kNoHit;
  const double lo[2] = {box.local.x_min, box.local.y_min};
  const double hi[2] = {box.local.x_max, box.local.y_max};
  const double oo[2] = {o.x, o.y};
  const double dd[2] = {d.x, d.y};
  for (int axis = 0; axis < 2; ++axis) {
    if (dd[axis] == 0.0) {
      if (oo[axis] < lo[axis] || oo[axis] > hi[axis]) return kNoHit;
      continue;
    }
    const double inv = 1.0 / dd[axis];
    double t0 = (lo[axis] - oo[axis]) * inv;
    double t1 = (hi[axis] - oo[axis]) * inv;
    if (t0 > t1) std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
    if (t_near > t_far) return kNoHit;
  }
  return t_near;
}

double ray_exit_distance(Vec2 origin, Vec2 dir, const Rect& r) noexcept {
  double t = kNoHit;
  if (dir.x > 0.0) t = std::min(t, (r.x_max - origin.x) / dir.x);
  if (dir.x < 0.0) t = std::min(t, (r.x_min - origin.x) / dir.x);
  if (dir.y > 0.0) t = std::min(t, (r.y_max - origin.y) / dir.y);
  if (dir.y < 0.0) t = std::min(t, (r.y_min - origin.y) / dir.y);
  return std::max(t, 0.0);
}

Circle bounding_circle(const OrientedBox& b) noexcept {
  const Vec2 centre_local{(b.local.x_min + b.local.x_max) * 0.5, (b.local.y_min + b.local.y_max) * 0.5};
  const double r = 0.5 * std::hypot(b.local.x_max - b.local.x_min, b.local.y_max - b.local.y_min);
  return {b.pose.transform(centre_local), r};
}

}  // namespace hrlnav
