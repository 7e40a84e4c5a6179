#include "hrlnav/report/notable_moments.hpp"

#include <gtest/gtest.h>

namespace hrlnav {
namespace {

PoseContext at(double clearance, double width, double pedestrian, double goal) {
  return {clearance, width, pedestrian, goal};
}

TEST(NotableMoments, PicksOneOfEachKindInTimeOrder) {
  const std::vector<PoseContext> episode = {
      at(1.0, 6.0, -1, 20),    // 0
      at(4.5, 12., 6.0, 18),   // 1: the most open, nobody near
      at(3.0, 9.0, 5.0, 16),   // 2
      at(0.9, 2.0, 4.0, 14),   // 3: the narrowest, nobody near
      at(0.8, 2.4, 0.6, 12),   // 4: a pedestrian 0.6 m away (narrow too, but not pedestrian-free)
      at(1.5, 5.0, 1.2, 10),   // 5
      at(2.0, 7.0, 4.0, 2.5),  // 6: first pose near the goal
      at(2.0, 7.0, 4.0, 1.0),  // 7
      at(2.0, 7.0, 4.0, 0.4),  // 8: the last pose has no explanation
  };
  const auto moments = notable_moments(episode);
  ASSERT_EQ(moments.size(), 4U);
  EXPECT_EQ(moments[0].pose, 1U);
  EXPECT_EQ(moments[0].what, "open space");
  EXPECT_EQ(moments[1].pose, 3U);
  EXPECT_EQ(moments[1].what, "narrow passage");
  EXPECT_EQ(moments[2].pose, 4U);
  EXPECT_EQ(moments[2].what, "crowd");
  EXPECT_EQ(moments[3].pose, 6U);
  EXPECT_EQ(moments[3].what, "near goal");
}

TEST(NotableMoments, KindsWhoseConditionNeverHoldsAreLeftOut) {
  // A short episode in a wide, empty hall that never gets near the goal.
  const std::vector<PoseContext> episode = {at(3.0, 10, -1, 15), at(3.5, 11, -1, 14), at(3.2, 10, -1, 13)};
  const auto moments = notable_moments(episode);
  ASSERT_EQ(moments.size(), 1U);
  EXPECT_EQ(moments[0].what, "open space");
  EXPECT_EQ(moments[0].pose, 1U);
  EXPECT_TRUE(notable_moments({}).empty());
  EXPECT_TRUE(notable_moments({at(5, 10, -1, 2)}).empty()) << "a single pose has no explanation";
}

TEST(NotableMoments, NearTheGoalOnlyNearGoalCounts) {
  // Everything happens within 3 m of the goal: open, narrow and crowded poses there
  // are read as "near goal", the first of them.
  const std::vector<PoseContext> episode = {at(4.0, 12, -1, 2.9), at(0.5, 1.5, 0.3, 2.0), at(1, 3, -1, 0.5)};
  const auto moments = notable_moments(episode);
  ASSERT_EQ(moments.size(), 1U);
  EXPECT_EQ(moments[0].what, "near goal");
  EXPECT_EQ(moments[0].pose, 0U);
}

}  // namespace
}  // namespace hrlnav
