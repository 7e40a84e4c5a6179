#include "agent_benchmarks.hpp"

#include <benchmark/benchmark.h>

#include <vector>

#include "hrlnav/agents/dwa.hpp"
#include "hrlnav/planning/route_guide.hpp"
#include "hrlnav/scenario/scenario.hpp"

namespace hrlnav::bench {

namespace {

/// DWA's act() on the observations of a real mall episode (the agent drives it).
void BM_DwaAct(benchmark::State& state) {
  const Scenario mall = resolve_scenario("mall");
  NavEnv env = mall.make_env();
  DwaAgent dwa({}, {mall.env.robot, mall.env.lidar});
  std::vector<Observation> observations;
  Observation obs = env.reset(1);
  for (int i = 0; i < 300 && !env.episode_over(); ++i) {
    observations.push_back(obs);
    obs = env.step(dwa.act(obs)).observation;
  }
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(dwa.act(observations[k]));
    k = (k + 1) % observations.size();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

/// The mall's first episode and a route guide on its map (the cost maps are built
/// once, as in an episode).
struct MallRoute {
  Scenario mall = resolve_scenario("mall");
  NavEnv env = mall.make_env();
  Vec2 start = (env.reset(1), env.pose().position());
  Vec2 goal = env.goal();
  RouteGuide guide{*env.world().map};
};

/// One A* route across the mall, start to goal: what a (re)plan costs.
void BM_RoutePlan(benchmark::State& state) {
  MallRoute m;
  for (auto _ : state) benchmark::DoNotOptimize(m.guide.reset(m.start, m.goal));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

/// The per-step cost: the waypoint for robot positions along that route.
void BM_RouteTarget(benchmark::State& state) {
  MallRoute m;
  m.guide.reset(m.start, m.goal);
  const std::vector<Vec2> route = m.guide.route();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(m.guide.target(route[k]));
    if (++k == route.size()) {  // back to the start: a new route (not timed)
      state.PauseTiming();
      m.guide.reset(m.start, m.goal);
      k = 0;
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

}  // namespace

void register_agent_benchmarks() {
  benchmark::RegisterBenchmark("agent/dwa", BM_DwaAct)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("route/plan_mall", BM_RoutePlan)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("route/target_mall", BM_RouteTarget)->Unit(benchmark::kMicrosecond);
}

}  // namespace hrlnav::bench
