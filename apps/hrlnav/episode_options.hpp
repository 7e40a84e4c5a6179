#pragma once
// The options that every episode-running command shares (sim, eval): which
// scenario, which agent, how many episodes, which seed.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "hrlnav/agents/deployment_layers.hpp"
#include "hrlnav/hierarchy/hrl_agent.hpp"
#include "hrlnav/planning/route_guide.hpp"
#include "hrlnav/scenario/scenario.hpp"
#include "option_checks.hpp"

namespace hrlnav::cli {

struct EpisodeOptions {
  std::string scenario;
  MapSearchPath map_path;
  std::string agent;
  int episodes = 1;
  std::uint64_t seed = 0;
  bool route_guide = false;
  RouteGuideConfig route;
  bool shield = false;
  SafetyShieldConfig shield_config;
  bool rotation_shim = false;
  RotationShimConfig rotation_shim_config;
  bool back_up = false;
  BackUpConfig back_up_config;

  /// The scenario; with --back-up its robot may drive backwards at the recovery's speed.
  Scenario load_scenario() const {
    Scenario s = resolve_scenario(scenario, map_path);
    if (back_up) s.env.robot.reverse_max = std::max(s.env.robot.reverse_max, back_up_config.speed);
    return s;
  }

  std::optional<RouteGuideConfig> route_or_none() const {
    return route_guide ? std::optional<RouteGuideConfig>(route) : std::nullopt;
  }

  /// The agent, made for the scenario's robot and sensor (with --rotation-shim in
  /// front of it; behind the safety shield with --shield, which vets the turns too;
  /// with --back-up, a recovery round all of them).
  std::unique_ptr<Agent> make_agent_for(const Scenario& s) const {
    const AgentContext context{s.env.robot, s.env.lidar};
    DeploymentLayers layers;
    if (rotation_shim) layers.rotation_shim = rotation_shim_config;
    if (shield) layers.shield = shield_config;
    if (back_up) layers.back_up = back_up_config;
    return with_layers(make_navigation_agent(agent, context), layers, context);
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
  cmd->add_option("--agent", o.agent, "agent spec: idle, random, straight, dwa[:key=value,...], skill:POLICY.pt:SKILL, hrl:HIGH.pt[:LOW.pt]")->capture_default_str();
  cmd->add_option("--episodes", o.episodes, "number of episodes")->check(CLI::Range(1, kMaxEpisodes))->capture_default_str();
  cmd->add_option("--seed", o.seed, "run seed; episode k uses derive_seed(seed, 0, k)")->check(seed_check())->capture_default_str();
  cmd->add_flag("--route-guide", o.route_guide,
                "guide the agent along an A* route on the scenario's map: it sees a waypoint --lookahead "
                "metres ahead as its goal (off: the paper's protocol, no global planner)");
  cmd->add_option("--lookahead", o.route.lookahead_m, "route guide: metres of route between the robot and its waypoint")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_flag("--shield", o.shield,
                "put a safety shield between the agent and the robot: commands whose 1 s rollout would bring the "
                "collision footprint within --shield-margin of a scan point are replaced by the nearest safe one "
                "(off: the paper's protocol)");
  cmd->add_option("--shield-margin", o.shield_config.margin_m, "safety shield: metres kept around the collision footprint")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_option("--shield-horizon", o.shield_config.horizon_s, "safety shield: seconds each command is rolled out")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--shield-noise-factor", o.shield_config.noise_margin_factor,
                  "safety shield: keep at least this many times the range noise read off the scans as the margin "
                  "(0: --shield-margin alone)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_flag("--rotation-shim", o.rotation_shim,
                "turn in place towards the goal (or the route's waypoint) while it lies more than "
                "--shim-angle rad to the side, where the scan leaves room, before the agent drives (as Nav2's "
                "rotation shim; off: the paper's protocol)");
  cmd->add_option("--shim-angle", o.rotation_shim_config.start_angle_rad,
                  "rotation shim: goal bearing (rad) beyond which the robot turns in place first")
      ->check(CLI::Range(0.0, 3.14159))->capture_default_str();
  cmd->add_option("--shim-stop-angle", o.rotation_shim_config.stop_angle_rad,
                  "rotation shim: goal bearing (rad) within which the agent drives again")
      ->check(CLI::Range(0.0, 3.14159))->capture_default_str();
  cmd->add_flag("--back-up", o.back_up,
                "when the robot has stood still for --back-up-after seconds (wedged at a door jamb, face to face "
                "with someone), back up --back-up-distance metres, turning towards the goal, where the scan "
                "leaves room behind (as Nav2's BackUp recovery; off: the paper's protocol, which never reverses)");
  cmd->add_option("--back-up-after", o.back_up_config.stuck_time_s, "back-up recovery: seconds standing still before it backs up")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--back-up-distance", o.back_up_config.distance_m, "back-up recovery: metres backed up each time")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--back-up-speed", o.back_up_config.speed, "back-up recovery: m/s backwards (at most the forward limit)")
      ->check(CLI::Range(0.01, 0.5))->capture_default_str();
  cmd->add_option("--back-up-people-wait", o.back_up_config.people_wait_s,
                  "back-up recovery: where something moved in front of the robot while it stood (someone "
                  "walking, not a door jamb), back up only after standing this many seconds in all, so that they "
                  "can walk round it (0: off)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
}

}  // namespace hrlnav::cli
