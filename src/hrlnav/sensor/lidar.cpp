#include "hrlnav/sensor/lidar.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hrlnav {

Lidar::Lidar(const LidarConfig& config) : config_(config) {
  if (config_.rays < 1) throw std::invalid_argument("LidarConfig: rays must be >= 1");
  if (!(config_.fov > 0.0) || config_.fov > 2.0 * std::numbers::pi + 1e-9) {
    throw std::invalid_argument("LidarConfig: fov must be in (0, 2*pi]");
  }
  if (!(config_.max_range > 0.0)) throw std::invalid_argument("LidarConfig: max_range must be positive");
  const bool full_circle = config_.fov >= 2.0 * std::numbers::pi - 1e-9;
  increment_ = full_circle || config_.rays == 1 ? config_.fov / config_.rays : config_.fov / (config_.rays - 1);
  cos_.resize(static_cast<std::size_t>(config_.rays));
  sin_.resize(static_cast<std::size_t>(config_.rays));
  for (int i = 0; i < config_.rays; ++i) {
    cos_[static_cast<std::size_t>(i)] = std::cos(angle(i));
    sin_[static_cast<std::size_t>(i)] = std::sin(angle(i));
  }
}

void Lidar::cast_dynamic(Vec2 origin, double heading, const Circle& bound, std::span<float> out,
                         const auto& intersect) const {
  const double c = std::cos(heading);
  const double s = std::sin(heading);
  const auto n = static_cast<int>(out.size());
  const auto test_ray = [&](int i) {
    const auto k = static_cast<std::size_t>(i);
    const Vec2 dir{c * cos_[k] - s * sin_[k], s * cos_[k] + c * sin_[k]};
    const double t = intersect(origin, dir);
    if (t < out[k]) out[k] = static_cast<float>(t);
  };
  const Vec2 rel = bound.center - origin;
  const double dist = rel.norm();
  if (dist <= bound.radius) {  // sensor inside the bounding circle: test every ray
    for (int i = 0; i < n; ++i) test_ray(i);
    return;
  }
  if (dist - bound.radius >= config_.max_range) return;
  // Only rays within the angular span of the bounding circle can hit.
  const double centre_angle = wrap_angle(std::atan2(rel.y, rel.x) - heading);
  const double half = std::asin(bound.radius / dist);
  const auto first = static_cast<int>(std::floor((centre_angle - half - config_.first_angle) / increment_));
  const auto last = static_cast<int>(std::ceil((centre_angle + half - config_.first_angle) / increment_));
  const bool full_circle = config_.fov >= 2.0 * std::numbers::pi - 1e-9;
  for (int j = first; j <= last; ++j) {
    int i = j;
    if (full_circle) {
      i %= n;
      if (i < 0) i += n;
    } else if (i < 0 || i >= n) {
      continue;
    }
    test_ray(i);
  }
}

void Lidar::scan(const GridRayCaster& map, const Pose2& pose, const DynamicObstacles& dynamic,
                 std::span<float> out) const {
  if (out.size() != static_cast<std::size_t>(config_.rays))
    throw std::invalid_argument("Lidar::scan: wrong output size");
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  const Vec2 origin = pose.position();
  thread_local std::vector<Vec2> dirs;
  thread_local std::vector<double> ranges;
  dirs.resize(out.size());
  ranges.resize(out.size());
  for (std::size_t i = 0; i < out.size(); ++i) dirs[i] = {c * cos_[i] - s * sin_[i], s * cos_[i] + c * sin_[i]};
  map.cast_many(origin, dirs, config_.max_range, ranges);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<float>(ranges[i]);
  for (const Circle& circle : dynamic.circles) {
    cast_dynamic(origin, pose.theta, circle, out, [&](Vec2 o, Vec2 d) { return ray_intersect(o, d, circle); });
  }
  for (const OrientedBox& box : dynamic.boxes) {
    cast_dynamic(origin, pose.theta, bounding_circle(box), out,
                 [&](Vec2 o, Vec2 d) { return ray_intersect(o, d, box); });
  }
}

void Lidar::add_noise(std::span<float> ranges, double stddev, Rng& rng) const {
  const auto max_range = static_cast<float>(config_.max_range);
  for (float& r : ranges) {
    if (r >= max_range) continue;
    r = std::clamp(static_cast<float>(r + rng.normal(0.0, stddev)), 0.0F, max_range);
  }
}

std::vector<float> Lidar::threshold_scan(const Rect& footprint, Vec2 sensor_in_base) const {
  if (!footprint.contains(sensor_in_base)) throw std::invalid_argument("threshold_scan: sensor outside the footprint");
  std::vector<float> out(static_cast<std::size_t>(config_.rays));
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = static_cast<float>(ray_exit_distance(sensor_in_base, {cos_[i], sin_[i]}, footprint));
  }
  return out;
}

}  // namespace hrlnav
