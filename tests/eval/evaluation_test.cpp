#include "hrlnav/eval/evaluation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "explaining_agent.hpp"
#include "hrlnav/agents/deployment_layers.hpp"
#include "hrlnav/core/atomic_file.hpp"
#include "hrlnav/core/file_reading.hpp"
#include "hrlnav/eval/record_codec.hpp"

namespace hrlnav {
namespace {

namespace fs = std::filesystem;

TEST(Stats, WilsonIntervalKnownValues) {
  const Rate half = wilson_interval(5, 10);
  EXPECT_DOUBLE_EQ(half.value, 0.5);
  EXPECT_NEAR(half.lo, 0.2366, 1e-4);
  EXPECT_NEAR(half.hi, 0.7634, 1e-4);
  const Rate none = wilson_interval(0, 10);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, 0.2775, 1e-4);
  const Rate all = wilson_interval(100, 100);
  EXPECT_NEAR(all.lo, 0.9630, 1e-4);
  EXPECT_EQ(all.hi, 1.0);
  // Rounding never puts a bound on the wrong side of the rate (0 of 3 once gave lo = 5.6e-17).
  for (int n = 1; n <= 200; ++n) {
    for (const int k : {0, n / 3, n}) {
      const Rate r = wilson_interval(k, n);
      EXPECT_LE(r.lo, r.value) << k << "/" << n;
      EXPECT_GE(r.hi, r.value) << k << "/" << n;
    }
  }
}

TEST(Stats, DescribeMeanStdAndStudentInterval) {
  const Stat s = describe({1, 2, 3, 4});
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_NEAR(s.std, 1.2909944, 1e-6);
  EXPECT_NEAR(s.ci95, 3.182446 * 1.2909944 / 2.0, 1e-5);
  EXPECT_EQ(describe({}).n, 0);
  EXPECT_EQ(describe({7}).ci95, 0.0);
  // 41 samples (40 degrees of freedom): t = 2.0211, where a table that jumps from 30 to 60 says 2.000.
  std::vector<double> xs;
  for (int i = 0; i < 41; ++i) xs.push_back(i % 2 == 0 ? 1.0 : -1.0);
  const Stat many = describe(xs);
  EXPECT_NEAR(many.ci95 / (many.std / std::sqrt(41.0)), 2.0211, 1e-4);
}

TEST(Summarize, HandMadeEpisodes) {
  EvalRun run;
  run.explanation_names = {"a"};
  const auto ep = [](Outcome o, double t, double len, double gap, int intrusions) {
    EpisodeRecord r;
    r.result.outcome = o;
    r.result.time_s = t;
    r.result.path_length_m = len;
    r.min_pedestrian_distance_m = gap;
    r.personal_space_intrusions = intrusions;
    r.explanations = {{0.1}, {0.3}};
    return r;
  };
  run.episodes = {ep(Outcome::kSuccess, 10, 5, 0.8, 0), ep(Outcome::kSuccess, 20, 7, 0.4, 2),
                  ep(Outcome::kSuccess, 30, 9, -1.0, 0), ep(Outcome::kCollision, 4, 1, 0.0, 1)};
  const EvalSummary s = summarize(run);
  EXPECT_EQ(s.episodes, 4);
  EXPECT_DOUBLE_EQ(s.success.value, 0.75);
  EXPECT_DOUBLE_EQ(s.collision.value, 0.25);
  EXPECT_DOUBLE_EQ(s.timeout.value, 0.0);
  EXPECT_EQ(s.time_s.n, 3);  // successes only
  EXPECT_DOUBLE_EQ(s.time_s.mean, 20.0);
  EXPECT_DOUBLE_EQ(s.path_length_m.mean, 7.0);
  EXPECT_EQ(s.min_pedestrian_distance_m.n, 3);  // the episode without pedestrians (-1) is left out
  EXPECT_NEAR(s.min_pedestrian_distance_m.mean, 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(s.personal_space_intrusions.mean, 0.75);
  ASSERT_EQ(s.explanation.size(), 1U);
  EXPECT_NEAR(s.explanation[0].mean, 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(s.collision_while_stopped.value, 0.0);
  run.episodes[3].collision_while_stopped = true;
  EXPECT_DOUBLE_EQ(summarize(run).collision_while_stopped.value, 0.25);
  EXPECT_TRUE(s.explanation_at_bound.empty()) << "no range, no bound";
}

TEST(Summarize, TheShareOfStepsAnExplanationIsPinnedAtABound) {
  // Range [0, 0.2]: within 0.002 of either end counts as at the bound.
  EvalRun run;
  run.explanation_names = {"a", "b"};
  run.explanation_range = std::pair{0.0, 0.2};
  EpisodeRecord r;
  r.explanations = {{0.2, 0.1}, {0.199, 0.05}, {0.197, 0.0015}, {0.0, 0.003}};
  run.episodes = {r};
  const EvalSummary s = summarize(run);
  ASSERT_EQ(s.explanation_at_bound.size(), 2U);
  EXPECT_DOUBLE_EQ(s.explanation_at_bound[0], 0.75);  // 0.2, 0.199 and 0.0; not 0.197
  EXPECT_DOUBLE_EQ(s.explanation_at_bound[1], 0.25);  // 0.0015
  const nlohmann::json j = nlohmann::json::parse(summary_json(run, s));
  EXPECT_DOUBLE_EQ(j.at("explanation").at("a").at("at_bound_share").get<double>(), 0.75);
  EXPECT_EQ(j.at("explanation_range"), nlohmann::json::array({0.0, 0.2}));
}

std::string slurp(const fs::path& p) { return read_file(p); }

TEST(Evaluate, SameFilesForOneOrTwoJobs) {
  const Scenario mall = resolve_scenario("mall");
  const testing::ExplainingAgent agent;
  std::vector<fs::path> dirs;
  for (const int jobs : {1, 2}) {
    EvalOptions o;
    o.episodes = 6;
    o.seed = 11;
    o.jobs = jobs;
    o.progress = false;
    const EvalRun run = evaluate(mall, agent, o);
    ASSERT_EQ(run.explanation_names.size(), 5U);
    const fs::path dir = fs::temp_directory_path() / ("hrlnav_eval_jobs" + std::to_string(jobs));
    fs::remove_all(dir);
    write_eval(run, summarize(run), dir);
    dirs.push_back(dir);
  }
  for (const char* f : {"episodes.csv", "trajectories.csv", "explanations.csv"}) {
    EXPECT_EQ(slurp(dirs[0] / f), slurp(dirs[1] / f)) << f;
  }
  const std::string csv = slurp(dirs[0] / "episodes.csv");
  EXPECT_NE(csv.find("collision"), std::string::npos);  // straight into the kiosk
  for (const auto& d : dirs) fs::remove_all(d);
}

TEST(Evaluate, RecordsTheStepLimitItsEpisodesRanUnder) {
  Scenario mall = resolve_scenario("mall");
  EvalOptions o;
  o.episodes = 2;
  o.progress = false;
  const EvalRun full = evaluate(mall, IdleAgent{}, o);
  EXPECT_EQ(full.max_steps, mall.env.max_steps);
  mall.env.max_steps = 7;  // as `hrlnav eval --max-steps 7` sets it
  const EvalRun cut = evaluate(mall, IdleAgent{}, o);
  EXPECT_EQ(cut.max_steps, 7);
  for (const EpisodeRecord& e : cut.episodes) {
    EXPECT_EQ(e.result.outcome, Outcome::kTimeout);
    EXPECT_EQ(e.result.steps, 7);
  }
  EXPECT_EQ(nlohmann::json::parse(summary_json(cut, summarize(cut))).at("max_steps"), 7);
}

TEST(Evaluate, ShardsRunTheirEpisodesAndTheirRecordsRoundTripExactly) {
  const Scenario mall = resolve_scenario("mall");
  const testing::ExplainingAgent agent;
  EvalOptions o;
  o.episodes = 5;
  o.seed = 11;
  o.progress = false;
  const EvalRun whole = evaluate(mall, agent, o);
  std::vector<EpisodeRecord> merged;
  for (int shard = 0; shard < 2; ++shard) {
    EvalOptions part = o;
    part.shard_index = shard;
    part.shard_count = 2;
    const EvalRun run = evaluate(mall, agent, part);
    ASSERT_EQ(run.episodes.size(), shard == 0 ? 3U : 2U);
    for (const EpisodeRecord& r : run.episodes) EXPECT_EQ(r.episode % 2, shard);
    // Through bytes and back, as between MPI ranks.
    const std::vector<EpisodeRecord> decoded = decode_records(encode_records(run.episodes), "test");
    merged.insert(merged.end(), decoded.begin(), decoded.end());
  }
  std::sort(merged.begin(), merged.end(), [](const auto& a, const auto& b) { return a.episode < b.episode; });
  EvalRun rebuilt = whole;
  rebuilt.episodes = merged;
  EXPECT_EQ(summary_json(rebuilt, summarize(rebuilt)), summary_json(whole, summarize(whole)));
  for (std::size_t k = 0; k < merged.size(); ++k) {
    EXPECT_EQ(merged[k].trajectory, whole.episodes[k].trajectory) << k;
    EXPECT_EQ(merged[k].explanations, whole.episodes[k].explanations) << k;
    EXPECT_EQ(merged[k].result.path_length_m, whole.episodes[k].result.path_length_m) << k;
  }
  EXPECT_THROW((void)decode_records({0x01, 0x02}, "junk"), std::runtime_error);
  EvalOptions bad = o;
  bad.shard_index = 2;
  bad.shard_count = 2;
  EXPECT_THROW((void)evaluate(mall, agent, bad), std::invalid_argument);
}

/// One noise-free episode of `agent` (default: the explaining one) on `map` with one
/// pedestrian standing at `pedestrian`.
EvalRun one_episode(const OccupancyGrid& map, Pose2 start, Vec2 goal, Vec2 pedestrian,
                    const Agent& agent = testing::ExplainingAgent{}) {
  Scenario s;
  s.name = "fixed";
  s.env.world = WorldKind::kFixedMap;
  s.env.fixed_map = std::make_shared<const OccupancyGrid>(map);
  s.env.start = start;
  s.env.goal = goal;
  s.env.noise_std_max = 0.0;
  s.has_humans = true;
  s.humans.scripted = {{pedestrian, pedestrian, 0.0}};
  EvalOptions o;
  o.episodes = 1;
  o.progress = false;
  return evaluate(s, agent, o);
}

TEST(Evaluate, SocialMetricsOfDrivingAtAStandingPedestrian) {
  const EvalRun run = one_episode(OccupancyGrid(GridGeometry{400, 200, 0.05, {0, 0}}), {2, 5, 0}, {18, 5}, {8.0, 5.0});
  const EpisodeRecord& e = run.episodes[0];
  EXPECT_EQ(e.result.outcome, Outcome::kCollision);
  // The crash happens when the scan enters the collision footprint, 0.3 m beyond
  // the body, and puts the robot back by one step (0.1 m): the closest body gap is
  // within that, and the person's space was entered once.
  EXPECT_LT(e.min_pedestrian_distance_m, 0.3 + 0.1 + 0.05);
  EXPECT_GE(e.min_pedestrian_distance_m, 0.0);
  EXPECT_EQ(e.personal_space_intrusions, 1);
  EXPECT_GT(e.discomfort_time_s, 0.0);
  EXPECT_EQ(e.trajectory.size(), static_cast<std::size_t>(e.result.steps + 1));
  EXPECT_EQ(e.explanations.size(), static_cast<std::size_t>(e.result.steps));
  EXPECT_FALSE(e.collision_while_stopped) << "the robot drove into the person";
  EXPECT_TRUE(e.collision_with_pedestrian);
  EXPECT_DOUBLE_EQ(summarize(run).collision_with_pedestrian.value, 1.0);
}

TEST(Evaluate, ACrashIntoAWallIsNotACollisionWithAPedestrian) {
  // A wall across the way at x = 6 m, the (standing) person behind it at 12 m.
  OccupancyGrid map(GridGeometry{400, 200, 0.05, {0, 0}});
  map.fill_rect({120, 0}, {123, 199}, OccupancyGrid::kOccupied);
  const EvalRun run = one_episode(map, {2, 5, 0}, {18, 5}, {12.0, 5.0}, StraightAgent{RobotConfig{}});
  const EpisodeRecord& e = run.episodes[0];
  ASSERT_EQ(e.result.outcome, Outcome::kCollision);
  EXPECT_FALSE(e.collision_with_pedestrian);
  EXPECT_DOUBLE_EQ(summarize(run).collision_with_pedestrian.value, 0.0);
  EXPECT_DOUBLE_EQ(summarize(run).collision.value, 1.0);
  const nlohmann::json j = nlohmann::json::parse(summary_json(run, summarize(run)));
  EXPECT_DOUBLE_EQ(j.at("collision_with_pedestrian_rate").at("value").get<double>(), 0.0);
  const fs::path dir = fs::temp_directory_path() / "hrlnav_eval_wall_crash";
  fs::remove_all(dir);
  write_eval(run, summarize(run), dir);
  const std::string csv = slurp(dir / "episodes.csv");
  fs::remove_all(dir);
  const std::string header = csv.substr(0, csv.find('\n'));
  const std::string row = csv.substr(header.size() + 1);
  EXPECT_TRUE(header.ends_with(",collision_while_stopped,collision_with_pedestrian"))
      << header << " (no layer, no counters)";
  EXPECT_TRUE(row.starts_with("0,")) << row;
  EXPECT_TRUE(row.ends_with(",0,0\n")) << row << " (not standing, no crash with a pedestrian)";
}

TEST(Evaluate, APedestrianWalkingIntoAStandingRobotIsACollisionWhileStopped) {
  // The person walks at the standing robot's side and round it: the crowd model keeps
  // its distance from the disc round the robot's body, which leaves the collision
  // footprint's front corners (0.3 m ahead of the body, 0.2 m aside) exposed, and
  // without the keep-out rule the person grazes one.
  Scenario s;
  s.name = "crossing";
  s.env.world = WorldKind::kFixedMap;
  s.env.fixed_map = std::make_shared<const OccupancyGrid>(GridGeometry{400, 200, 0.05, {0, 0}});
  s.env.start = {5, 5, 0};
  s.env.goal = {15, 5};
  s.env.noise_std_max = 0.0;
  s.env.max_steps = 150;
  s.has_humans = true;
  s.humans.scripted = {{{5.0, 1.0}, {5.0, 9.0}, 0.3}};
  s.humans.legs_fraction = 0.0;
  s.humans.keep_out_of_robot = false;  // the crowd before the keep-out rule
  EvalOptions o;
  o.episodes = 1;
  o.progress = false;
  const EvalRun run = evaluate(s, IdleAgent{}, o);
  const EpisodeRecord& e = run.episodes[0];
  ASSERT_EQ(e.result.outcome, Outcome::kCollision);
  EXPECT_TRUE(e.collision_while_stopped);
  EXPECT_TRUE(e.collision_with_pedestrian);
  EXPECT_DOUBLE_EQ(summarize(run).collision_while_stopped.value, 1.0);

  s.humans.keep_out_of_robot = true;  // the default: the person goes round the robot
  const EvalRun polite = evaluate(s, IdleAgent{}, o);
  EXPECT_EQ(polite.episodes[0].result.outcome, Outcome::kTimeout);
  EXPECT_EQ(polite.episodes[0].result.collisions, 0);
}

TEST(Evaluate, AShieldedAgentStopsShortOfAStandingPedestrianAndItIsRecorded) {
  const OccupancyGrid open(GridGeometry{400, 200, 0.05, {0, 0}});
  const ShieldedAgent shielded(std::make_unique<testing::ExplainingAgent>(), {}, {});
  const EvalRun run = one_episode(open, {2, 5, 0}, {18, 5}, {8.0, 5.0}, shielded);
  const EpisodeRecord& e = run.episodes[0];
  EXPECT_EQ(e.result.outcome, Outcome::kTimeout) << "the bare agent crashes here (test above)";
  EXPECT_EQ(e.result.collisions, 0);
  EXPECT_GT(e.result.count("shield_interventions"), 0);
  EXPECT_EQ(e.result.count("shield_interventions"), e.result.layers.at(0).count("shield_interventions"));
  EXPECT_GT(e.min_pedestrian_distance_m, 0.3) << "outside the collision footprint";
  ASSERT_EQ(run.layers.size(), 1U);
  EXPECT_EQ(run.layers[0].name, "safety_shield");
  EXPECT_EQ(run.explanation_names.size(), 5U) << "the wrapped agent's explanation comes through";
  const nlohmann::json j = nlohmann::json::parse(summary_json(run, summarize(run)));
  EXPECT_DOUBLE_EQ(j.at("safety_shield").at("margin_m").get<double>(), SafetyShieldConfig{}.margin_m);
  EXPECT_DOUBLE_EQ(j.at("safety_shield").at("noise_margin_factor").get<double>(), 0.0);
  EXPECT_NEAR(j.at("safety_shield").at("intervention_rate").get<double>(),
              static_cast<double>(e.result.count("shield_interventions")) / e.result.steps, 1e-12);
  EXPECT_EQ(j.at("layers"), nlohmann::json::array({"safety_shield"}));
  EXPECT_EQ(j.at("safety_shield").at("label"), "+shield");
  const fs::path dir = fs::temp_directory_path() / "hrlnav_eval_shield";
  fs::remove_all(dir);
  write_eval(run, summarize(run), dir);
  const std::string csv = slurp(dir / "episodes.csv");
  EXPECT_NE(csv.substr(0, csv.find('\n')).find(",shield_interventions"), std::string::npos);
  fs::remove_all(dir);

  const EvalRun bare = one_episode(open, {2, 5, 0}, {18, 5}, {8.0, 5.0});
  EXPECT_FALSE(nlohmann::json::parse(summary_json(bare, summarize(bare))).contains("safety_shield"));
  EXPECT_TRUE(nlohmann::json::parse(summary_json(bare, summarize(bare))).at("layers").empty());
}

TEST(Evaluate, ARotationShimTurnsInPlaceFirstAndItIsRecorded) {
  // Goal 8 m behind the robot in the open, the pedestrian standing far off: behind
  // the shield, the shim turns the robot in place before the agent drives.
  const OccupancyGrid open(GridGeometry{400, 200, 0.05, {0, 0}});
  const AgentContext context;
  const ShieldedAgent agent(
      std::make_unique<RotationShimAgent>(std::make_unique<testing::ExplainingAgent>(), RotationShimConfig{}, context),
      {}, context);
  const EvalRun run = one_episode(open, {12, 5, 0}, {4, 5}, {18.0, 8.0}, agent);
  const EpisodeRecord& e = run.episodes[0];
  EXPECT_EQ(e.result.outcome, Outcome::kSuccess);
  // Turning pi - 0.3 rad at 0.5 rad/s takes 28 steps of 0.2 s.
  EXPECT_GE(e.result.count("shim_turns"), 25);
  EXPECT_LE(e.result.count("shim_turns"), 32);
  ASSERT_EQ(run.layers.size(), 2U) << "both layers are found";
  EXPECT_EQ(run.layers[0].name, "rotation_shim") << "innermost first";
  EXPECT_EQ(run.layers[1].name, "safety_shield");
  const nlohmann::json j = nlohmann::json::parse(summary_json(run, summarize(run)));
  EXPECT_NEAR(j.at("rotation_shim").at("share_of_steps_turning").get<double>(),
              static_cast<double>(e.result.count("shim_turns")) / e.result.steps, 1e-12);
  EXPECT_DOUBLE_EQ(j.at("rotation_shim").at("start_angle_rad").get<double>(), RotationShimConfig{}.start_angle_rad);
  const fs::path dir = fs::temp_directory_path() / "hrlnav_eval_shim";
  fs::remove_all(dir);
  write_eval(run, summarize(run), dir);
  const std::string csv = slurp(dir / "episodes.csv");
  EXPECT_NE(csv.substr(0, csv.find('\n')).find(",shim_turns"), std::string::npos);
  fs::remove_all(dir);
  const EvalRun bare = one_episode(open, {12, 5, 0}, {4, 5}, {18.0, 8.0});
  EXPECT_FALSE(nlohmann::json::parse(summary_json(bare, summarize(bare))).contains("rotation_shim"));
  EXPECT_EQ(bare.episodes[0].result.count("shim_turns"), 0);
}

TEST(Evaluate, ABackUpRecoveryBacksAwayFromAStandingPedestrianAndItIsRecorded) {
  // As the shielded run above: the agent stops short of the person standing in its
  // way. With a base that may back up, the recovery backs it away after 2 s of
  // standing, again and again (the agent drives up once more each time), never
  // touching anything.
  Scenario s;
  s.name = "fixed";
  s.env.world = WorldKind::kFixedMap;
  s.env.fixed_map = std::make_shared<const OccupancyGrid>(OccupancyGrid(GridGeometry{400, 200, 0.05, {0, 0}}));
  s.env.start = Pose2{2, 5, 0};
  s.env.goal = Vec2{18, 5};
  s.env.noise_std_max = 0.0;
  s.env.max_steps = 300;
  s.env.robot.reverse_max = 0.2;
  s.has_humans = true;
  s.humans.scripted = {{{8.0, 5.0}, {8.0, 5.0}, 0.0}};
  const AgentContext context{s.env.robot, s.env.lidar};
  DeploymentLayers layers;
  layers.shield = SafetyShieldConfig{};
  layers.back_up = BackUpConfig{.people_wait_s = 4.0};  // someone standing stock-still is not waited for
  const std::unique_ptr<Agent> agent = with_layers(std::make_unique<testing::ExplainingAgent>(), layers, context);
  EvalOptions o;
  o.episodes = 1;
  o.progress = false;
  const EvalRun run = evaluate(s, *agent, o);
  const EpisodeRecord& e = run.episodes[0];
  EXPECT_EQ(e.result.outcome, Outcome::kTimeout);
  EXPECT_EQ(e.result.collisions, 0);
  const int back_ups = e.result.count("back_ups");
  EXPECT_GE(back_ups, 3);
  EXPECT_GE(e.result.count("back_up_steps"), 13 * (back_ups - 1)) << "0.5 m at 0.2 m/s each, the last cut short";
  EXPECT_EQ(e.result.count("people_waits"), 0);
  // The robot did go backwards: some step moved it towards its start.
  bool backed = false;
  for (std::size_t i = 1; i < e.trajectory.size(); ++i)
    backed = backed || e.trajectory[i].x < e.trajectory[i - 1].x - 0.03;
  EXPECT_TRUE(backed);
  ASSERT_EQ(run.layers.size(), 2U);
  EXPECT_EQ(run.layers[1].name, "back_up") << "outermost last";
  const nlohmann::json j = nlohmann::json::parse(summary_json(run, summarize(run)));
  EXPECT_DOUBLE_EQ(j.at("back_up").at("back_ups_per_episode").get<double>(), back_ups);
  EXPECT_EQ(j.at("back_up").at("label"), "+backup+wait");
  EXPECT_DOUBLE_EQ(j.at("back_up").at("people_wait_s").get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(j.at("back_up").at("people_waits_per_episode").get<double>(), 0.0);
  EXPECT_NEAR(j.at("back_up").at("share_of_steps_backing").get<double>(),
              static_cast<double>(e.result.count("back_up_steps")) / e.result.steps, 1e-12);
  const fs::path dir = fs::temp_directory_path() / "hrlnav_eval_back_up";
  fs::remove_all(dir);
  write_eval(run, summarize(run), dir);
  const std::string csv = slurp(dir / "episodes.csv");
  EXPECT_NE(csv.substr(0, csv.find('\n')).find(",back_ups,back_up_steps"), std::string::npos);
  EXPECT_NE(csv.substr(0, csv.find('\n')).find(",people_waits"), std::string::npos);
  fs::remove_all(dir);
  const EvalRun bare = one_episode(OccupancyGrid(GridGeometry{400, 200, 0.05, {0, 0}}), {2, 5, 0}, {18, 5}, {8.0, 5.0});
  EXPECT_FALSE(nlohmann::json::parse(summary_json(bare, summarize(bare))).contains("back_up"));
}

TEST(Evaluate, EveryPoseRecordsItsSurroundings) {
  // A 4 m wide, 20 m long free corridor with walls along y = 0 and y = 4, the
  // robot driving along its centre line towards a goal 12 m ahead, a pedestrian
  // standing beside the route.
  OccupancyGrid g(GridGeometry{400, 81, 0.05, {0, 0}});
  g.fill_rect({0, 0}, {399, 0}, OccupancyGrid::kOccupied);
  g.fill_rect({0, 80}, {399, 80}, OccupancyGrid::kOccupied);
  const EvalRun run = one_episode(g, {2, 2, 0}, {14, 2}, {8.0, 3.6});
  const EpisodeRecord& e = run.episodes[0];
  ASSERT_EQ(e.context.size(), e.trajectory.size());
  const PoseContext& first = e.context.front();
  EXPECT_NEAR(first.goal_distance_m, 12.0, 1e-9);
  EXPECT_NEAR(first.passage_width_m, 4.0 - 0.05, 0.15) << "wall to wall, less the walls' cells";
  EXPECT_LE(first.clearance_m, 2.0);
  EXPECT_GT(first.pedestrian_gap_m, 4.0);
  double closest_pedestrian = 1e9;
  for (std::size_t i = 1; i < e.context.size(); ++i) {
    EXPECT_LT(e.context[i].goal_distance_m, e.context[i - 1].goal_distance_m + 0.2) << "heads for the goal";
    closest_pedestrian = std::min(closest_pedestrian, e.context[i].pedestrian_gap_m);
  }
  EXPECT_LT(closest_pedestrian, 1.5) << "passes the pedestrian";
  EXPECT_GT(e.goal_alignment, 0.95) << "faces the goal all the way";
  EXPECT_NEAR(summarize(run).goal_alignment.mean, e.goal_alignment, 1e-12);
  const fs::path dir = fs::temp_directory_path() / "hrlnav_eval_context";
  fs::remove_all(dir);
  write_eval(run, summarize(run), dir);
  const std::string csv = slurp(dir / "trajectories.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "episode,step,x,y,theta,clearance_m,passage_width_m,pedestrian_gap_m,goal_distance_m");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hrlnav
