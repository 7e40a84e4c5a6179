#include "sim_benchmarks.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <vector>

#include "hrlnav/core/install_paths.hpp"
#include "hrlnav/core/random.hpp"
#include "hrlnav/crowd/pedestrians.hpp"
#include "hrlnav/map/cost_map.hpp"
#include "hrlnav/map/procedural_worlds.hpp"
#include "hrlnav/map/rooms_world.hpp"
#include "hrlnav/sensor/lidar.hpp"
#include "hrlnav/sim/nav_env.hpp"
#include "hrlnav/sim/vec_env.hpp"

namespace hrlnav::bench {

namespace {

constexpr int kVecEnvs = 16;

/// A reactive command that keeps the robot moving without crashing often: drive
/// when the front sector is clear, otherwise turn. Only for load generation.
Twist wander(const Observation& obs) {
  const std::size_t n = obs.scan.size();
  float front = 1e9F;
  for (std::size_t i = n / 2 - n / 16; i < n / 2 + n / 16; ++i) front = std::min(front, obs.scan[i]);
  return front > 1.5F ? Twist{0.5, 0.0} : Twist{0.0, 0.64};
}

void BM_ScanIndoor(benchmark::State& state) {
  Rng rng(7);
  auto grid = std::make_shared<const OccupancyGrid>(generate_indoor_world({}, rng));
  const GridRayCaster caster(grid);
  const CostMap cost(*grid, {});
  std::vector<Pose2> poses;
  for (int i = 0; i < 256; ++i) {
    const auto& free = cost.free_cells();
    const Vec2 p = cost.geometry().cell_center(cost.geometry().cell_of(
        free[static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(free.size()) - 1))]));
    poses.push_back({p.x, p.y, rng.uniform(-3.14, 3.14)});
  }
  const Lidar lidar;
  std::vector<float> out(static_cast<std::size_t>(lidar.rays()));
  std::size_t k = 0;
  for (auto _ : state) {
    lidar.scan(caster, poses[k++ & 255U], {}, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * lidar.rays());
}

void BM_Reset(benchmark::State& state, WorldKind kind) {
  NavEnvConfig config;
  config.world = kind;
  if (kind == WorldKind::kRooms) config.cost_map.inflation_radius = kRoomsPlanningInflation;
  NavEnv env(config);
  std::uint64_t seed = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(env.reset(seed++));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void BM_Step(benchmark::State& state, bool keep_out_of_robot, const char* crowd_model) {
  std::unique_ptr<Population> crowd;
  if (state.range(0) > 0) {
    PedestrianConfig pc;
    pc.min_count = pc.max_count = static_cast<int>(state.range(0));
    pc.keep_out_of_robot = keep_out_of_robot;
    crowd = std::make_unique<Pedestrians>(pc, make_crowd_model(crowd_model));
  }
  NavEnv env(NavEnvConfig{}, std::move(crowd));
  std::uint64_t seed = 0;
  Observation obs = env.reset(seed++);
  for (auto _ : state) {
    StepResult r = env.step(wander(obs));
    obs = std::move(r.observation);
    if (r.terminated || r.truncated) {
      state.PauseTiming();
      obs = env.reset(seed++);
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void BM_VecEnv(benchmark::State& state) {
  const NavEnv prototype{NavEnvConfig{}};
  VecEnv vec(prototype, kVecEnvs, {.threads = static_cast<int>(state.range(0))});
  std::vector<Observation> obs = vec.reset(1);
  std::vector<Twist> actions(kVecEnvs);
  for (auto _ : state) {
    for (std::size_t i = 0; i < actions.size(); ++i) actions[i] = wander(obs[i]);
    std::vector<StepResult> results = vec.step(actions);
    for (std::size_t i = 0; i < results.size(); ++i) obs[i] = std::move(results[i].observation);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * kVecEnvs);
}

}  // namespace

void register_sim_benchmarks() {
  benchmark::RegisterBenchmark("scan/indoor", BM_ScanIndoor);
  benchmark::RegisterBenchmark("reset/indoor", BM_Reset, WorldKind::kIndoor)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("reset/outdoor", BM_Reset, WorldKind::kOutdoor)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("reset/rooms", BM_Reset, WorldKind::kRooms)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("step", BM_Step, true, "orca")
      ->ArgName("humans")
      ->Arg(0)
      ->Arg(5)
      ->Arg(10)
      ->Arg(15)
      ->Unit(benchmark::kMicrosecond);
  // The crowd before its keep-out rule, for the rule's cost.
  benchmark::RegisterBenchmark("step_without_keep_out", BM_Step, false, "orca")
      ->ArgName("humans")
      ->Arg(15)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("step_social_force", BM_Step, true, "social-force")
      ->ArgName("humans")
      ->Arg(15)
      ->Unit(benchmark::kMicrosecond);
  // The paper's learned crowd, where the program registered it and a LONG policy is shipped.
  static const std::string learned = "learned:" + installed_or_given("models/long.pt").string();
  if (std::filesystem::exists(installed_or_given("models/long.pt")) && is_crowd_model(learned)) {
    benchmark::RegisterBenchmark("step_learned", BM_Step, true, learned.c_str())
        ->ArgName("humans")
        ->Arg(15)
        ->Unit(benchmark::kMicrosecond);
  }
  benchmark::RegisterBenchmark("vecenv", BM_VecEnv)
      ->ArgName("threads")
      ->Arg(1)
      ->Arg(2)
      ->UseRealTime()
      ->Unit(benchmark::kMicrosecond);
}

}  // namespace hrlnav::bench
