#include "hrlnav/agents/agent.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace hrlnav {
namespace {

TEST(Agents, SpecsCreateAgentsAndUnknownSpecsAreErrors) {
  for (const char* spec : {"idle", "random", "straight"}) EXPECT_EQ(make_agent(spec)->spec(), spec);
  EXPECT_THROW(make_agent("teleport"), std::invalid_argument);
}

TEST(Agents, RandomIsReproducibleAndWithinLimits) {
  const RobotConfig rc;
  auto a = make_agent("random", {rc, {}});
  auto b = a->clone();
  a->reset(5);
  b->reset(5);
  const Observation obs;
  for (int i = 0; i < 100; ++i) {
    const Twist ta = a->act(obs);
    EXPECT_EQ(ta, b->act(obs));
    EXPECT_GE(ta.v, rc.v_min);
    EXPECT_LE(ta.v, rc.v_max);
    EXPECT_LE(std::abs(ta.w), rc.w_max);
  }
}

TEST(Agents, StraightTurnsTowardsTheGoalFirst) {
  StraightAgent s{RobotConfig{}};
  Observation obs;
  obs.goal_angle = 1.5;
  Twist t = s.act(obs);
  EXPECT_EQ(t.v, 0.0);
  EXPECT_GT(t.w, 0.0);
  obs.goal_angle = -0.1;
  t = s.act(obs);
  EXPECT_EQ(t.v, 0.5);
  EXPECT_LT(t.w, 0.0);
  EXPECT_FALSE(s.explanation());
}

}  // namespace
}  // namespace hrlnav
