#pragma once
// A deployment profile: the layers an agent is deployed behind (our extensions,
// each optional) — a global route guide, and the rotation shim, safety shield and
// back-up recovery of DeploymentLayers. One YAML schema for `sim`/`eval --deploy`
// and the ROS controller's ~deploy:
//
//   route: {lookahead_m: 3}                          # RouteGuideConfig's fields
//   rotation_shim: {start_angle_rad: 1.0}            # RotationShimConfig's
//   shield: {margin_m: 0.1, noise_margin_factor: 3}  # SafetyShieldConfig's
//   back_up: {people_wait_s: 4}                      # BackUpConfig's
//
// A layer that is absent, or `false`, is off; `{}` or `true` is on with its defaults.
// "none" is no layer (the paper's protocol); "full" is the stack behind our best
// deployment results (docs/RESULTS.md).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hrlnav/agents/deployment_layers.hpp"
#include "hrlnav/planning/route_guide.hpp"

namespace hrlnav {

struct DeploymentProfile {
  std::string source = "none";  ///< the name or file it came from, with any settings applied
  std::optional<RouteGuideConfig> route;
  DeploymentLayers layers;

  bool empty() const { return !route && !layers.rotation_shim && !layers.shield && !layers.back_up; }
};

/// The profile's YAML text: parse_deployment_profile() of it gives the same profile.
std::string to_yaml(const DeploymentProfile& profile);

/// Reads a profile. Unknown layers or keys, and values out of a layer's range, are
/// InputErrors naming `source` and the key (e.g. "shield.margin_m").
DeploymentProfile parse_deployment_profile(const std::string& yaml_text, const std::string& source);

/// "none", "full" or a YAML file, then each of `settings` in order: "LAYER.KEY=VALUE"
/// sets one value (turning the layer on if it was off), "LAYER=off" / "LAYER=on" turns
/// a layer off / on with its defaults. Errors name the file or the setting.
DeploymentProfile load_deployment_profile(const std::string& name, const std::vector<std::string>& settings = {});

/// The robot as the profile drives it: a back-up layer needs the base to reverse at its
/// speed (for the simulated robot and for what the agent is told alike).
RobotConfig deployed_robot(RobotConfig robot, const DeploymentProfile& profile);

/// The agent `spec` (any make_navigation_agent spec) behind the profile's layers, for a
/// robot and sensor `context` (its robot already deployed_robot's).
std::unique_ptr<Agent> make_deployed_agent(const std::string& spec, const AgentContext& context,
                                           const DeploymentProfile& profile);

}  // namespace hrlnav
