#pragma once
// The CI learning task: SAC must learn to reach a near goal in an empty room. If SAC,
// the replay buffer, the skill reward, the observation encoding or the distributed
// collection is broken, the robot does not learn it (tests/skills/learning_test.cpp,
// tests/distributed/mpi_learning_test.cpp).
#include <filesystem>
#include <memory>

#include "hrlnav/eval/evaluation.hpp"
#include "hrlnav/learn/policy.hpp"
#include "hrlnav/skills/skill_agent.hpp"
#include "support/training_fixtures.hpp"

namespace hrlnav::testing {

/// The test room without obstacles, without scan noise, 20 s per episode.
inline Scenario near_goal_room() {
  Scenario s = small_room();
  s.name = "near-goal room";
  s.source = "learning_test";
  s.env.outdoor.obstacles = 0;
  s.env.max_steps = 100;
  s.env.noise_std_max = 0.0;
  return s;
}

/// About a minute of phase-1 training on 2 cores.
inline TrainingConfig learning_task() {
  TrainingConfig c;
  c.source = "learning_test";
  c.sac.network = {8, 64, 64};
  c.sac.batch_size = 64;
  c.sac.actor_lr = c.sac.critic_lr = c.sac.alpha_lr = 1e-3;
  c.sac.tau = 0.01;
  c.sac.initial_alpha = 0.1;
  c.epochs = 14;
  c.steps_per_epoch = 500;
  c.updates_per_epoch = 500;
  c.warmup_steps = 1000;
  c.replay_capacity = 100000;
  c.envs = 4;
  c.eval_every = 0;
  // One fixed skill without a forward-speed bonus, so that reaching the goal is
  // the optimal behaviour (a forward bonus can make circling pay more).
  c.skill_low = c.skill_high = {0.1, 0.2, 0.0, 0.0, 0.0};
  c.threads = 2;
  return c;
}

/// The trained skill on 50 episodes the training never saw; a pass is success >= 0.9.
inline EvalSummary evaluate_learning_task(const std::filesystem::path& policy_file) {
  const Scenario room = near_goal_room();
  auto policy = std::make_shared<const learn::Policy>(learn::Policy::load(policy_file));
  const SkillAgent agent(policy, parse_skill("w=0.1,0.2,0,0,0"), "skill", room.env.lidar.rays);
  EvalOptions eo;
  eo.episodes = 50;
  eo.seed = 12345;
  eo.progress = false;
  eo.jobs = 2;
  return summarize(evaluate(room, agent, eo));
}

}  // namespace hrlnav::testing
