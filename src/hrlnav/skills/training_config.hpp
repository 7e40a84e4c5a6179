#pragma once
// Training configurations (YAML), shared by both phases: the SAC
// hyper-parameters, the epoch schedule, replay, environments and evaluation.
// Presets live in configs/ ("paper", "cpu"); any file with the same keys works.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hrlnav/learn/sac.hpp"
#include "hrlnav/skills/goal_curriculum.hpp"

namespace YAML {
class Node;
}

namespace hrlnav {

struct TrainingConfig {
  std::string source;  ///< file it came from
  learn::SacConfig sac;
  int epochs = 121;
  int steps_per_epoch = 5000;  ///< environment steps (all environments together)
  int updates_per_epoch = 1000;
  int warmup_steps = 5000;  ///< uniform random actions before the policy acts
  /// A fine-tuning run (TrainOptions::init_policy) trains only its fresh critics
  /// for this many updates before the loaded actor learns too. The warm-up's random
  /// actions stay: a critic that has seen only the loaded actor's actions misjudges
  /// the others, and the actor, following it, collapses (docs/TRAINING.md).
  int critic_warmup_updates = 0;
  std::int64_t replay_capacity = 5'000'000;
  /// Keep the buffer with every checkpoint, so that a resumed run carries on with
  /// the same data (large: ~1.1 KB per transition).
  bool save_replay = true;
  int envs = 8;  ///< parallel environments
  std::string scenario = "training";
  double reward_scale = 15.0;
  /// Phase 1: success also pays the forward term the episode forgoes by ending,
  /// w_forward * v_max / (1 - gamma) (skill_reward). Off in the reference.
  bool arrival_credit = false;
  /// Phase 1: a crash that ends the episode also pays the per-step penalties it escapes,
  /// scale * (w_rotation * w^2 + w_discomfort * p) / (1 - gamma) at the rate of the step
  /// before it, so that crashing is never a cheaper way out than staying (our
  /// extension; off in the reference, where a crash costs at most 15 * 0.2 and one step
  /// in the discomfort zone as much; docs/TRAINING.md).
  bool crash_pays_penalties = false;
  /// Phase 2: a crash step costs this much on top of its -1, so that the high level
  /// learns that a crash (forgiven in training, a failure in evaluation) is worse
  /// than a slow step. 0 in the reference, which prices a crash only by lost time.
  double crash_cost = 0.0;
  /// A crash ends the episode, as it does in evaluation. Unset: the reference's choice,
  /// crash_ends_episode_for(). Phase 1 with false puts the robot back where it was and
  /// goes on, so that no crash ends the per-step penalties (docs/TRAINING.md); phase 2
  /// with true needs crash_cost >= 1, and crash_cost = gamma / (1 - gamma) makes a crash
  /// worth exactly what never arriving is.
  std::optional<bool> crash_ends_episode;
  /// Near goals first, widening to the scenario's range (off in the reference).
  GoalCurriculum goal_curriculum;
  int eval_every = 5;  ///< epochs between evaluations (0: never)
  int eval_episodes = 20;
  std::string eval_skill = "goal-oriented";  ///< phase 1: the skill evaluated during training
  /// Phase 1: each episode's skill weight i ~ U[skill_low[i], skill_high[i]]
  /// (the paper: U[0, 0.2] for all five; equal bounds train one fixed skill).
  std::array<double, 5> skill_low{0, 0, 0, 0, 0};
  std::array<double, 5> skill_high{0.2, 0.2, 0.2, 0.2, 0.2};
  /// Share of sampled transitions whose goal is relabelled (HER, "future").
  /// Unset: 0.8 in phase 2 (the paper), none in phase 1 (the paper relabels no
  /// low-level goals); her_ratio_for() applies the default.
  std::optional<double> her_ratio;
  /// The first epoch (counted from 1, as the logs count) whose updates relabel goals;
  /// the achieved goals are stored from the start, so the buffer serves it. Later than
  /// 1: the family first learns from its own goals alone, as models/skills_long.pt did
  /// for 67 epochs (docs/TRAINING.md).
  int her_from_epoch = 1;
  /// Phase 2: the high level also sees where the robot was this many steps ago, for
  /// each lag (TravelMemory, our extension); empty, the paper's: it sees what its low
  /// level sees. Phase 1 refuses it.
  std::vector<int> travel_memory;
  /// Torch and environment threads. 0: all cores, with the updates' thread count
  /// chosen by measurement each epoch (fewer on a busy machine; learn::ThreadTuner);
  /// N: fixed, for bit-reproducible runs.
  int threads = 0;
};

/// Whether a crash ends a training episode of `phase` ("low" or "high"): the config's
/// choice, else the reference's (phase 1 ends it, phase 2 puts the robot back).
bool crash_ends_episode_for(const TrainingConfig& config, const std::string& phase);

/// The share of relabelled goals for `phase` ("low" or "high"), defaults applied.
double her_ratio_for(const TrainingConfig& config, const std::string& phase);

/// The preset directory: $HRLNAV_CONFIGS if set, else an installed copy
/// (PREFIX/share/hrlnav/configs), else the source tree's configs/.
std::filesystem::path configs_dir();

/// The file a config name means: `name` itself where it is a path or has an extension,
/// else the preset configs/<kind>_<name>.yaml (InputError if there is none).
std::filesystem::path config_file(const std::string& kind, const std::string& name);

/// `phase` is "low" or "high"; `name` a preset ("paper", "cpu": configs/<phase>_<name>.yaml)
/// or a YAML file. Unknown keys and bad values are InputErrors naming file and key.
TrainingConfig load_training_config(const std::string& phase, const std::string& name);
TrainingConfig parse_training_config(const std::string& yaml_text, const std::string& source);

class YamlReader;
/// `yaml_text` parsed as a config file's top-level mapping; the reader's InputError otherwise.
YAML::Node load_config_mapping(const YamlReader& reader, const std::string& yaml_text);
/// A goal curriculum's YAML mapping at `key`: {<length_key>: N, start: [min, max]}
/// (the length counted in the trainer's unit: epochs, iterations).
GoalCurriculum read_goal_curriculum(const YamlReader& reader, const YAML::Node& node, const std::string& key,
                                    const std::string& length_key);

}  // namespace hrlnav
