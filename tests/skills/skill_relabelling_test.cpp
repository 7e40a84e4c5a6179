#include "hrlnav/skills/skill_relabelling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include <torch/torch.h>

#include "../support/test_worlds.hpp"

namespace hrlnav {
namespace {

constexpr double kScale = 15.0;
constexpr double kCredit = 50.0;  // v_max / (1 - gamma) with the reference's 0.5 m/s and 0.99
const SkillVector kSkill{0.05, 0.2, 0.1, 0.03, 0.02};
constexpr float kGoal[2] = {5.5F, 4.5F};

/// Steps of real episodes in an 8 m room, as the phase-1 trainer stores them.
struct Recorded {
  std::vector<float> features, next_features, achieved, next_achieved, reward, terminal;
  std::vector<RewardTerms> terms;
  int n = 0;

  torch::Tensor t(const std::vector<float>& v, int cols) const { return torch::tensor(v).reshape({n, cols}); }
  learn::RelabelledTransitions with_goal(const torch::Tensor& goal) const {
    const int d = ObservationEncoding::kBaseFeatures + 5;
    return {t(features, d),
            t(next_features, d),
            t(achieved, kSkillAchievedDim),
            t(next_achieved, kSkillAchievedDim),
            torch::tensor(reward),
            torch::tensor(terminal),
            goal};
  }
};

/// Three episodes from the same start: steering to the goal (arrives), straight
/// into the wall (crashes), and weaving until the time limit; with `far`, one
/// episode driving 60 steps along a 30 m room towards a goal 26 m away (beyond the
/// goal-distance clip).
Recorded record(bool far = false) {
  const ObservationEncoding enc;
  Recorded rec;
  const auto features = [&](const Observation& o, std::vector<float>& out) {
    std::vector<float> f(ObservationEncoding::kBaseFeatures + 5);
    enc.encode_features(o, kSkill, f);
    out.insert(out.end(), f.begin(), f.end());
  };
  const auto pose = [](const Pose2& p, double goal_distance, std::vector<float>& out) {
    std::vector<float> a(kSkillAchievedDim);
    encode_achieved_pose_and_goal_distance(p, goal_distance, a);
    out.insert(out.end(), a.begin(), a.end());
  };
  for (int mode = far ? 3 : 0; mode < (far ? 4 : 3); ++mode) {
    NavEnv env =
        mode == 3
            ? NavEnv(testing::fixed_episode(testing::walled_room(600, 80), {2.0, 2.0, 0.0}, {28.0, 2.0}, 60))
            : NavEnv(testing::fixed_episode(testing::walled_room(160, 160),
                                            {2.0, 2.0, mode == 1 ? std::numbers::pi : 0.3}, {kGoal[0], kGoal[1]}, 80));
    Observation obs = env.reset(static_cast<std::uint64_t>(mode + 1));
    for (int k = 0;; ++k) {
      const Twist cmd = mode == 0   ? Twist{0.5, std::clamp(2.0 * obs.goal_angle, -0.64, 0.64)}
                        : mode == 1 ? Twist{0.5, 0.0}
                        : mode == 2 ? Twist{0.3, 0.6 * std::sin(0.2 * k)}
                                    : Twist{0.5, 0.05 * std::sin(0.3 * k)};
      features(obs, rec.features);
      pose(env.pose(), obs.goal_distance, rec.achieved);
      const StepResult r = env.step(cmd);
      features(r.observation, rec.next_features);
      pose(env.pose(), r.observation.goal_distance, rec.next_achieved);
      rec.reward.push_back(static_cast<float>(skill_reward(r.terms, kSkill, kScale, kCredit)));
      rec.terminal.push_back(r.terminated ? 1.0F : 0.0F);
      rec.terms.push_back(r.terms);
      ++rec.n;
      if (r.terminated || r.truncated) {
        if (mode == 3) break;
        EXPECT_EQ(r.info.success, mode == 0) << "mode " << mode;
        EXPECT_EQ(r.info.crash, mode == 1) << "mode " << mode;
        break;
      }
      obs = r.observation;
    }
  }
  return rec;
}

TEST(SkillRelabelling, TheEpisodesOwnGoalGivesBackTheStoredRewards) {
  const Recorded rec = record();
  const torch::Tensor goal = torch::tensor({kGoal[0], kGoal[1]}).repeat({rec.n, 1});
  const auto [reward, terminal] = relabelled_skill_reward(rec.with_goal(goal), {kScale, kCredit, 0.5});
  EXPECT_TRUE(torch::allclose(reward, torch::tensor(rec.reward), 1e-4, 2e-3)) << reward - torch::tensor(rec.reward);
  EXPECT_TRUE(torch::equal(terminal, torch::tensor(rec.terminal)));
}

TEST(SkillRelabelling, GoalsBeyondTheDistanceClipKeepTheirProgressReward) {
  // 26 m away the goal feature reads 20 m at every step; the progress the stored
  // rewards paid is still given back exactly.
  const Recorded rec = record(true);
  const int d = ObservationEncoding::kBaseFeatures + 5;
  EXPECT_TRUE(torch::allclose(rec.t(rec.features, d).select(1, 0), torch::full({rec.n}, 0.5F)));
  const torch::Tensor goal = torch::tensor({28.0F, 2.0F}).repeat({rec.n, 1});
  const auto [reward, terminal] = relabelled_skill_reward(rec.with_goal(goal), {kScale, kCredit, 0.5});
  EXPECT_TRUE(torch::allclose(reward, torch::tensor(rec.reward), 1e-4, 2e-3)) << reward - torch::tensor(rec.reward);
  EXPECT_GT(torch::tensor(rec.reward).abs().sum().item<double>(), 1.0) << "the episode did make progress";
}

TEST(SkillRelabelling, NewGoalsGetTheRewardTheEnvironmentWouldGive) {
  // Goal: each step's own next position (an arrival), or one point of the weaving
  // episode (reached there, not elsewhere).
  const Recorded rec = record();
  const ObservationEncoding enc;
  for (const bool arrive : {true, false}) {
    const torch::Tensor next = torch::tensor(rec.next_achieved).reshape({rec.n, kSkillAchievedDim});
    const torch::Tensor goal =
        arrive ? next.slice(1, 0, 2).clone() : next[rec.n - 20].slice(0, 0, 2).repeat({rec.n, 1});
    const auto [reward, terminal] = relabelled_skill_reward(rec.with_goal(goal), {kScale, kCredit, 0.5});
    int arrivals = 0;
    for (int i = 0; i < rec.n; ++i) {
      RewardTerms terms = rec.terms[static_cast<std::size_t>(i)];
      const auto at = [&](const std::vector<float>& p) {
        const auto row = static_cast<std::size_t>(kSkillAchievedDim * i);
        return std::hypot(p[row] - goal[i][0].item<double>(), p[row + 1] - goal[i][1].item<double>());
      };
      terms.progress = at(rec.achieved) - at(rec.next_achieved);
      terms.success = at(rec.next_achieved) < 0.5 && terms.crash == 0 ? 1.0 : 0.0;
      arrivals += static_cast<int>(terms.success);
      EXPECT_NEAR(reward[i].item<double>(), skill_reward(terms, kSkill, kScale, kCredit), 2e-3) << "step " << i;
      EXPECT_EQ(terminal[i].item<float>(), terms.success > 0 || terms.crash > 0 ? 1.0F : 0.0F) << "step " << i;
    }
    if (arrive)
      EXPECT_EQ(arrivals, rec.n - 1);  // all but the crash
    else
      EXPECT_GT(arrivals, 0);
  }
}

TEST(SkillRelabelling, ACrashRelabelledToWhereItHappenedIsNoArrival) {
  // A crash step's only "future" goal is the pose it crashed at: relabelled there it
  // gets the crash term and the progress towards that pose, no arrival, and stays terminal.
  const Recorded rec = record();
  int crash = -1;
  for (int i = 0; i < rec.n; ++i) {
    if (rec.terms[static_cast<std::size_t>(i)].crash > 0) crash = i;
  }
  ASSERT_GE(crash, 0);
  const torch::Tensor before = torch::tensor(rec.achieved).reshape({rec.n, kSkillAchievedDim})[crash];
  const torch::Tensor goal = torch::tensor(rec.next_achieved).reshape({rec.n, kSkillAchievedDim}).slice(1, 0, 2);
  const auto [reward, terminal] = relabelled_skill_reward(rec.with_goal(goal), {kScale, kCredit, 0.5});
  RewardTerms terms = rec.terms[static_cast<std::size_t>(crash)];
  terms.progress = std::hypot(before[0].item<double>() - goal[crash][0].item<double>(),
                              before[1].item<double>() - goal[crash][1].item<double>());
  terms.success = 0.0;
  EXPECT_NEAR(reward[crash].item<double>(), skill_reward(terms, kSkill, kScale, kCredit), 2e-3);
  EXPECT_LT(reward[crash].item<double>(), 5.0) << "no arrival: 15 * (1 + 0.1 * 50) = 90 more";
  EXPECT_EQ(terminal[crash].item<float>(), 1.0F);
}

TEST(SkillRelabelling, FeaturesMatchWhatTheEnvironmentReports) {
  const Recorded rec = record();
  const int d = ObservationEncoding::kBaseFeatures + 5;
  const torch::Tensor f = rec.t(rec.features, d);
  const torch::Tensor wiped = f.clone().index_fill_(1, torch::tensor({0, 1}), 7.0F);
  const torch::Tensor out =
      relabel_goal_features(wiped, rec.t(rec.achieved, kSkillAchievedDim),
                            torch::tensor({kGoal[0], kGoal[1]}).repeat({rec.n, 1}), ObservationEncoding{});
  EXPECT_TRUE(torch::allclose(out, f, 1e-5, 1e-5)) << "goal features recomputed, the rest untouched";
}

}  // namespace
}  // namespace hrlnav
