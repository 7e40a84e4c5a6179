#pragma once
// The layers an agent is deployed behind (our extensions, each optional): the
// rotation shim in front of it, then the safety shield, which vets the shim's turns
// too, and outermost the back-up recovery, which takes over only once the robot has
// stood still (its own rollout check keeps the shield's margin). One place for how
// they stack, for `sim`/`eval` and the ROS controller alike.
#include <memory>
#include <optional>

#include "hrlnav/agents/back_up_recovery.hpp"
#include "hrlnav/agents/rotation_shim.hpp"
#include "hrlnav/agents/safety_shield.hpp"

namespace hrlnav {

struct DeploymentLayers {
  std::optional<RotationShimConfig> rotation_shim;
  std::optional<SafetyShieldConfig> shield;
  std::optional<BackUpConfig> back_up;
};

/// `agent` behind the layers that are set. With the shield, the shim's turns and the
/// back-up's steps keep the shield's margin (a turn the shield would veto is no turn). Throws
/// std::invalid_argument naming the field if a layer's configuration is out of range.
std::unique_ptr<Agent> with_layers(std::unique_ptr<Agent> agent, const DeploymentLayers& layers,
                                   const AgentContext& context);

}  // namespace hrlnav
