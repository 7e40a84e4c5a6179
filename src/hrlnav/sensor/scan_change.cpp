#include "hrlnav/sensor/scan_change.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hrlnav {

void validate(const ScanChangeConfig& c) {
  const auto fail = [](const std::string& field, const std::string& why) {
    throw std::invalid_argument("scan change: " + field + " " + why);
  };
  const Rect& r = c.region;
  if (!std::isfinite(r.x_min) || !std::isfinite(r.x_max) || !std::isfinite(r.y_min) || !std::isfinite(r.y_max) ||
      !(r.x_min < r.x_max) || !(r.y_min < r.y_max)) {
    fail("region", "must be a finite rectangle with x_min < x_max and y_min < y_max");
  }
  if (!(c.change_m > 0.0) || !std::isfinite(c.change_m)) fail("change_m", "must be a positive number of metres");
  if (c.min_rays < 1) fail("min_rays", "must be at least 1");
}

namespace {

const ScanChangeConfig& validated(const ScanChangeConfig& c) {
  validate(c);
  return c;
}

}  // namespace

ScanChangeDetector::ScanChangeDetector(const LidarConfig& lidar, const ScanChangeConfig& config)
    : config_(validated(config)), lidar_(lidar), full_circle_(lidar.fov >= 2.0 * std::numbers::pi - 1e-9) {}

void ScanChangeDetector::rest(const std::vector<float>& scan) { reference_ = scan; }

int ScanChangeDetector::wrapped(int j) const noexcept {
  const int n = lidar_.rays();
  return full_circle_ ? ((j % n) + n) % n : std::clamp(j, 0, n - 1);
}

int ScanChangeDetector::ray_towards(double bearing) const {
  const int i = static_cast<int>(std::lround((bearing - lidar_.config().first_angle) / lidar_.increment()));
  return full_circle_ || (i >= 0 && i < lidar_.rays()) ? wrapped(i) : -1;
}

bool ScanChangeDetector::changed(const std::vector<float>& scan, const Pose2& moved) const {
  const int n = lidar_.rays();
  if (reference_.empty() || scan.size() != reference_.size() || scan.size() != static_cast<std::size_t>(n))
    return false;
  const auto ref = [&](int j) { return static_cast<double>(reference_[static_cast<std::size_t>(wrapped(j))]); };
  int count = 0;
  for (int i = 0; i < n; ++i) {
    const Vec2 now = lidar_.ray_point(i, scan[static_cast<std::size_t>(i)]);
    const Vec2 there = moved.transform(now);  // the same point in the reference frame
    const int j = ray_towards(std::atan2(there.y, there.x));
    if (j < 0) continue;
    const double range = there.norm();
    const double off = std::min({std::abs(ref(j - 1) - range), std::abs(ref(j) - range), std::abs(ref(j + 1) - range)});
    if (off <= config_.change_m) continue;
    if (in_region(now) || in_region(moved.inverse_transform(lidar_.ray_point(j, ref(j))))) {
      if (++count >= config_.min_rays) return true;
    }
  }
  return false;
}

}  // namespace hrlnav
