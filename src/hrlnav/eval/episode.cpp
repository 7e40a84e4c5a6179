#include "hrlnav/eval/episode.hpp"

#include "hrlnav/map/grid_planner.hpp"

namespace hrlnav {

const char* to_string(Outcome o) noexcept {
  switch (o) {
    case Outcome::kSuccess: return "success";
    case Outcome::kCollision: return "collision";
    case Outcome::kTimeout: return "timeout";
  }
  return "?";
}

EpisodeResult run_episode(NavEnv& env, Agent& agent, std::uint64_t seed, const StepObserver& observer,
                          const std::optional<RouteGuideConfig>& route) {
  EpisodeResult result;
  result.seed = seed;
  Observation obs = env.reset(seed);
  agent.reset(seed);
  // Made after reset: generated scenarios build a new world (and cost map) per episode.
  std::optional<RouteGuide> guide;
  if (route) {
    guide.emplace(*env.world().map, *route);
    guide->reset(env.pose().position(), env.goal());
  }
  if (observer) observer(env, nullptr);
  for (;;) {
    if (guide) aim_at(obs, env.pose(), guide->target(env.pose().position()));
    const StepResult r = env.step(agent.act(obs));
    result.collisions += r.info.crash ? 1 : 0;
    if (observer) observer(env, &r);
    obs = r.observation;
    if (r.terminated || r.truncated) {
      result.outcome = r.info.success ? Outcome::kSuccess : (r.info.crash ? Outcome::kCollision : Outcome::kTimeout);
      break;
    }
  }
  result.steps = env.steps();
  if (guide) result.layers.push_back(guide->report());
  for (LayerReport& l : layer_reports(agent)) result.layers.push_back(std::move(l));
  result.time_s = env.steps() * env.config().robot.dt;
  result.path_length_m = polyline_length(env.trail());
  return result;
}

}  // namespace hrlnav
