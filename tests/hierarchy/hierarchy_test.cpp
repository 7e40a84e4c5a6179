#include <gtest/gtest.h>

#include <filesystem>
#include <future>

#include <torch/torch.h>

#include "hrlnav/hierarchy/goal_relabelling.hpp"
#include "hrlnav/hierarchy/hierarchy_trainer.hpp"
#include "hrlnav/hierarchy/hrl_agent.hpp"
#include "hrlnav/learn/policy.hpp"
#include "hrlnav/skills/skill_trainer.hpp"
#include "support/expect_input_error.hpp"
#include "support/thread_link.hpp"
#include "support/training_fixtures.hpp"

namespace hrlnav {
namespace {

Scenario room() { return testing::small_room(); }
TrainingConfig tiny(int epochs) { return testing::tiny_training(epochs); }

std::filesystem::path train_low(const std::string& name, std::uint64_t seed) {
  TrainOptions o;
  o.out = std::filesystem::temp_directory_path() / ("hrlnav_hierarchy_test_" + name);
  std::filesystem::remove_all(o.out);
  o.seed = seed;
  o.progress = false;
  (void)train_skills(tiny(1), room(), o);
  return o.out / "policy.pt";
}

TEST(GoalRelabelling, RewardIsZeroOnlyWithinTheTolerance) {
  const torch::Tensor pose = torch::tensor({{0.0F, 0.0F, 1.0F}, {3.0F, 4.0F, 0.0F}, {1.0F, 1.0F, -2.0F}});
  const torch::Tensor goal = torch::tensor({{0.3F, 0.3F}, {3.0F, 5.2F}, {1.0F, 1.0F}});
  const auto [reward, terminal] = goal_reward(pose, goal, 0.5);
  EXPECT_TRUE(torch::equal(reward, torch::tensor({0.0F, -1.0F, 0.0F})));
  EXPECT_TRUE(torch::equal(terminal, torch::tensor({1.0F, 0.0F, 1.0F})));
}

TEST(GoalRelabelling, RelabelledTransitionsGetTheRightRewards) {
  // A robot driving along x: pose x = t / 10. Relabelled goals are later poses of
  // the same episode; the reward is 0 exactly when the next pose is within 0.25 m.
  ObservationEncoding e;
  learn::ReplayBuffer buffer({1, 4, 5, 3}, 1000, 1);
  const std::vector<float> scan = {0.0F}, action = {0, 0, 0, 0, 0};
  const auto obs = [&](int t, std::vector<float>& f, std::vector<float>& a) {
    f = {0.0F, 0.0F, 0.0F, 0.0F};
    a = {static_cast<float>(t) / 10.0F, 0.0F, 0.0F};
    return learn::ObservationView{scan, f, a};
  };
  std::vector<float> f, a;
  buffer.begin_episode(0, obs(0, f, a));
  for (int t = 1; t <= 30; ++t) buffer.add_step(0, action, -1.0F, false, obs(t, f, a), t == 30);
  const learn::GoalRelabelling her = goal_relabelling(1.0, e, 0.25);
  Rng rng(3);
  const learn::TransitionBatch b = buffer.sample(500, rng, &her);
  int reached = 0;
  for (int i = 0; i < 500; ++i) {
    // Goal distance from the observation: (d + 0.5) * 20; next pose is 0.1 m further.
    const double d_next = (b.next_features[i][0].item<float>() + 0.5) * e.goal_distance_scale;
    const bool arrive = d_next < 0.25;
    EXPECT_EQ(b.reward[i].item<float>(), arrive ? 0.0F : -1.0F) << d_next;
    EXPECT_EQ(b.terminal[i].item<float>(), arrive ? 1.0F : 0.0F);
    reached += arrive ? 1 : 0;
  }
  EXPECT_GT(reached, 20);  // goals one step ahead are common enough to test both cases
}

TEST(GoalRelabelling, RelabelledRewardsKeepTheCrashCost) {
  // Stored: a crash step (cost 5) and a plain step, both short of their goal, and an
  // arrival. Under new goals the crash keeps its cost and arrival is rescored.
  EXPECT_EQ(step_reward(false, true, 5.0), -6.0);
  EXPECT_EQ(step_reward(true, false, 5.0), 0.0);
  learn::RelabelledTransitions t;
  t.next_achieved = torch::tensor({{0.0F, 0.0F, 0.0F}, {0.0F, 0.0F, 0.0F}, {2.0F, 0.0F, 0.0F}, {2.0F, 0.0F, 0.0F}});
  t.reward = torch::tensor({-6.0F, -6.0F, -1.0F, 0.0F});
  t.terminal = torch::tensor({0.0F, 0.0F, 0.0F, 1.0F});
  t.goal = torch::tensor({{0.1F, 0.0F}, {5.0F, 0.0F}, {2.0F, 0.2F}, {9.0F, 9.0F}});
  const auto [reward, terminal] = relabelled_goal_reward(t, 0.5);
  EXPECT_TRUE(torch::equal(reward, torch::tensor({-5.0F, -6.0F, 0.0F, -1.0F})));
  EXPECT_TRUE(torch::equal(terminal, torch::tensor({1.0F, 0.0F, 1.0F, 0.0F})));
}

TEST(GoalRelabelling, ACrashThatEndedItsEpisodeStaysTerminalUnderAnyGoal) {
  // Crash rule cost 99, ending: stored a crash short of its goal (-100, terminal), a
  // crash on arrival (-99, terminal), an arrival (0, terminal) and a plain step.
  const CrashRule rule{99.0, true};
  EXPECT_EQ(step_reward(false, true, rule.cost), -100.0);
  learn::RelabelledTransitions t;
  t.next_achieved = torch::tensor({{0.0F, 0.0F, 0.0F},
                                   {0.0F, 0.0F, 0.0F},
                                   {0.0F, 0.0F, 0.0F},
                                   {2.0F, 0.0F, 0.0F},
                                   {2.0F, 0.0F, 0.0F},
                                   {2.0F, 0.0F, 0.0F}});
  t.reward = torch::tensor({-100.0F, -100.0F, -99.0F, 0.0F, 0.0F, -1.0F});
  t.terminal = torch::tensor({1.0F, 1.0F, 1.0F, 1.0F, 1.0F, 0.0F});
  t.goal = torch::tensor({{5.0F, 0.0F}, {0.1F, 0.0F}, {5.0F, 0.0F}, {9.0F, 9.0F}, {2.0F, 0.1F}, {2.0F, 0.2F}});
  const auto [reward, terminal] = relabelled_goal_reward(t, 0.5, rule);
  EXPECT_TRUE(torch::equal(reward, torch::tensor({-100.0F, -99.0F, -100.0F, -1.0F, 0.0F, 0.0F}))) << reward;
  EXPECT_TRUE(torch::equal(terminal, torch::tensor({1.0F, 1.0F, 1.0F, 0.0F, 1.0F, 1.0F}))) << terminal;
  // Without the rule the same stored crash would read as an arrival and lose its end.
  const auto [reward_reference, terminal_reference] = relabelled_goal_reward(t, 0.5);
  EXPECT_EQ(terminal_reference[0].item<float>(), 0.0F);
}

TEST(Hierarchy, SkillFromActionMapsOntoTheSkillRange) {
  const float lo[5] = {-1, -1, -1, -1, -1}, hi[5] = {1, 1, 1, 1, 1}, mid[5] = {0, 0.5F, -0.5F, 2, -3};
  EXPECT_EQ(skill_from_action(lo), (SkillVector{0, 0, 0, 0, 0}));
  EXPECT_EQ(skill_from_action(hi), (SkillVector{0.2, 0.2, 0.2, 0.2, 0.2}));
  const SkillVector w = skill_from_action(mid);
  EXPECT_DOUBLE_EQ(w[0], 0.1);
  EXPECT_DOUBLE_EQ(w[1], 0.15);
  EXPECT_DOUBLE_EQ(w[3], 0.2);  // clamped
  EXPECT_DOUBLE_EQ(w[4], 0.0);
}

TEST(Hierarchy, TrainingNeverChangesTheLowLevel) {
  const std::filesystem::path low = train_low("frozen", 1);
  const std::string before = learn::Policy::load(low).fingerprint();
  TrainOptions o;
  o.out = std::filesystem::temp_directory_path() / "hrlnav_hierarchy_test_high";
  std::filesystem::remove_all(o.out);
  o.progress = false;
  const TrainSummary s = train_hierarchy(tiny(2), room(), low, o);
  EXPECT_EQ(s.updates, 10);
  const learn::Policy high = learn::Policy::load(o.out / "policy.pt");
  EXPECT_EQ(high.info().at("low_fingerprint"), before);
  EXPECT_EQ(learn::Policy::load(low).fingerprint(), before);
  // The low level's outputs carry no gradient even for inputs that want one.
  const learn::Policy frozen = learn::Policy::load(low);
  const torch::Tensor signal = torch::rand({3, 512}, torch::requires_grad());
  EXPECT_FALSE(frozen.act(signal, torch::rand({3, 9}, torch::requires_grad())).requires_grad());

  // The hierarchical agent drives and explains with the five named weights.
  AgentContext context;
  const auto agent = make_navigation_agent("hrl:" + (o.out / "policy.pt").string(), context);
  NavEnv env(room().env);
  const Twist cmd = agent->act(env.reset(4));
  EXPECT_TRUE(std::isfinite(cmd.v) && std::isfinite(cmd.w));
  const auto ex = agent->explanation();
  ASSERT_TRUE(ex.has_value());
  EXPECT_EQ(ex->names, (std::vector<std::string>{"crash", "progress", "forward", "rotation", "discomfort"}));
  for (double w : ex->values) {
    EXPECT_GE(w, 0.0);
    EXPECT_LE(w, 0.2);
  }
}

TEST(Hierarchy, TwoProcessesCollectTheHighLevelsStepsReproducibly) {
  const std::filesystem::path low = train_low("ranks", 2);
  const auto train_on_two_ranks = [&](const std::string& name) {
    const testing::ThreadLinks links(2);
    TrainOptions learner;
    learner.out = std::filesystem::temp_directory_path() / ("hrlnav_hierarchy_test_" + name);
    std::filesystem::remove_all(learner.out);
    learner.progress = false;
    learner.link = &links.rank(0);
    TrainOptions collector = learner;
    collector.out = learner.out.string() + "_collector";
    collector.link = &links.rank(1);
    auto collecting = std::async(std::launch::async, [&] { return train_hierarchy(tiny(2), room(), low, collector); });
    const TrainSummary s = train_hierarchy(tiny(2), room(), low, learner);
    (void)collecting.get();
    EXPECT_EQ(s.env_steps, 2 * 60) << "each epoch's 60 steps, half on each process";
    EXPECT_EQ(s.collector_steps, 60);
    EXPECT_FALSE(std::filesystem::exists(collector.out));
    return learn::Policy::load(learner.out / "policy.pt").fingerprint();
  };
  EXPECT_EQ(train_on_two_ranks("ranks_a"), train_on_two_ranks("ranks_b"));
}

TEST(Hierarchy, EndingEpisodesAtACrashNeedsACrashCost) {
  const std::filesystem::path low = train_low("crash_cost", 1);
  TrainOptions o;
  o.out = std::filesystem::temp_directory_path() / "hrlnav_hierarchy_test_high_crash_cost";
  std::filesystem::remove_all(o.out);
  o.progress = false;
  TrainingConfig c = tiny(1);
  c.source = "high.yaml";
  c.crash_ends_episode = true;
  c.crash_cost = 0.5;
  testing::expect_input_error([&] { (void)train_hierarchy(c, room(), low, o); }, "high.yaml", "env.crash_cost",
                              "a crash must cost more than a step");
}

TEST(Hierarchy, AMismatchedLowLevelIsRefused) {
  const std::filesystem::path low_a = train_low("a", 1), low_b = train_low("b", 2);
  TrainOptions o;
  o.out = std::filesystem::temp_directory_path() / "hrlnav_hierarchy_test_pair";
  std::filesystem::remove_all(o.out);
  o.progress = false;
  (void)train_hierarchy(tiny(1), room(), low_a, o);
  const std::string high = (o.out / "policy.pt").string();
  testing::expect_input_error([&] { (void)make_navigation_agent("hrl:" + high + ":" + low_b.string()); }, high,
                              "info.low_fingerprint", "other skill family");
  EXPECT_NO_THROW((void)make_navigation_agent("hrl:" + high + ":" + low_a.string()));
  // Resuming phase 2 on another low level is refused too.
  o.resume = true;
  testing::expect_input_error([&] { (void)train_hierarchy(tiny(2), room(), low_b, o); }, high, "info.low_fingerprint",
                              "resume on other skills");
  // A skill family is not a high-level policy.
  testing::expect_input_error([&] { (void)make_navigation_agent("hrl:" + low_a.string()); }, low_a.string(),
                              "info.kind", "low as high");
}

}  // namespace
}  // namespace hrlnav
