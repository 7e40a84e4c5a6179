#include "hrlnav/skills/training_config.hpp"

#include "hrlnav/core/file_reading.hpp"
#include "hrlnav/core/install_paths.hpp"
#include "hrlnav/scenario/yaml_reader.hpp"

#ifndef HRLNAV_CONFIGS_DIR
#define HRLNAV_CONFIGS_DIR "configs"
#endif

namespace hrlnav {

std::filesystem::path configs_dir() { return data_dir("HRLNAV_CONFIGS", "configs", HRLNAV_CONFIGS_DIR); }

bool crash_ends_episode_for(const TrainingConfig& config, const std::string& phase) {
  return config.crash_ends_episode.value_or(phase == "low");
}

double her_ratio_for(const TrainingConfig& config, const std::string& phase) {
  return config.her_ratio.value_or(phase == "high" ? 0.8 : 0.0);
}

YAML::Node load_config_mapping(const YamlReader& r, const std::string& yaml_text) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    r.fail("yaml", "cannot parse: " + std::string(e.what()));
  }
  if (!root.IsMap()) r.fail("", "expected a mapping of settings");
  return root;
}

GoalCurriculum read_goal_curriculum(const YamlReader& r, const YAML::Node& node, const std::string& key,
                                    const std::string& length_key) {
  r.only_keys(node, key, {length_key, "start"});
  GoalCurriculum gc;
  if (node[length_key]) gc.epochs = r.integer(node[length_key], key + "." + length_key);
  if (gc.epochs < 0) r.fail(key + "." + length_key, "must not be negative");
  if (node["start"]) {
    const std::vector<double> v = r.numbers(node["start"], key + ".start", 2, 2);
    if (!(v[0] >= 0.0) || !(v[1] > v[0])) r.fail(key + ".start", "need [min, max] with 0 <= min < max");
    gc.start_min = v[0];
    gc.start_max = v[1];
  }
  return gc;
}

