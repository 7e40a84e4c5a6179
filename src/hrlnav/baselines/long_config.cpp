#include "hrlnav/baselines/long_config.hpp"

#include <filesystem>
#include <stdexcept>

#include "hrlnav/core/error.hpp"
#include "hrlnav/core/file_reading.hpp"
#include "hrlnav/scenario/yaml_reader.hpp"
#include "hrlnav/skills/training_config.hpp"

namespace hrlnav {

LongTrainingConfig parse_long_config(const std::string& yaml_text, const std::string& source) {
  const YamlReader r(source);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    r.fail("yaml", "cannot parse: " + std::string(e.what()));
  }
  if (!root.IsMap()) r.fail("", "expected a mapping of settings");
  r.only_keys(root, "", {"ppo", "reward", "inputs", "schedule", "env", "eval", "threads"});
  LongTrainingConfig c;
  c.source = source;
  const auto positive = [&](const YAML::Node& n, const std::string& key) {
    const int v = r.integer(n, key);
    if (v < 1) r.fail(key, "must be at least 1");
    return v;
  };
  const auto in_range = [&](const YAML::Node& n, const std::string& key, double lo, double hi) {
    const double v = r.number(n, key);
    if (!(v >= lo && v <= hi)) r.fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  };
  if (const YAML::Node n = root["ppo"]) {
    r.only_keys(n, "ppo",
                {"gamma", "gae_lambda", "policy_lr", "value_lr", "policy_epochs", "value_epochs", "minibatch_size",
                 "clip", "entropy_coef", "max_grad_norm", "normalise_advantages", "channels", "encoder_hidden",
                 "hidden", "encoder_precision"});
    learn::PpoConfig& p = c.ppo;
    if (n["gamma"]) p.gamma = in_range(n["gamma"], "ppo.gamma", 0.0, 1.0);
    if (n["gae_lambda"]) p.gae_lambda = in_range(n["gae_lambda"], "ppo.gae_lambda", 0.0, 1.0);
    if (n["policy_lr"]) p.policy_lr = in_range(n["policy_lr"], "ppo.policy_lr", 1e-9, 1.0);
    if (n["value_lr"]) p.value_lr = in_range(n["value_lr"], "ppo.value_lr", 1e-9, 1.0);
    if (n["policy_epochs"]) p.policy_epochs = positive(n["policy_epochs"], "ppo.policy_epochs");
    if (n["value_epochs"]) p.value_epochs = positive(n["value_epochs"], "ppo.value_epochs");
    if (n["minibatch_size"]) p.minibatch_size = positive(n["minibatch_size"], "ppo.minibatch_size");
    if (n["clip"]) p.clip = in_range(n["clip"], "ppo.clip", 1e-6, 0.999);
    if (n["entropy_coef"]) p.entropy_coef = in_range(n["entropy_coef"], "ppo.entropy_coef", 0.0, 10.0);
    if (n["max_grad_norm"]) p.max_grad_norm = in_range(n["max_grad_norm"], "ppo.max_grad_norm", 0.0, 1e6);
    if (n["normalise_advantages"])
      p.normalise_advantages = r.boolean(n["normalise_advantages"], "ppo.normalise_advantages");
    if (n["channels"]) p.network.channels = positive(n["channels"], "ppo.channels");
    if (n["encoder_hidden"]) p.network.encoder_hidden = positive(n["encoder_hidden"], "ppo.encoder_hidden");
    if (n["hidden"]) p.network.hidden = positive(n["hidden"], "ppo.hidden");
    if (n["encoder_precision"]) {
      try {
        p.encoder_precision = learn::parse_precision(r.text(n["encoder_precision"], "ppo.encoder_precision"));
      } catch (const std::invalid_argument& e) {
        r.fail("ppo.encoder_precision", e.what());
      }
    }
  }
  if (const YAML::Node n = root["reward"]) {
    r.only_keys(n, "reward", {"arrival", "collision", "progress", "rotation", "rotation_threshold_share"});
    LongReward& w = c.reward;
    if (n["arrival"]) w.arrival = in_range(n["arrival"], "reward.arrival", 0.0, 1e6);
    if (n["collision"]) w.collision = in_range(n["collision"], "reward.collision", 0.0, 1e6);
    if (n["progress"]) w.progress = in_range(n["progress"], "reward.progress", 0.0, 1e6);
    if (n["rotation"]) w.rotation = in_range(n["rotation"], "reward.rotation", 0.0, 1e6);
    if (n["rotation_threshold_share"])
      w.rotation_threshold_share = in_range(n["rotation_threshold_share"], "reward.rotation_threshold_share", 0.0, 1.0);
  }
  if (const YAML::Node n = root["inputs"]) {
    r.only_keys(n, "inputs", {"frames"});
    if (n["frames"]) c.frames = positive(n["frames"], "inputs.frames");
    if (c.frames > 16) r.fail("inputs.frames", "must be at most 16");
  }
  if (const YAML::Node n = root["schedule"]) {
    r.only_keys(n, "schedule", {"iterations", "steps_per_iteration"});
    if (n["iterations"]) c.iterations = positive(n["iterations"], "schedule.iterations");
    if (n["steps_per_iteration"])
      c.steps_per_iteration = positive(n["steps_per_iteration"], "schedule.steps_per_iteration");
  }
  if (const YAML::Node n = root["env"]) {
    r.only_keys(n, "env", {"envs", "scenario", "goal_curriculum"});
    if (n["envs"]) c.envs = positive(n["envs"], "env.envs");
    if (c.envs > 1024) r.fail("env.envs", "must be at most 1024");
    if (n["scenario"]) c.scenario = r.text(n["scenario"], "env.scenario");
    if (const YAML::Node g = n["goal_curriculum"])
      c.goal_curriculum = read_goal_curriculum(r, g, "env.goal_curriculum", "iterations");
  }
  if (const YAML::Node n = root["eval"]) {
    r.only_keys(n, "eval", {"every", "episodes"});
    if (n["every"]) c.eval_every = r.integer(n["every"], "eval.every");
    if (c.eval_every < 0) r.fail("eval.every", "must not be negative");
    if (n["episodes"]) c.eval_episodes = positive(n["episodes"], "eval.episodes");
  }
  if (root["threads"]) c.threads = r.integer(root["threads"], "threads");
  if (c.threads < 0 || c.threads > 1024) r.fail("threads", "must be 0 (all cores) to 1024");
  if (c.steps_per_iteration < c.envs) r.fail("schedule.steps_per_iteration", "must be at least env.envs");
  try {
    learn::check_ppo_config(c.ppo);
  } catch (const std::invalid_argument& e) {
    r.fail("ppo", e.what());
  }
  return c;
}

LongTrainingConfig load_long_config(const std::string& name) {
  const std::filesystem::path file = config_file("long", name);
  return parse_long_config(read_file(file), file.string());
}

}  // namespace hrlnav
