#include "hrlnav/crowd/orca.hpp"

#include "hrlnav/core/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace hrlnav {
namespace {

TEST(Orca, UnconstrainedAgentTakesItsPreferredVelocityWithinMaxSpeed) {
  const Vec2 v = orca_velocity({0, 0}, {0, 0}, 0.3, {0.4, 0.1}, 1.0, {}, {}, {});
  EXPECT_NEAR(v.x, 0.4, 1e-12);
  EXPECT_NEAR(v.y, 0.1, 1e-12);
  const Vec2 fast = orca_velocity({0, 0}, {0, 0}, 0.3, {3.0, 4.0}, 1.0, {}, {}, {});
  EXPECT_NEAR(fast.norm(), 1.0, 1e-9);
  EXPECT_NEAR(fast.x, 0.6, 1e-9);
}

/// Simulates agents walking to their goals with ORCA; returns the smallest gap
/// (distance minus both radii) seen between any two.
double simulate(std::vector<Vec2> pos, const std::vector<Vec2>& goals, double radius, int steps,
                std::vector<Vec2>* final_pos = nullptr) {
  const double dt = 0.2;
  const double speed = 0.6;
  std::vector<Vec2> vel(pos.size());
  double min_gap = 1e9;
  Rng rng(1);
  for (int s = 0; s < steps; ++s) {
    std::vector<Vec2> next(pos.size());
    for (std::size_t i = 0; i < pos.size(); ++i) {
      std::vector<OrcaNeighbour> nbs;
      for (std::size_t j = 0; j < pos.size(); ++j) {
        if (j != i) nbs.push_back({pos[j], vel[j], radius, 0.5});
      }
      Vec2 pref = goals[i] - pos[i];
      if (pref.norm() > speed) pref = pref * (speed / pref.norm());
      // A little noise on the preferred velocity, as pedestrians get: without it
      // reciprocal agents can settle into a slowly rotating jam.
      const double a = rng.uniform(0, 2 * std::numbers::pi);
      pref = pref + Vec2{std::cos(a), std::sin(a)} * rng.uniform(0, 0.05);
      next[i] = orca_velocity(pos[i], vel[i], radius, pref, speed, nbs, {}, {.dt = dt});
    }
    for (std::size_t i = 0; i < pos.size(); ++i) {
      vel[i] = next[i];
      pos[i] = pos[i] + vel[i] * dt;
    }
    for (std::size_t i = 0; i < pos.size(); ++i) {
      for (std::size_t j = i + 1; j < pos.size(); ++j)
        min_gap = std::min(min_gap, distance(pos[i], pos[j]) - 2 * radius);
    }
  }
  if (final_pos != nullptr) *final_pos = pos;
  return min_gap;
}

TEST(Orca, HeadOnAgentsPassWithoutTouching) {
  std::vector<Vec2> end;
  const double gap = simulate({{-5, 0.01}, {5, 0}}, {{5, 0}, {-5, 0}}, 0.3, 120, &end);
  EXPECT_GE(gap, -1e-6);
  EXPECT_LT(distance(end[0], {5, 0}), 0.3);  // and both arrive
  EXPECT_LT(distance(end[1], {-5, 0}), 0.3);
}

TEST(Orca, CircleSwapOfEightAgents) {
  std::vector<Vec2> start;
  std::vector<Vec2> goals;
  for (int i = 0; i < 8; ++i) {
    const double a = 2 * std::numbers::pi * i / 8;
    start.push_back({4 * std::cos(a), 4 * std::sin(a)});
    goals.push_back({-4 * std::cos(a), -4 * std::sin(a)});
  }
  std::vector<Vec2> end;
  const double gap = simulate(start, goals, 0.3, 300, &end);
  EXPECT_GE(gap, -0.02);  // ORCA is collision-free up to the discretisation
  int arrived = 0;
  for (std::size_t i = 0; i < end.size(); ++i) arrived += distance(end[i], goals[i]) < 0.5 ? 1 : 0;
  EXPECT_GE(arrived, 7);
}

TEST(Orca, StaticObstacleIsNeverEntered) {
  Vec2 p{-3, 0.05};
  Vec2 v;
  const OrcaObstacle wall[] = {{{0, 0}, 0.5}};
  double min_gap = 1e9;
  for (int s = 0; s < 100; ++s) {
    v = orca_velocity(p, v, 0.3, Vec2{3, 0} - p, 0.6, {}, wall, {.dt = 0.2});
    p = p + v * 0.2;
    min_gap = std::min(min_gap, distance(p, wall[0].position) - 0.8);
  }
  EXPECT_GE(min_gap, -1e-6);
  EXPECT_GT(p.x, 1.0);  // it went around
}

TEST(Orca, FullResponsibilityAvoidsANonReactiveMover) {
  // A robot drives straight through; the pedestrian alone must avoid it.
  Vec2 p{0, 0};
  Vec2 v;
  Vec2 robot{-4, 0};
  const Vec2 robot_v{0.5, 0};
  double min_gap = 1e9;
  for (int s = 0; s < 80; ++s) {
    const OrcaNeighbour nb[] = {{robot, robot_v, 0.6, 1.0}};
    v = orca_velocity(p, v, 0.3, {0, 0}, 0.6, nb, {}, {.dt = 0.2});
    p = p + v * 0.2;
    robot = robot + robot_v * 0.2;
    min_gap = std::min(min_gap, distance(p, robot) - 0.9);
  }
  EXPECT_GE(min_gap, -1e-6);
}

}  // namespace
}  // namespace hrlnav
