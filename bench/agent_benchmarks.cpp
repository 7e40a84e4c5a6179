#include "agent_benchmarks.hpp"

#include <benchmark/benchmark.h>

#include "hrlnav/agents/dwa.hpp"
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

}  // namespace

void register_agent_benchmarks() {
  benchmark::RegisterBenchmark("agent/dwa", BM_DwaAct)->Unit(benchmark::kMicrosecond);
}

}  // namespace hrlnav::bench