TrainingConfig parse_training_config(const std::string& yaml_text, const std::string& source) {
  const YamlReader r(source);
  const YAML::Node root = load_config_mapping(r, yaml_text);
  r.only_keys(root, "",
              {"sac", "schedule", "replay", "env", "skills", "eval", "her_ratio", "her_from_epoch", "threads",
               "travel_memory"});
  TrainingConfig c;
  c.source = source;
  if (const YAML::Node n = root["sac"]) {
    r.only_keys(n, "sac",
                {"actor_lr", "critic_lr", "alpha_lr", "tau", "gamma", "batch_size", "initial_alpha", "auto_entropy",
                 "target_entropy", "channels", "encoder_hidden", "hidden", "encoder_precision", "anchor_weight",
                 "anchor_decay_updates", "n_step", "shared_encoder"});
    learn::SacConfig& s = c.sac;
    if (n["actor_lr"]) s.actor_lr = r.number_in(n["actor_lr"], "sac.actor_lr", 1e-8, 1.0);
    if (n["critic_lr"]) s.critic_lr = r.number_in(n["critic_lr"], "sac.critic_lr", 1e-8, 1.0);
    if (n["alpha_lr"]) s.alpha_lr = r.number_in(n["alpha_lr"], "sac.alpha_lr", 1e-8, 1.0);
    if (n["tau"]) s.tau = r.number_in(n["tau"], "sac.tau", 1e-8, 1.0);
    if (n["gamma"]) s.gamma = r.number_in(n["gamma"], "sac.gamma", 0.0, 1.0);
    if (n["batch_size"]) s.batch_size = r.positive_integer(n["batch_size"], "sac.batch_size");
    if (n["initial_alpha"]) s.initial_alpha = r.number_in(n["initial_alpha"], "sac.initial_alpha", 1e-8, 1e3);
    if (n["auto_entropy"]) s.auto_entropy = r.boolean(n["auto_entropy"], "sac.auto_entropy");
    if (n["shared_encoder"]) s.shared_encoder = r.boolean(n["shared_encoder"], "sac.shared_encoder");
    if (n["target_entropy"]) s.target_entropy = r.number(n["target_entropy"], "sac.target_entropy");
    if (n["channels"]) s.network.channels = r.positive_integer(n["channels"], "sac.channels");
    if (n["encoder_hidden"]) s.network.encoder_hidden = r.positive_integer(n["encoder_hidden"], "sac.encoder_hidden");
    if (n["hidden"]) s.network.hidden = r.positive_integer(n["hidden"], "sac.hidden");
    if (n["anchor_weight"]) s.anchor_weight = r.number_in(n["anchor_weight"], "sac.anchor_weight", 0.0, 1e6);
    if (n["n_step"]) {
      s.n_step = r.positive_integer(n["n_step"], "sac.n_step");
      if (s.n_step > 1000) r.fail("sac.n_step", "must be at most 1000");
    }
    if (n["anchor_decay_updates"])
      s.anchor_decay_updates = r.positive_integer(n["anchor_decay_updates"], "sac.anchor_decay_updates");
    if (n["encoder_precision"]) {
      const std::string text = r.text(n["encoder_precision"], "sac.encoder_precision");
      try {
        s.encoder_precision = learn::parse_precision(text);
      } catch (const std::invalid_argument& e) {
        r.fail("sac.encoder_precision", e.what());
      }
    }
  }
  if (const YAML::Node n = root["schedule"]) {
    r.only_keys(n, "schedule",
                {"epochs", "steps_per_epoch", "updates_per_epoch", "warmup_steps", "critic_warmup_updates"});
    if (n["epochs"]) c.epochs = r.positive_integer(n["epochs"], "schedule.epochs");
    if (n["steps_per_epoch"]) c.steps_per_epoch = r.positive_integer(n["steps_per_epoch"], "schedule.steps_per_epoch");
    if (n["updates_per_epoch"]) c.updates_per_epoch = r.integer(n["updates_per_epoch"], "schedule.updates_per_epoch");
    if (c.updates_per_epoch < 0) r.fail("schedule.updates_per_epoch", "must not be negative");
    if (n["warmup_steps"]) c.warmup_steps = r.integer(n["warmup_steps"], "schedule.warmup_steps");
    if (c.warmup_steps < 0) r.fail("schedule.warmup_steps", "must not be negative");
    if (n["critic_warmup_updates"])
      c.critic_warmup_updates = r.integer(n["critic_warmup_updates"], "schedule.critic_warmup_updates");
    if (c.critic_warmup_updates < 0) r.fail("schedule.critic_warmup_updates", "must not be negative");
  }
  if (const YAML::Node n = root["replay"]) {
    r.only_keys(n, "replay", {"capacity", "save_with_checkpoint"});
    if (n["capacity"]) {
      const double cap = r.number(n["capacity"], "replay.capacity");
      if (cap < 1000 || cap > 1e9 || cap != static_cast<double>(static_cast<std::int64_t>(cap))) {
        r.fail("replay.capacity", "must be an integer in [1000, 1e9]");
      }
      c.replay_capacity = static_cast<std::int64_t>(cap);
    }
    if (n["save_with_checkpoint"]) c.save_replay = r.boolean(n["save_with_checkpoint"], "replay.save_with_checkpoint");
  }
  if (const YAML::Node n = root["env"]) {
    r.only_keys(n, "env",
                {"envs", "scenario", "reward_scale", "arrival_credit", "crash_cost", "crash_ends_episode",
                 "crash_pays_penalties", "goal_curriculum"});
    if (n["envs"]) c.envs = r.positive_integer(n["envs"], "env.envs");
    if (n["scenario"]) c.scenario = r.text(n["scenario"], "env.scenario");
    if (n["reward_scale"]) c.reward_scale = r.number_in(n["reward_scale"], "env.reward_scale", 1e-6, 1e6);
    if (n["arrival_credit"]) c.arrival_credit = r.boolean(n["arrival_credit"], "env.arrival_credit");
    if (n["crash_pays_penalties"])
      c.crash_pays_penalties = r.boolean(n["crash_pays_penalties"], "env.crash_pays_penalties");
    if (n["crash_cost"]) c.crash_cost = r.number_in(n["crash_cost"], "env.crash_cost", 0.0, 1e6);
    if (n["crash_ends_episode"]) c.crash_ends_episode = r.boolean(n["crash_ends_episode"], "env.crash_ends_episode");
    if (const YAML::Node g = n["goal_curriculum"])
      c.goal_curriculum = read_goal_curriculum(r, g, "env.goal_curriculum", "epochs");
  }
  if (const YAML::Node n = root["skills"]) {
    r.only_keys(n, "skills", {"low", "high"});
    for (const auto& [key, bounds] : {std::pair{"low", &c.skill_low}, std::pair{"high", &c.skill_high}}) {
      if (!n[key]) continue;
      const std::vector<double> v = r.numbers(n[key], std::string("skills.") + key, 5, 5);
      for (std::size_t i = 0; i < 5; ++i) {
        if (v[i] < 0 || v[i] > 0.2) r.fail(std::string("skills.") + key, "weights must be in [0, 0.2]");
        (*bounds)[i] = v[i];
      }
    }
    for (std::size_t i = 0; i < 5; ++i) {
      if (c.skill_low[i] > c.skill_high[i]) r.fail("skills", "low must not exceed high");
    }
  }
  if (const YAML::Node n = root["eval"]) {
    r.only_keys(n, "eval", {"every", "episodes", "skill"});
    if (n["every"]) c.eval_every = r.integer(n["every"], "eval.every");
    if (c.eval_every < 0) r.fail("eval.every", "must not be negative");
    if (n["episodes"]) c.eval_episodes = r.positive_integer(n["episodes"], "eval.episodes");
    if (n["skill"]) c.eval_skill = r.text(n["skill"], "eval.skill");
  }
  if (root["her_ratio"]) c.her_ratio = r.number_in(root["her_ratio"], "her_ratio", 0.0, 1.0);
  if (root["her_from_epoch"]) c.her_from_epoch = r.positive_integer(root["her_from_epoch"], "her_from_epoch");
  if (const YAML::Node n = root["travel_memory"]) {
    // The rules a lag list must keep are TravelMemoryConfig's, checked where phase 2 starts.
    (void)r.numbers(n, "travel_memory", 1, 8);
    for (std::size_t i = 0; i < n.size(); ++i) c.travel_memory.push_back(r.positive_integer(n[i], "travel_memory"));
  }
  if (root["threads"]) c.threads = r.integer(root["threads"], "threads");
  if (c.threads < 0 || c.threads > 1024) r.fail("threads", "must be 0 (all cores) to 1024");
  if (static_cast<std::int64_t>(c.envs) * 4 > c.replay_capacity) r.fail("replay.capacity", "too small for env.envs");
  return c;
}

std::filesystem::path config_file(const std::string& kind, const std::string& name) {
  std::filesystem::path file = name;
  if (name.find('/') == std::string::npos && name.find('.') == std::string::npos) {
    file = configs_dir() / (kind + "_" + name + ".yaml");
    if (!std::filesystem::exists(file)) {
      throw InputError(name, "config",
                       "no preset of that name in " + configs_dir().string() + " (paper, cpu) and no such file");
    }
  }
  return file;
}

TrainingConfig load_training_config(const std::string& phase, const std::string& name) {
  const std::filesystem::path file = config_file(phase, name);
  return parse_training_config(read_file(file), file.string());
}

}  // namespace hrlnav
