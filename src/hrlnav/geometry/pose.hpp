#pragma once
// 2D vectors, poses and angles (SI units: metres, radians).
#include <cmath>
#include <numbers>

namespace hrlnav {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  constexpr Vec2 operator+(Vec2 o) const noexcept { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const noexcept { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator*(double s) const noexcept { return {x * s, y * s}; }
  constexpr bool operator==(const Vec2&) const noexcept = default;
  constexpr double dot(Vec2 o) const noexcept { return x * o.x + y * o.y; }
  constexpr double cross(Vec2 o) const noexcept { return x * o.y - y * o.x; }
  double norm() const noexcept { return std::hypot(x, y); }
};

inline double distance(Vec2 a, Vec2 b) noexcept { return (a - b).norm(); }

/// Wraps an angle to [-pi, pi).
inline double wrap_angle(double a) noexcept {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  a = std::fmod(a + std::numbers::pi, two_pi);
  if (a < 0.0) a += two_pi;
  return a - std::numbers::pi;
}

/// A rigid 2D pose: position and heading (x forward in the body frame).
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  constexpr Vec2 position() const noexcept { return {x, y}; }
  constexpr bool operator==(const Pose2&) const noexcept = default;

  /// Body-frame point -> world frame.
  Vec2 transform(Vec2 p) const noexcept {
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    return {x + c * p.x - s * p.y, y + s * p.x + c * p.y};
  }
  /// World-frame point -> body frame.
  Vec2 inverse_transform(Vec2 p) const noexcept {
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    const double dx = p.x - x;
    const double dy = p.y - y;
    return {c * dx + s * dy, -s * dx + c * dy};
  }
};

}  // namespace hrlnav
