#pragma once
// The options that every episode-running command shares (sim, eval): which
// scenario, which agent, how many episodes, which seed, which deployment profile,
// which step limit.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hrlnav/deploy/deployment_profile.hpp"
#include "hrlnav/scenario/scenario.hpp"
#include "option_checks.hpp"

namespace hrlnav::cli {

struct EpisodeOptions {
  std::string scenario;
  MapSearchPath map_path;
  std::string agent;
  int episodes = 1;
  std::uint64_t seed = 0;
  std::string deploy = "none";
  std::vector<std::string> deploy_settings;
  std::string crowd;  ///< overrides the scenario's crowd model when set
  int max_steps = 0;  ///< overrides the scenario's step limit when > 0

  /// The deployment profile of --deploy and --set (read once per call).
  DeploymentProfile deployment() const { return load_deployment_profile(deploy, deploy_settings); }

  /// The scenario; with a back-up recovery its robot may drive backwards at the recovery's speed.
  Scenario load_scenario(const DeploymentProfile& profile) const {
    Scenario s = resolve_scenario(scenario, map_path);
    if (!crowd.empty()) s.crowd_model = crowd;
    if (max_steps > 0) s.env.max_steps = max_steps;
    s.env.robot = deployed_robot(s.env.robot, profile);
    return s;
  }

  /// The agent, made for the scenario's robot and sensor, behind the profile's layers.
  std::unique_ptr<Agent> make_agent_for(const Scenario& s, const DeploymentProfile& profile) const {
    return make_deployed_agent(agent, {s.env.robot, s.env.lidar}, profile);
  }
};

inline void add_episode_options(CLI::App* cmd, EpisodeOptions& o) {
  cmd->add_option("--scenario", o.scenario,
                  "a built-in world (corridor, building, mall, paper-corridor, paper-building, paper-mall, ...), "
                  "training, or a scenario YAML")
      ->capture_default_str();
  cmd->add_option("--map-path", o.map_path,
                  "folder where a scenario's map file is looked for, before $HRLNAV_MAP_PATH and the scenario's own "
                  "folder (repeatable; e.g. the paper's maps/)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option(
         "--agent", o.agent,
         "agent spec: idle, random, straight, dwa[:key=value,...], skill:POLICY.pt:SKILL, hrl:HIGH.pt[:LOW.pt], "
         "long:POLICY.pt, gring:POLICY.pt")
      ->capture_default_str();
  cmd->add_option("--episodes", o.episodes, "number of episodes")
      ->check(CLI::Range(1, kMaxEpisodes))
      ->capture_default_str();
  cmd->add_option("--seed", o.seed, "run seed; episode k uses derive_seed(seed, 0, k)")
      ->check(seed_check())
      ->capture_default_str();
  cmd->add_option("--crowd", o.crowd,
                  "how the pedestrians steer, instead of the scenario's (crowd.model): orca, social-force or "
                  "learned:POLICY.pt (a LONG policy; docs/CROWD.md)")
      ->check(CLI::Validator(
          [](std::string& name) {
            return is_crowd_model(name) ? std::string() : "unknown crowd model (" + crowd_model_choices() + ")";
          },
          "MODEL"));
  cmd->add_option("--max-steps", o.max_steps, "override the scenario's step limit (eval records it in summary.json)")
      ->check(CLI::Range(1, kMaxSteps));
  cmd->add_option("--deploy", o.deploy,
                  "deployment profile: none (the paper's protocol: the agent alone), full (route guide, rotation "
                  "shim, safety shield, back-up recovery; docs/DEPLOYMENT.md) or a profile YAML")
      ->capture_default_str();
  cmd->add_option("--set", o.deploy_settings,
                  "change the profile: LAYER.KEY=VALUE (e.g. shield.margin_m=0.2; turns the layer on), "
                  "LAYER=on|off (repeatable; layers: route, rotation_shim, shield, back_up)");
}

}  // namespace hrlnav::cli
