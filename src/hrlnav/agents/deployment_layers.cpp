#include "hrlnav/agents/deployment_layers.hpp"

namespace hrlnav {

std::unique_ptr<Agent> with_layers(std::unique_ptr<Agent> agent, const DeploymentLayers& layers,
                                   const AgentContext& context) {
  if (layers.rotation_shim) {
    RotationShimConfig shim = *layers.rotation_shim;
    if (layers.shield) shim.margin_m = layers.shield->margin_m;
    agent = std::make_unique<RotationShimAgent>(std::move(agent), shim, context);
  }
  if (layers.shield) agent = std::make_unique<ShieldedAgent>(std::move(agent), *layers.shield, context);
  if (layers.back_up) {
    BackUpConfig back_up = *layers.back_up;
    if (layers.shield) back_up.margin_m = layers.shield->margin_m;
    agent = std::make_unique<BackUpRecoveryAgent>(std::move(agent), back_up, context);
  }
  return agent;
}

}  // namespace hrlnav
