#include "hrlnav/baselines/baseline_config.hpp"

#include <filesystem>
#include <stdexcept>

#include "hrlnav/core/error.hpp"
#include "hrlnav/core/file_reading.hpp"
#include "hrlnav/scenario/yaml_reader.hpp"
#include "hrlnav/skills/training_config.hpp"

namespace hrlnav {

std::unique_ptr<BaselineMethod> BaselineTrainingConfig::make_method(const RobotConfig& robot) const {
  if (method == "long") {
    LongSettings s = long_settings;
    s.encoding.robot = robot;
    return std::make_unique<LongMethod>(s);
  }
  GringSettings s = gring_settings;
  s.encoding.robot = robot;
  return std::make_unique<GringMethod>(s);
}

namespace {

/// Reads the keys of `node` into the doubles they name, each within [0, max].
void read_weights(const YamlReader& r, const YAML::Node& node, const std::string& key,
                  std::initializer_list<std::pair<const char*, double*>> fields, double max = 1e6) {
  std::set<std::string> names;
  for (const auto& [name, _] : fields) names.insert(name);
  r.only_keys(node, key, names);
  for (const auto& [name, value] : fields) {
    if (!node[name]) continue;
    const std::string path = key + "." + name;
    const double v = r.number(node[name], path);
    if (!(v >= 0.0 && v <= max)) r.fail(path, "must be in [0, " + std::to_string(max) + "]");
    *value = v;
  }
}

}  // namespace

BaselineTrainingConfig parse_baseline_config(const std::string& method, const std::string& yaml_text,
                                             const std::string& source) {
  if (method != "long" && method != "gring") throw std::invalid_argument("unknown baseline '" + method + "'");
  const YamlReader r(source);
  const YAML::Node root = load_config_mapping(r, yaml_text);
  r.only_keys(root, "", {"ppo", "reward", "inputs", "schedule", "env", "eval", "threads"});
  BaselineTrainingConfig c;
  c.source = source;
  c.method = method;
  if (const YAML::Node n = root["ppo"]) {
    r.only_keys(n, "ppo",
                {"gamma", "gae_lambda", "policy_lr", "value_lr", "policy_epochs", "value_epochs", "minibatch_size",
                 "clip", "entropy_coef", "max_grad_norm", "normalise_advantages", "channels", "encoder_hidden",
                 "hidden", "encoder_precision"});
    learn::PpoConfig& p = c.ppo;
    if (n["gamma"]) p.gamma = r.number_in(n["gamma"], "ppo.gamma", 0.0, 1.0);
    if (n["gae_lambda"]) p.gae_lambda = r.number_in(n["gae_lambda"], "ppo.gae_lambda", 0.0, 1.0);
    if (n["policy_lr"]) p.policy_lr = r.number_in(n["policy_lr"], "ppo.policy_lr", 1e-9, 1.0);
    if (n["value_lr"]) p.value_lr = r.number_in(n["value_lr"], "ppo.value_lr", 1e-9, 1.0);
    if (n["policy_epochs"]) p.policy_epochs = r.positive_integer(n["policy_epochs"], "ppo.policy_epochs");
    if (n["value_epochs"]) p.value_epochs = r.positive_integer(n["value_epochs"], "ppo.value_epochs");
    if (n["minibatch_size"]) p.minibatch_size = r.positive_integer(n["minibatch_size"], "ppo.minibatch_size");
    if (n["clip"]) p.clip = r.number_in(n["clip"], "ppo.clip", 1e-6, 0.999);
    if (n["entropy_coef"]) p.entropy_coef = r.number_in(n["entropy_coef"], "ppo.entropy_coef", 0.0, 10.0);
    if (n["max_grad_norm"]) p.max_grad_norm = r.number_in(n["max_grad_norm"], "ppo.max_grad_norm", 0.0, 1e6);
    if (n["normalise_advantages"])
      p.normalise_advantages = r.boolean(n["normalise_advantages"], "ppo.normalise_advantages");
    if (n["channels"]) p.network.channels = r.positive_integer(n["channels"], "ppo.channels");
    if (n["encoder_hidden"]) p.network.encoder_hidden = r.positive_integer(n["encoder_hidden"], "ppo.encoder_hidden");
    if (n["hidden"]) p.network.hidden = r.positive_integer(n["hidden"], "ppo.hidden");
    if (n["encoder_precision"]) {
      try {
        p.encoder_precision = learn::parse_precision(r.text(n["encoder_precision"], "ppo.encoder_precision"));
      } catch (const std::invalid_argument& e) {
        r.fail("ppo.encoder_precision", e.what());
      }
    }
  }
  if (const YAML::Node n = root["reward"]) {
    if (method == "long") {
      LongReward& w = c.long_settings.reward;
      read_weights(r, n, "reward",
                   {{"arrival", &w.arrival},
                    {"collision", &w.collision},
                    {"progress", &w.progress},
                    {"rotation", &w.rotation},
                    {"rotation_threshold_share", &w.rotation_threshold_share}});
      if (w.rotation_threshold_share > 1.0) r.fail("reward.rotation_threshold_share", "must be in [0, 1]");
    } else {
      GringReward& w = c.gring_settings.reward;
      read_weights(r, n, "reward",
                   {{"goal", &w.goal},
                    {"approach", &w.approach},
                    {"withdrawal", &w.withdrawal},
                    {"obstacle_margin", &w.obstacle_margin},
                    {"collision", &w.collision},
                    {"pedestrian", &w.pedestrian},
                    {"pedestrian_radius", &w.pedestrian_radius},
                    {"still_forgiveness_s", &w.still_forgiveness_s},
                    {"standing", &w.standing},
                    {"turning_on_spot", &w.turning_on_spot}});
    }
  }
  if (const YAML::Node n = root["inputs"]) {
    if (method == "long") {
      r.only_keys(n, "inputs", {"frames"});
      if (n["frames"]) c.long_settings.frames = r.positive_integer(n["frames"], "inputs.frames");
      if (c.long_settings.frames > 16) r.fail("inputs.frames", "must be at most 16");
    } else {
      r.only_keys(n, "inputs", {"resolution"});
      if (n["resolution"]) c.gring_settings.resolution = r.number_in(n["resolution"], "inputs.resolution", 1e-4, 1.0);
    }
  }
  if (const YAML::Node n = root["schedule"]) {
    r.only_keys(n, "schedule", {"iterations", "steps_per_iteration"});
    if (n["iterations"]) c.iterations = r.positive_integer(n["iterations"], "schedule.iterations");
    if (n["steps_per_iteration"])
      c.steps_per_iteration = r.positive_integer(n["steps_per_iteration"], "schedule.steps_per_iteration");
  }
  if (const YAML::Node n = root["env"]) {
    r.only_keys(n, "env", {"envs", "scenario", "goal_curriculum"});
    if (n["envs"]) c.envs = r.positive_integer(n["envs"], "env.envs");
    if (c.envs > 1024) r.fail("env.envs", "must be at most 1024");
    if (n["scenario"]) c.scenario = r.text(n["scenario"], "env.scenario");
    if (const YAML::Node g = n["goal_curriculum"])
      c.goal_curriculum = read_goal_curriculum(r, g, "env.goal_curriculum", "iterations");
  }
  if (const YAML::Node n = root["eval"]) {
    r.only_keys(n, "eval", {"every", "episodes"});
    if (n["every"]) c.eval_every = r.integer(n["every"], "eval.every");
    if (c.eval_every < 0) r.fail("eval.every", "must not be negative");
    if (n["episodes"]) c.eval_episodes = r.positive_integer(n["episodes"], "eval.episodes");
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

BaselineTrainingConfig load_baseline_config(const std::string& method, const std::string& name) {
  const std::filesystem::path file = config_file(method, name);
  return parse_baseline_config(method, read_file(file), file.string());
}

}  // namespace hrlnav
