#include "agent_benchmarks.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "hrlnav/agents/back_up_recovery.hpp"
#include "hrlnav/agents/dwa.hpp"
#include "hrlnav/agents/rotation_shim.hpp"
#include "hrlnav/agents/safety_shield.hpp"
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

/// SafetyShield::filter on the observations and commands of DWA in a mall episode:
/// mostly safe commands, one rollout each (the cost on every step of a shielded agent);
/// with `noise_margin_factor` > 0 each scan's noise is estimated too.
void BM_ShieldPass(benchmark::State& state, double noise_margin_factor) {
  const Scenario mall = resolve_scenario("mall");
  NavEnv env = mall.make_env();
  DwaAgent dwa({}, {mall.env.robot, mall.env.lidar});
  SafetyShield shield({.noise_margin_factor = noise_margin_factor}, mall.env.robot, mall.env.lidar);
  std::vector<std::pair<Observation, Twist>> steps;
  Observation obs = env.reset(1);
  for (int i = 0; i < 300 && !env.episode_over(); ++i) {
    const Twist cmd = dwa.act(obs);
    steps.emplace_back(obs, cmd);
    obs = env.step(cmd).observation;
  }
  std::size_t k = 0;
  std::int64_t vetoed = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(shield.filter(steps[k].first.scan, steps[k].second));
    vetoed += shield.intervened() ? 1 : 0;
    k = (k + 1) % steps.size();
  }
  state.counters["vetoed"] = benchmark::Counter(static_cast<double>(vetoed) / static_cast<double>(state.iterations()));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

/// The worst case: full speed at a wall 0.5 m ahead of the collision footprint, every
/// alternative command rolled out to find the nearest safe one.
void BM_ShieldVeto(benchmark::State& state) {
  const RobotConfig robot;
  const LidarConfig lidar;
  const Lidar l(lidar);
  std::vector<float> scan(static_cast<std::size_t>(l.rays()), static_cast<float>(lidar.max_range));
  for (int i = 0; i < l.rays(); ++i) {  // a wall across the way, x = 1.1 m in the robot frame
    const double c = std::cos(l.angle(i));
    if (c > 0.05) scan[static_cast<std::size_t>(i)] = static_cast<float>(std::min(1.1 / c, lidar.max_range));
  }
  SafetyShield shield({}, robot, lidar);
  for (auto _ : state) benchmark::DoNotOptimize(shield.filter(scan, {0.5, 0.0}));
  if (!shield.intervened()) state.SkipWithError("the wall did not stop the command");
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

/// A built-in world's first episode and a route guide on its map (the cost maps are
/// built once, as in an episode).
struct WorldRoute {
  explicit WorldRoute(const char* world = "mall") : scenario(resolve_scenario(world)) {}
  Scenario scenario;
  NavEnv env = scenario.make_env();
  Vec2 start = (env.reset(1), env.pose().position());
  Vec2 goal = env.goal();
  RouteGuide guide{*env.world().map};
};

/// One A* route start to goal: what a (re)plan costs. In the mall the plan keeps
/// the full inflation; in the building it has to take the doors, so it is the second
/// search, on the weighted cost map, after the first found no way.
void BM_RoutePlan(benchmark::State& state, const char* world) {
  WorldRoute m(world);
  for (auto _ : state) benchmark::DoNotOptimize(m.guide.reset(m.start, m.goal));
  if (!m.guide.has_route()) state.SkipWithError("no route");
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

/// The rotation shim deciding to turn in place (the goal behind, open all round):
/// the proposal's rollout and the turn's, on top of the wrapped agent's act().
void BM_ShimTurn(benchmark::State& state) {
  const LidarConfig lidar;
  const std::vector<float> open(static_cast<std::size_t>(Lidar(lidar).rays()), static_cast<float>(lidar.max_range));
  RotationShimAgent shim(std::make_unique<IdleAgent>(), {}, {RobotConfig{}, lidar});
  Observation obs;
  obs.scan = open;
  obs.goal_distance = 5.0;
  obs.goal_angle = 2.5;
  for (auto _ : state) benchmark::DoNotOptimize(shim.act(obs));
  if (!shim.turning()) state.SkipWithError("the shim did not turn");
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

/// The back-up recovery's per-step cost for a robot that stays stuck in the open:
/// 2 s of watching (10 steps), then 0.5 m of backing (13 steps, a rollout or two
/// each), and again; on top of the wrapped agent's act().
/// `range`: what every ray sees (the open, or a round room); `people_wait_s`: with the
/// watch for people at rest (a scan compared with the reference at every step).
void BM_BackUpCycle(benchmark::State& state, double range, double people_wait_s) {
  const LidarConfig lidar;
  RobotConfig robot;
  robot.reverse_max = 0.2;
  const std::vector<float> scan(static_cast<std::size_t>(Lidar(lidar).rays()), static_cast<float>(range));
  BackUpRecoveryAgent back_up(std::make_unique<IdleAgent>(), {.people_wait_s = people_wait_s}, {robot, lidar});
  Observation obs;
  obs.scan = scan;
  obs.goal_distance = 5.0;
  obs.goal_angle = 0.5;
  for (int i = 0; i < 11; ++i) back_up.act(obs);  // into the first back-up
  for (auto _ : state) benchmark::DoNotOptimize(back_up.act(obs));
  if (back_up.backing_steps() == 0) state.SkipWithError("it never backed up");
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

/// The per-step cost: the waypoint for robot positions along that route.
void BM_RouteTarget(benchmark::State& state) {
  WorldRoute m("mall");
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

/// Loading and validating a paper scenario on a real SLAM map: map file, ray
/// caster's distance field, cost map, start/goal reachability, every scripted
/// person's route. Needs the paper's maps on $HRLNAV_MAP_PATH.
void BM_LoadRealMapScenario(benchmark::State& state, const char* world) {
  for (auto _ : state) benchmark::DoNotOptimize(resolve_scenario(world));
}

/// Whether `world` loads here (its map may be missing: the paper's maps are not shipped).
bool loads(const char* world) {
  try {
    (void)resolve_scenario(world);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

void register_agent_benchmarks() {
  for (const char* world : {"paper-building", "paper-mall"}) {
    if (!loads(world)) continue;
    benchmark::RegisterBenchmark((std::string("scenario/load_") + world).c_str(), BM_LoadRealMapScenario, world)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RegisterBenchmark("agent/dwa", BM_DwaAct)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("shield/pass_mall", BM_ShieldPass, 0.0)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("shield/pass_mall_noise_margin", BM_ShieldPass, 3.0)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("shield/veto_wall", BM_ShieldVeto)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("route/plan_mall", BM_RoutePlan, "mall")->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("route/plan_building", BM_RoutePlan, "building")->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("shim/turn", BM_ShimTurn)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("backup/stuck_cycle", BM_BackUpCycle, LidarConfig{}.max_range, 0.0)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("backup/stuck_cycle_room", BM_BackUpCycle, 2.5, 0.0)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("backup/stuck_cycle_room_people_watch", BM_BackUpCycle, 2.5, 4.0)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("route/target_mall", BM_RouteTarget)->Unit(benchmark::kMicrosecond);
}

}  // namespace hrlnav::bench
