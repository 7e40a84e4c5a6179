#pragma once
// LONG training configurations (YAML; presets configs/long_<name>.yaml): PPO's
// hyper-parameters (Long et al. 2018, Table I, by default), LONG's reward and inputs,
// the iteration schedule, environments and evaluation.
#include <string>

#include "hrlnav/baselines/long_reward.hpp"
#include "hrlnav/learn/ppo.hpp"
#include "hrlnav/skills/goal_curriculum.hpp"

namespace hrlnav {

struct LongTrainingConfig {
  std::string source;  ///< file it came from
  learn::PpoConfig ppo;
  LongReward reward;
  int frames = 3;  ///< consecutive scans the policy sees
  int iterations = 150;
  /// Environment steps per PPO update, all environments together (Long et al.'s T_max).
  int steps_per_iteration = 8000;
  int envs = 16;  ///< parallel environments
  std::string scenario = "training";
  /// Near goals first, widening to the scenario's range; its length counts iterations.
  GoalCurriculum goal_curriculum;
  int eval_every = 10;  ///< iterations between evaluations (0: never)
  int eval_episodes = 20;
  /// Torch and environment threads (0: all cores).
  int threads = 0;
};

/// `name`: a preset (configs/long_<name>.yaml) or a YAML file. Unknown keys and bad
/// values are InputErrors naming the file and key.
LongTrainingConfig load_long_config(const std::string& name);
LongTrainingConfig parse_long_config(const std::string& yaml_text, const std::string& source);

}  // namespace hrlnav
