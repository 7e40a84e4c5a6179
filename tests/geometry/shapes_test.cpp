#include "hrlnav/geometry/shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hrlnav/core/random.hpp"

namespace hrlnav {
namespace {

/// Marches along the ray in tiny steps: slow but obviously right.
template <typename Inside>
double march(Vec2 o, Vec2 d, const Inside& inside, double max = 20.0) {
  const double step = 1e-4;
  for (double t = 0; t < max; t += step) {
    if (inside(o + d * t)) return t;
  }
  return kNoHit;
}

TEST(WrapAngle, IntoMinusPiPi) {
  EXPECT_NEAR(wrap_angle(3 * std::numbers::pi), -std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrap_angle(-3.5 * std::numbers::pi), 0.5 * std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrap_angle(0.3), 0.3, 1e-15);
  for (double a = -20; a < 20; a += 0.37) {
    const double w = wrap_angle(a);
    EXPECT_GE(w, -std::numbers::pi);
    EXPECT_LT(w, std::numbers::pi);
    EXPECT_NEAR(std::remainder(w - a, 2 * std::numbers::pi), 0.0, 1e-9);
  }
}

TEST(Pose2, TransformInverts) {
  const Pose2 p{1.0, -2.0, 0.7};
  const Vec2 q{0.3, 4.0};
  const Vec2 back = p.inverse_transform(p.transform(q));
  EXPECT_NEAR(back.x, q.x, 1e-12);
  EXPECT_NEAR(back.y, q.y, 1e-12);
}

TEST(RayIntersect, CircleAgainstMarching) {
  Rng rng(3);
  for (int i = 0; i < 200; ++i) {
    const Circle c{{rng.uniform(-3, 3), rng.uniform(-3, 3)}, rng.uniform(0.05, 1.0)};
    const double a = rng.uniform(-std::numbers::pi, std::numbers::pi);
    const Vec2 d{std::cos(a), std::sin(a)};
    const Vec2 o{rng.uniform(-3, 3), rng.uniform(-3, 3)};
    const double exact = ray_intersect(o, d, c);
    const double ref = march(o, d, [&](Vec2 p) { return (p - c.center).norm() <= c.radius; });
    if (std::isinf(ref)) {
      EXPECT_TRUE(std::isinf(exact)) << i;
    } else {
      EXPECT_NEAR(exact, ref, 2e-4) << i;
    }
  }
}

TEST(RayIntersect, OrientedBoxAgainstMarching) {
  Rng rng(4);
  for (int i = 0; i < 200; ++i) {
    const OrientedBox b{{rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3)},
                        {-rng.uniform(0.1, 0.5), rng.uniform(0.1, 0.5), -rng.uniform(0.1, 0.5), rng.uniform(0.1, 0.5)}};
    const double a = rng.uniform(-std::numbers::pi, std::numbers::pi);
    const Vec2 d{std::cos(a), std::sin(a)};
    const Vec2 o{rng.uniform(-3, 3), rng.uniform(-3, 3)};
    const double exact = ray_intersect(o, d, b);
    const double ref = march(o, d, [&](Vec2 p) { return b.local.contains(b.pose.inverse_transform(p)); });
    if (std::isinf(ref)) {
      EXPECT_TRUE(std::isinf(exact)) << i;
    } else {
      EXPECT_NEAR(exact, ref, 2e-4) << i;
    }
  }
}

TEST(RayIntersect, OriginInsideIsZero) {
  EXPECT_EQ(ray_intersect({0, 0}, {1, 0}, Circle{{0.1, 0}, 0.5}), 0.0);
  EXPECT_EQ(ray_intersect({0, 0}, {1, 0}, OrientedBox{{0, 0, 1.0}, {-1, 1, -1, 1}}), 0.0);
}

TEST(RayExitDistance, RectangleBoundary) {
  const Rect r{-0.7, 0.6, -0.6, 0.6};
  EXPECT_NEAR(ray_exit_distance({0, 0}, {1, 0}, r), 0.6, 1e-12);
  EXPECT_NEAR(ray_exit_distance({0, 0}, {-1, 0}, r), 0.7, 1e-12);
  EXPECT_NEAR(ray_exit_distance({0, 0}, {0, 1}, r), 0.6, 1e-12);
  const double s = std::sqrt(0.5);
  EXPECT_NEAR(ray_exit_distance({0, 0}, {s, s}, r), 0.6 / s, 1e-12);
}

TEST(BoundingCircle, ContainsAllCorners) {
  const OrientedBox b{{1, 2, 0.4}, {-0.3, 0.5, -0.1, 0.2}};
  const Circle c = bounding_circle(b);
  for (const Vec2& corner : b.local.corners())
    EXPECT_LE((b.pose.transform(corner) - c.center).norm(), c.radius + 1e-12);
}

}  // namespace
}  // namespace hrlnav
