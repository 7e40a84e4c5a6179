#include "hrlnav/skills/skill_vector.hpp"

#include <gtest/gtest.h>

#include "hrlnav/skills/observation_encoding.hpp"
#include "hrlnav/skills/skill_agent.hpp"

#include "support/expect_input_error.hpp"

namespace hrlnav {
namespace {

TEST(SkillVector, NamedSkillsAreThePapers) {
  EXPECT_EQ(parse_skill("goal-oriented"), (SkillVector{0, 0.2, 0.1, 0, 0}));
  EXPECT_EQ(parse_skill("socially-aware"), (SkillVector{0.1, 0, 0, 0.1, 0.2}));
  EXPECT_EQ(parse_skill("safe"), (SkillVector{0.2, 0, 0, 0.1, 0.1}));
  EXPECT_EQ(parse_skill("mild"), (SkillVector{0.1, 0.1, 0.1, 0.2, 0}));
  EXPECT_EQ(parse_skill("w=0.05,0.1,0,0.2,0.15"), (SkillVector{0.05, 0.1, 0, 0.2, 0.15}));
}

TEST(SkillVector, MalformedSkillsAreRefused) {
  for (const char* bad : {"fast", "w=0.1,0.1", "w=0.1,0.1,0.1,0.1,0.1,0.1", "w=0.1,x,0,0,0", "w=0.3,0,0,0,0",
                          "w=-0.1,0,0,0,0", "w=nan,0,0,0,0", ""}) {
    EXPECT_THROW(parse_skill(bad), std::invalid_argument) << bad;
  }
}

TEST(SkillVector, RandomSkillsStayInTheirBounds) {
  Rng rng(1);
  SkillVector lo{0, 0, 0, 0, 0}, hi{0, 0, 0, 0, 0};
  for (int k = 0; k < 1000; ++k) {
    const SkillVector w = random_skill(rng);
    for (std::size_t i = 0; i < 5; ++i) {
      EXPECT_GE(w[i], 0.0);
      EXPECT_LT(w[i], 0.2);
      hi[i] = std::max(hi[i], w[i]);
    }
  }
  for (double h : hi) EXPECT_GT(h, 0.19);  // the whole range is used
  const SkillVector fixed = random_skill(rng, {0.1, 0.2, 0, 0, 0}, {0.1, 0.2, 0, 0, 0});
  EXPECT_EQ(fixed, (SkillVector{0.1, 0.2, 0, 0, 0}));
  (void)lo;
}

TEST(SkillReward, WeighsEachTermAsTheReference) {
  RewardTerms t;
  t.progress = 0.1;
  t.forward = 0.5;
  t.rotation = 0.25;
  t.discomfort = 0.4;
  const SkillVector w{0.2, 0.1, 0.05, 0.2, 0.15};
  EXPECT_NEAR(skill_reward(t, w), 15 * (0.1 * 0.1 + 0.05 * 0.5 - 0.2 * 0.25 - 0.15 * 0.4), 1e-12);
  t.success = 1;
  EXPECT_NEAR(skill_reward(t, {0, 0, 0, 0, 0}), 15.0, 1e-12);
  t = {};
  t.crash = 1;
  EXPECT_NEAR(skill_reward(t, w, 10.0), -2.0, 1e-12);
}

TEST(SkillReward, ThePenaltyRateIsTheRotationAndDiscomfortTermsWeighted) {
  RewardTerms t;
  t.rotation = 0.25;
  t.discomfort = 0.5;
  t.forward = 0.5;
  t.progress = 0.1;
  EXPECT_DOUBLE_EQ(skill_penalty_rate(t, {0.2, 0.2, 0.2, 0.1, 0.2}), 0.1 * 0.25 + 0.2 * 0.5);
  EXPECT_DOUBLE_EQ(skill_penalty_rate(t, {0.2, 0.2, 0.2, 0.0, 0.0}), 0.0);
}

TEST(SkillReward, ArrivalCreditIsPaidOnlyOnSuccessAndScalesWithTheForwardWeight) {
  RewardTerms t;
  t.forward = 0.5;
  t.progress = 0.1;
  const SkillVector w{0, 0.2, 0.1, 0, 0};
  EXPECT_DOUBLE_EQ(skill_reward(t, w, 15.0, 50.0), skill_reward(t, w, 15.0, 0.0)) << "no success, no credit";
  t.success = 1;
  EXPECT_NEAR(skill_reward(t, w, 15.0, 50.0) - skill_reward(t, w, 15.0, 0.0), 15 * 0.1 * 50, 1e-9);
  EXPECT_NEAR(skill_reward(t, {0, 0.2, 0, 0, 0}, 15.0, 50.0), skill_reward(t, {0, 0.2, 0, 0, 0}, 15.0, 0.0), 1e-12)
      << "a skill without the forward term is unchanged";
}

TEST(ObservationEncoding, NormalisesAsTheReference) {
  ObservationEncoding e;
  Observation o;
  o.scan = {0.0F, 3.0F, 6.0F, 25.0F};
  o.goal_distance = 10.0;
  o.goal_angle = -1.25;
  o.velocity = {0.5, -0.64};
  std::vector<float> scan(4), f(9);
  e.encode_scan(o, scan);
  EXPECT_EQ(scan, (std::vector<float>{-0.5F, 0.0F, 0.5F, 0.5F}));  // clipped at 6 m
  e.encode_features(o, SkillVector{0, 0.1, 0.2, 0.05, 0.2}, f);
  EXPECT_FLOAT_EQ(f[0], 0.0F);    // 10/20 - 0.5
  EXPECT_FLOAT_EQ(f[1], -1.25F);  // heading as is
  EXPECT_FLOAT_EQ(f[2], 0.5F);    // v = v_max
  EXPECT_FLOAT_EQ(f[3], -0.5F);   // w = -w_max
  EXPECT_FLOAT_EQ(f[4], -0.5F);
  EXPECT_FLOAT_EQ(f[5], 0.0F);
  EXPECT_FLOAT_EQ(f[6], 0.5F);
  EXPECT_FLOAT_EQ(f[7], -0.25F);
  // A robot backing up (a recovery, below v_min) is shown at the range's end, as
  // standing: the networks never saw a speed outside [v_min, v_max].
  o.velocity = {-0.2, 0.0};
  e.encode_features(o, std::nullopt, f);
  EXPECT_FLOAT_EQ(f[2], -0.5F);
}

TEST(ObservationEncoding, GoalsBeyondTheClipReadAsTheClipAndOldPoliciesKeepNone) {
  ObservationEncoding e;
  std::vector<float> f(2);
  e.encode_goal(57.0, 0.3, f);
  EXPECT_FLOAT_EQ(f[0], 0.5F) << "57 m reads as 20 m, the farthest phase 1 trains on";
  e.encode_goal(12.0, 0.3, f);
  EXPECT_FLOAT_EQ(f[0], 12.0F / 20.0F - 0.5F);
  // A policy file from before the clip records none: it reads distances as it was trained.
  nlohmann::json info = skill_policy_info(e);
  EXPECT_DOUBLE_EQ(info.at("goal_distance_clip").get<double>(), 20.0);
  info.erase("goal_distance_clip");
  const ObservationEncoding old = encoding_from_policy_info(info, "old_skills.pt");
  old.encode_goal(57.0, 0.3, f);
  EXPECT_FLOAT_EQ(f[0], 57.0F / 20.0F - 0.5F);
  info["goal_distance_clip"] = -1.0;
  testing::expect_input_error([&] { (void)encoding_from_policy_info(info, "bad.pt"); }, "bad.pt",
                              "info.goal_distance_clip", info.dump());
}

TEST(ObservationEncoding, PolicyInfoOutOfItsBoundsIsNamed) {
  const nlohmann::json good = skill_policy_info(ObservationEncoding{});
  const auto expect_refused = [&](const std::string& key, const nlohmann::json& value) {
    nlohmann::json info = good;
    info[key] = value;
    testing::expect_input_error([&] { (void)encoding_from_policy_info(info, "bad.pt"); }, "bad.pt", "info." + key,
                                key + " = " + value.dump());
  };
  expect_refused("v_max", 1e9);
  expect_refused("v_min", 5.0);  // above v_max
  expect_refused("w_max", 0.0);
  expect_refused("scan_clip", -6.0);
  expect_refused("goal_distance_scale", 0.0);
  expect_refused("skill_names", nlohmann::json::array({"crash"}));
  EXPECT_NO_THROW((void)encoding_from_policy_info(good, "good.pt"));
}

TEST(ObservationEncoding, ActionsMapOntoTheRobotLimitsAndBack) {
  ObservationEncoding e;
  const Twist lo = e.action_to_twist(-1, -1), hi = e.action_to_twist(1, 1), mid = e.action_to_twist(0, 0);
  EXPECT_DOUBLE_EQ(lo.v, e.robot.v_min);
  EXPECT_DOUBLE_EQ(hi.v, e.robot.v_max);
  EXPECT_DOUBLE_EQ(lo.w, -e.robot.w_max);
  EXPECT_DOUBLE_EQ(mid.w, 0.0);
  const Twist over = e.action_to_twist(3, -7);  // clamped, never beyond the limits
  EXPECT_DOUBLE_EQ(over.v, e.robot.v_max);
  EXPECT_DOUBLE_EQ(over.w, -e.robot.w_max);
  const auto back = e.twist_to_action({0.125, 0.32});
  EXPECT_FLOAT_EQ(back[0], -0.5F);
  EXPECT_FLOAT_EQ(back[1], 0.5F);
}

}  // namespace
}  // namespace hrlnav
