#pragma once
// Training configurations of the PPO baselines (YAML; presets configs/<method>_<name>.yaml):
// PPO's hyper-parameters, the method's reward and inputs, the iteration schedule,
// environments and evaluation. Defaults are the cited papers' (configs/long_paper.yaml,
// configs/gring_paper.yaml say which).
#include <memory>
#include <string>

#include "hrlnav/baselines/gring_baseline.hpp"
#include "hrlnav/baselines/long_baseline.hpp"
#include "hrlnav/learn/ppo.hpp"
#include "hrlnav/skills/goal_curriculum.hpp"

namespace hrlnav {

struct BaselineTrainingConfig {
  std::string source;           ///< file it came from
  std::string method = "long";  ///< "long" or "gring"
  learn::PpoConfig ppo;
  LongSettings long_settings;    ///< frames and reward (method long)
  GringSettings gring_settings;  ///< resolution and reward (method gring)
  int iterations = 150;
  /// Environment steps per PPO update, all environments together (Long et al.'s T_max).
  int steps_per_iteration = 8000;
  int envs = 16;  ///< parallel environments
  std::string scenario = "training";
  /// Near goals first, widening to the scenario's range; its length counts iterations.
  GoalCurriculum goal_curriculum;
  int eval_every = 10;  ///< iterations between evaluations (0: never)
  int eval_episodes = 20;
  int threads = 0;  ///< torch and environment threads (0: all cores)

  /// The method these settings describe, for a robot of these limits.
  std::unique_ptr<BaselineMethod> make_method(const RobotConfig& robot) const;
};

/// `method` is "long" or "gring"; `name` a preset (configs/<method>_<name>.yaml) or a YAML
/// file. Unknown keys and bad values are InputErrors naming the file and key.
BaselineTrainingConfig load_baseline_config(const std::string& method, const std::string& name);
BaselineTrainingConfig parse_baseline_config(const std::string& method, const std::string& yaml_text,
                                             const std::string& source);

}  // namespace hrlnav
