#include "hrlnav/scenario/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "hrlnav/core/error.hpp"
#include "hrlnav/map/grid_planner.hpp"
#include "hrlnav/map/rooms_world.hpp"
#include "hrlnav/sim/vec_env.hpp"

#include "support/expect_input_error.hpp"

namespace hrlnav {
namespace {

namespace fs = std::filesystem;
const fs::path kData = HRLNAV_TEST_DATA_DIR;
const fs::path kShared = HRLNAV_SHARED_DIR;

/// A scenario on the generated outdoor world with seed 1 (20 m, open).
std::string outdoor(const std::string& rest) { return "map: {generate: {type: outdoor, seed: 1}}\n" + rest; }

void expect_error(const std::string& yaml, const std::string& key) {
  testing::expect_input_error([&] { parse_scenario(yaml, "test.yaml", kData); }, "test.yaml", key, yaml);
}

TEST(Scenario, BuiltInWorldsLoadWithTheirCrowds) {
  struct Expect {
    const char* name;
    std::size_t humans;
  };
  for (const Expect& w : {Expect{"corridor", 4}, Expect{"building", 9}, Expect{"mall", 8}}) {
    const Scenario s = resolve_scenario(w.name);
    EXPECT_EQ(s.name, w.name);
    EXPECT_EQ(s.env.world, WorldKind::kFixedMap);
    ASSERT_TRUE(s.env.start && s.env.goal);
    EXPECT_EQ(s.humans.scripted.size(), w.humans);
    EXPECT_DOUBLE_EQ(s.env.goal_tolerance, 1.0);
    NavEnv env = s.make_env();
    env.reset(1);
    // Tens of metres to drive.
    EXPECT_GT(polyline_length(env.reference_path()), 40.0) << w.name;
    ASSERT_NE(env.population(), nullptr);
    const DynamicObstacles seen = env.population()->obstacles();
    EXPECT_GT(seen.circles.size() + seen.boxes.size(), w.humans - 1);
  }
  // The corridor's wall forces a detour: the route is far longer than the gap.
  const Scenario corridor = resolve_scenario("corridor");
  EXPECT_LT(distance(corridor.env.start->position(), *corridor.env.goal), 10.0);
}

TEST(Scenario, BuiltInWorldsLeaveRoomBesideTheRobotAllTheWay) {
  // Every passage between start and goal is wider than the collision footprint by at
  // least 0.25 m either side (5 sigma of the worst scan noise), so a robot in its
  // middle is not counted as crashing by the noise alone. The corridor's pillar once
  // left 1.3 m and 1.4 m beside it for the 1.2 m footprint, and no agent got through.
  constexpr double kMargin = 0.25;
  for (const char* name : {"corridor", "building", "mall", "corridor-wide", "building-wide"}) {
    const Scenario s = resolve_scenario(name);
    ASSERT_TRUE(s.env.fixed_map && s.env.start && s.env.goal) << name;
    const double half_width = 0.5 * (s.env.robot.collision.y_max - s.env.robot.collision.y_min);
    const CostMap roomy(*s.env.fixed_map, {s.env.fixed_map->resolution(), half_width + kMargin});
    GridPlanner planner(roomy, Connectivity::kEight);
    EXPECT_TRUE(planner.plan(s.env.start->position(), *s.env.goal)) << name;
  }
}

TEST(Scenario, AnEmptyListOfHumansIsAnEmptyWorld) {
  // Not the random 5-15 pedestrians that a crowd without a list would draw.
  const Scenario s = parse_scenario(outdoor("humans: []\n"), "empty.yaml", kData);
  NavEnv env = s.make_env();
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    env.reset(seed);
    ASSERT_NE(env.population(), nullptr);
    EXPECT_TRUE(env.population()->bodies().empty()) << "seed " << seed;
  }
  // A count still draws people.
  NavEnv crowded = parse_scenario(outdoor("humans: {count: 3}\n"), "crowd.yaml", kData).make_env();
  crowded.reset(0);
  EXPECT_EQ(crowded.population()->bodies().size(), 3U);
}

TEST(Scenario, HumansTowardTheRobotAreReadIntoTheCrowd) {
  const Scenario s = parse_scenario(outdoor("humans: {count: 3, toward_robot: 0.25}\n"), "t.yaml", kData);
  EXPECT_DOUBLE_EQ(s.humans.toward_robot_share, 0.25);
  EXPECT_DOUBLE_EQ(parse_scenario(outdoor("humans: {count: 3}\n"), "n.yaml", kData).humans.toward_robot_share, 0.0);
}

TEST(Scenario, TrainingDistributionAndRandomWorlds) {
  const Scenario t = resolve_scenario("training");
  EXPECT_EQ(t.env.world, WorldKind::kMixed);
  EXPECT_FALSE(t.env.start);
  EXPECT_EQ(t.humans.min_count, 5);
  EXPECT_EQ(t.humans.max_count, 15);
  const Scenario r = parse_scenario(
      "map: {generate: {type: indoor}}\nrobot: random\nhumans: {count: [2, 4]}\nmax_steps: 300\n", "r.yaml", kData);
  EXPECT_EQ(r.env.world, WorldKind::kIndoor);
  EXPECT_EQ(r.env.max_steps, 300);
  NavEnv env = r.make_env();
  env.reset(5);
  EXPECT_GT(distance(env.goal(), env.pose().position()), 10.0);
  const Scenario fixed = parse_scenario(outdoor("robot: {random: true, goal_tolerance: 0.7}\n"), "f.yaml", kData);
  EXPECT_EQ(fixed.env.world, WorldKind::kFixedMap);
  EXPECT_DOUBLE_EQ(fixed.env.goal_tolerance, 0.7);
}

TEST(Scenario, OfficeFloorsOfRoomsWithTheirDoorWidths) {
  const Scenario doors = resolve_scenario("training-doors");  // worlds/training-doors
  EXPECT_EQ(doors.env.world, WorldKind::kMixed);
  EXPECT_DOUBLE_EQ(doors.env.rooms_probability, 0.4);
  EXPECT_DOUBLE_EQ(doors.env.rooms.min_door, 1.6);
  EXPECT_DOUBLE_EQ(doors.env.rooms.max_door, 2.6);
  EXPECT_DOUBLE_EQ(doors.env.cost_map.inflation_radius, kRoomsPlanningInflation);
  // The paper's mix draws no rooms (and then no extra random number: generate_world).
  EXPECT_DOUBLE_EQ(training_scenario().env.rooms_probability, 0.0);
  const Scenario one = parse_scenario("map: {generate: {type: rooms, seed: 5}}\n", "r.yaml", kData);
  ASSERT_TRUE(one.env.fixed_map);
  Rng rng(5);
  EXPECT_EQ(one.env.fixed_map->cells(), generate_rooms_world({}, rng).cells());
  // Every episode in a new world of rooms, from the environment itself.
  NavEnv env = parse_scenario("map: {generate: {type: rooms}}\nplanning_inflation: 0.5\nhumans: []\n", "r.yaml", kData)
                   .make_env();
  env.reset(1);
  EXPECT_DOUBLE_EQ(env.world().map->geometry().width_m(), RoomsWorldConfig{}.size);
}

TEST(Scenario, GeneratedWorldsTakeTheirCorridorWidthAndIndoorShare) {
  const Scenario narrow = resolve_scenario("training-narrow");  // worlds/training-narrow
  EXPECT_EQ(narrow.env.world, WorldKind::kMixed);
  EXPECT_DOUBLE_EQ(narrow.env.indoor_probability, 0.7);
  EXPECT_EQ(narrow.env.indoor.min_corridor_radius, 2);
  EXPECT_EQ(narrow.env.indoor.max_corridor_radius, 4);
  EXPECT_EQ(narrow.humans.min_count, 5);  // otherwise the training distribution
  EXPECT_EQ(narrow.humans.max_count, 15);
  EXPECT_DOUBLE_EQ(narrow.env.min_goal_distance, training_scenario().env.min_goal_distance);
  // One fixed world drawn with 1-cell corridors is mostly rock: far less free
  // space than the same seed with the paper's 3-4.
  const auto free_share = [](const std::string& radius) {
    const Scenario s =
        parse_scenario("map: {generate: {type: indoor, seed: 3, corridor_radius: " + radius + "}}\n", "w.yaml", kData);
    const auto counts = s.env.fixed_map->counts();
    return static_cast<double>(counts.free) / static_cast<double>(counts.free + counts.occupied + counts.unknown);
  };
  EXPECT_LT(free_share("1"), 0.7 * free_share("[3, 4]"));
}

TEST(Scenario, GeneratedWorldsTakeSlamLikeClutter) {
  const auto occupied_share = [](const std::string& slam) {
    const Scenario s = parse_scenario("map: {generate: {type: outdoor, seed: 4" + slam + "}}\n", "t.yaml", kData);
    const auto c = s.env.fixed_map->counts();
    return static_cast<double>(c.occupied) / static_cast<double>(s.env.fixed_map->cells().size());
  };
  const double plain = occupied_share("");
  const double slam = occupied_share(", slam: {ragged: 0.3, speckle: 0.01, clutter_per_100m2: 2}");
  EXPECT_GT(slam, plain + 0.005);
  EXPECT_LT(slam, plain + 0.1);
  // The training world with them: episodes still find starts and goals.
  NavEnv env = resolve_scenario("training-slam").make_env();
  for (std::uint64_t seed = 1; seed <= 3; ++seed) EXPECT_NO_THROW(env.reset(seed)) << seed;
  expect_error("map: {generate: {type: indoor, slam: {speckle: 2}}}\n", "map.generate.slam.speckle");
  expect_error("map: {generate: {type: indoor, slam: {speckle_band: 0}}}\n", "map.generate.slam.speckle_band");
  expect_error("map: {generate: {type: indoor, slam: {ragged: 0.2, probability: -0.1}}}\n",
               "map.generate.slam.probability");
  expect_error("map: {generate: {type: indoor, slam: {dust: 1}}}\n", "map.generate.slam.dust");
  try {  // bounds as they are written, not as "[0.000000, 1.000000]"
    parse_scenario("map: {generate: {type: indoor, slam: {speckle: 2}}}\n", "test.yaml", kData);
    ADD_FAILURE() << "speckle 2 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("must be in [0, 1]"), std::string::npos) << e.what();
  }
}

TEST(Scenario, MapFileRelativeToTheScenario) {
  const Scenario s = parse_scenario(
      "map: {file: small_map.yaml, resolution_scale: 2.0, origin: [0, 0], unknown_as: free}\n", "m.yaml", kData);
  ASSERT_TRUE(s.env.fixed_map);
  EXPECT_DOUBLE_EQ(s.env.fixed_map->resolution(), 1.0);
  EXPECT_EQ(s.env.fixed_map->counts().unknown, 1U);
  const Scenario occupied = parse_scenario("map: {file: small_map.yaml, unknown_as: occupied}\n", "m.yaml", kData);
  EXPECT_EQ(occupied.env.fixed_map->counts().unknown, 0U);
}

TEST(Scenario, UnknownCellsAreOccupiedOrFreeAndNothingElse) {
  expect_error("map: {file: small_map.yaml, unknown_as: lava}\n", "map.unknown_as");
  expect_error("map: {file: small_map.yaml, unknown_is_occupied: false}\n", "map.unknown_is_occupied");
  expect_error("map: file:small_map.yaml\n", "map");  // not a mapping: refused, not thrown past the reader
}

/// Sets an environment variable for the lifetime of the object.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_) {
      ::setenv(name_, old_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(Scenario, MapFileFoundAlongTheMapSearchPathFirst) {
  // A scenario folder without the map: found through --map-path or $HRLNAV_MAP_PATH.
  const fs::path elsewhere = fs::path(::testing::TempDir()) / "hrlnav_map_search";
  fs::create_directories(elsewhere);
  const std::string yaml = "map: {file: small_map.yaml}\n";
  const ScopedEnv no_env("HRLNAV_MAP_PATH", "");
  EXPECT_EQ(parse_scenario(yaml, "m.yaml", elsewhere, {kData}).env.fixed_map->width(), 8);
  {
    const ScopedEnv env("HRLNAV_MAP_PATH", "/nonexistent:" + kData.string());
    EXPECT_EQ(parse_scenario(yaml, "m.yaml", elsewhere).env.fixed_map->width(), 8);
  }
  // The search path comes before the scenario's folder: a same-named map there loses.
  fs::copy_file(kData / "split_map.yaml", elsewhere / "small_map.yaml", fs::copy_options::overwrite_existing);
  fs::copy_file(kData / "split_map.pgm", elsewhere / "split_map.pgm", fs::copy_options::overwrite_existing);
  EXPECT_NE(parse_scenario(yaml, "m.yaml", elsewhere).env.fixed_map->width(), 8);
  EXPECT_EQ(parse_scenario(yaml, "m.yaml", elsewhere, {kData}).env.fixed_map->width(), 8);
  fs::remove_all(elsewhere);
}

TEST(Scenario, MissingMapSaysWhereItLookedAndWhereThePapersMapsAre) {
  const ScopedEnv env("HRLNAV_MAP_PATH", "/nowhere/a:/nowhere/b");
  try {
    parse_scenario("map: {file: atc_missing.yaml}\n", "m.yaml", kData, {"/nowhere/cli"});
    ADD_FAILURE() << "a missing map was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "map.file");
    const std::string what = e.what();
    for (const char* dir : {"/nowhere/cli", "/nowhere/a", "/nowhere/b", "--map-path", "leekwoon/hrl-nav"}) {
      EXPECT_NE(what.find(dir), std::string::npos) << dir << " missing from: " << what;
    }
    EXPECT_NE(what.find(kData.string()), std::string::npos) << what;
  }
}

TEST(Scenario, PedestriansKeepTheClearanceFromTheRobotThatTheScenarioAsksFor) {
  const auto clearance = [](const std::string& extra) {
    return parse_scenario("map: {generate: {type: outdoor, seed: 1}}\n" + extra, "c.yaml", kData)
        .humans.robot_clearance;
  };
  EXPECT_DOUBLE_EQ(clearance(""), PedestrianConfig{}.robot_clearance);
  EXPECT_DOUBLE_EQ(clearance("human_robot_clearance: 0.6\n"), 0.6);
}

TEST(Scenario, PedestriansKeepOutOfTheRobotsCollisionFootprintUnlessTheScenarioSaysNot) {
  const auto parse = [](const std::string& extra) {
    return parse_scenario("map: {generate: {type: outdoor, seed: 1}}\n" + extra, "k.yaml", kData);
  };
  EXPECT_TRUE(parse("").humans.keep_out_of_robot);
  EXPECT_FALSE(parse("human_keep_out_of_robot: false\n").humans.keep_out_of_robot);
  EXPECT_FALSE(parse("").humans.turn_back_when_stuck);
  EXPECT_TRUE(parse("human_turn_back_when_stuck: true\n").humans.turn_back_when_stuck);
}

TEST(Scenario, ValidationErrorsNameTheKey) {
  expect_error("name: x\n", "map");
  expect_error("- a list\n", "");
  expect_error("map: {generate: {type: indoor}}\ncolour: red\n", "colour");
  expect_error("map: {generate: {type: moon}}\n", "map.generate.type");
  expect_error("map: {generate: {type: indoor, size: 3}}\n", "map.generate.size");
  expect_error("map: {generate: {type: indoor, corridor_radius: [0, 3]}}\n", "map.generate.corridor_radius");
  expect_error("map: {generate: {type: indoor, corridor_radius: [2.5, 3]}}\n", "map.generate.corridor_radius");
  expect_error("map: {generate: {type: indoor, corridor_radius: [4, 2]}}\n", "map.generate.corridor_radius");
  expect_error("map: {generate: {type: indoor, corridor_radius: 99}}\n", "map.generate.corridor_radius");
  expect_error("map: {generate: {type: mixed, indoor_probability: 1.5}}\n", "map.generate.indoor_probability");
  expect_error("map: {generate: {type: mixed, rooms_probability: -0.1}}\n", "map.generate.rooms_probability");
  expect_error("map: {generate: {type: rooms, rooms_probability: 0.5}}\n", "map.generate.rooms_probability");
  expect_error("map: {generate: {type: rooms, door_width: [0, 2]}}\n", "map.generate.door_width");
  expect_error("map: {generate: {type: rooms, door_width: [1.6, 3.9]}}\n", "map.generate.door_width");
  expect_error("map: {generate: {type: rooms, door_width: wide}}\n", "map.generate.door_width");
  expect_error("map: {generate: {type: outdoor, indoor_probability: 0.5}}\n", "map.generate.indoor_probability");
  expect_error("map: {file: missing.yaml}\n", "map.file");
  expect_error("map: {file: small_map.yaml, generate: {type: indoor}}\n", "map");
  expect_error("map: {file: small_map.yaml, resolution_scale: -1}\n", "map.resolution_scale");
  expect_error(outdoor("robot: {start: [10, 10, 0]}\n"), "robot.goal");
  expect_error(outdoor("robot: {start: [10, 10], goal: [15, 10], speed: 3}\n"), "robot.speed");
  expect_error(outdoor("robot: {start: [0.1, 0.1, 0], goal: [15, 10]}\n"), "robot.start");  // in the border wall
  expect_error(outdoor("robot: {start: [10, 10, 0], goal: [90, 10]}\n"), "robot.goal");     // outside the map
  expect_error(outdoor("robot: {start: [10, 10, 0], goal: [0.1, 10]}\n"), "robot.goal");    // inside the wall
  expect_error(outdoor("robot: {start: [a, 10, 0], goal: [15, 10]}\n"), "robot.start");
  expect_error(outdoor("robot: fly\n"), "robot");
  expect_error(outdoor("humans: {count: [9, 3]}\n"), "humans.count");
  expect_error(outdoor("humans: {count: 2.5}\n"), "humans.count");
  expect_error(outdoor("humans: {count: 3, toward_robot: 1.5}\n"), "humans.toward_robot");
  expect_error(outdoor("humans: {count: 3, toward_robot: some}\n"), "humans.toward_robot");
  expect_error(outdoor("humans: [{start: [10, 10]}]\n"), "humans[0]");
  expect_error(outdoor("humans: [{start: [0.1, 0.1], goal: [10, 10]}]\n"), "humans[0].start");
  expect_error(outdoor("humans: [{start: [10, 10], goal: [10, 12], speed: -1}]\n"), "humans[0].speed");
  expect_error(outdoor("human_speed: [0.5, 0.1]\n"), "human_speed");
  expect_error(outdoor("human_robot_clearance: -0.1\n"), "human_robot_clearance");
  expect_error(outdoor("human_robot_clearance: far\n"), "human_robot_clearance");
  expect_error(outdoor("human_keep_out_of_robot: sometimes\n"), "human_keep_out_of_robot");
  expect_error(outdoor("human_turn_back_when_stuck: 3\n"), "human_turn_back_when_stuck");
  expect_error(outdoor("max_steps: 0\n"), "max_steps");
  expect_error(outdoor("end_on_crash: maybe\n"), "end_on_crash");
  expect_error(outdoor("scan_noise_max: -0.01\n"), "scan_noise_max");
  expect_error(outdoor("scan_noise_max: loud\n"), "scan_noise_max");
  expect_error("map: {generate: {type: indoor}}\nrobot: [\n", "yaml");
}

TEST(Scenario, TheScanNoiseCanBeSetOrSwitchedOff) {
  EXPECT_DOUBLE_EQ(parse_scenario(outdoor(""), "test.yaml", kData).env.noise_std_max, 0.05);  // the paper's
  EXPECT_DOUBLE_EQ(parse_scenario(outdoor("scan_noise_max: 0\n"), "test.yaml", kData).env.noise_std_max, 0.0);
  EXPECT_DOUBLE_EQ(parse_scenario(outdoor("scan_noise_max: 0.02\n"), "test.yaml", kData).env.noise_std_max, 0.02);
}

TEST(Scenario, SizesPastTheirBoundsAreRefusedByName) {
  expect_error("map: {file: small_map.yaml, resolution_scale: 1e6}\n", "map.resolution_scale");
  expect_error(outdoor("max_steps: 1e12\n"), "max_steps");
  expect_error(outdoor("max_steps: 2000000\n"), "max_steps");
  expect_error(outdoor("robot: {start: [10, 10, 0], goal: [15, 10], goal_tolerance: 1e9}\n"), "robot.goal_tolerance");
  expect_error(outdoor("humans: {count: 201}\n"), "humans.count");
  std::string crowd = "humans:\n";
  for (int i = 0; i < 201; ++i) crowd += "  - {start: [10, 10], goal: [12, 10]}\n";
  expect_error(outdoor(crowd), "humans");
}

TEST(Scenario, ARepeatedKeyIsRefusedNotSilentlyShadowed) {
  expect_error(outdoor("max_steps: 10\nmax_steps: 20\n"), "max_steps");
  expect_error(outdoor("robot: {start: [10, 10, 0], goal: [15, 10], goal: [12, 10]}\n"), "robot.goal");
}

TEST(Scenario, ScenarioFileThatIsADeviceOrFolderIsRefused) {
  testing::expect_input_error([] { load_scenario("/dev/zero"); }, "/dev/zero", "file", "/dev/zero");
  testing::expect_input_error([] { load_scenario(kData); }, kData.string(), "file", "a folder");
}

TEST(Scenario, UnreachableGoalIsRefused) {
  // A wall right across the outdoor world.
  const std::string yaml =
      "map: {file: " + (kData / "split_map.yaml").string() + "}\nrobot: {start: [2, 5, 0], goal: [8, 5]}\n";
  expect_error(yaml, "robot.goal");
}

TEST(Scenario, TheCrowdModelIsChosenByNameAndSteersThePeople) {
  const Scenario orca = parse_scenario(outdoor("humans: {count: 8}\n"), "o.yaml", kData);
  const Scenario social =
      parse_scenario(outdoor("humans: {count: 8}\ncrowd: {model: social-force}\n"), "s.yaml", kData);
  EXPECT_EQ(orca.crowd_model, "orca");
  EXPECT_EQ(social.crowd_model, "social-force");
  // Same seed, same people at the start; the models then walk them differently.
  NavEnv a = orca.make_env(), b = social.make_env();
  a.reset(3);
  b.reset(3);
  ASSERT_EQ(a.population()->bodies().size(), b.population()->bodies().size());
  EXPECT_EQ(a.population()->bodies()[0].center, b.population()->bodies()[0].center);
  for (int k = 0; k < 25; ++k) {
    a.step({});
    b.step({});
  }
  double apart = 0.0;
  for (std::size_t i = 0; i < a.population()->bodies().size(); ++i)
    apart += distance(a.population()->bodies()[i].center, b.population()->bodies()[i].center);
  EXPECT_GT(apart, 0.1);
  expect_error(outdoor("crowd: {model: boids}\n"), "crowd.model");
  expect_error(outdoor("crowd: social-force\n"), "crowd");
  expect_error(outdoor("crowd: {}\n"), "crowd.model");
}

TEST(Scenario, UnknownBuiltInNameIsAnError) { EXPECT_THROW(resolve_scenario("atlantis"), InputError); }

Twist restore_action(int env, int step) { return {0.5, 0.64 * std::sin(0.05 * step + env)}; }

TEST(Scenario, ARestoredVecEnvContinuesExactlyWhereTheSavedOneStood) {
  // SLAM-like generated worlds with people, whose steps must replay too.
  Scenario scenario = resolve_scenario("training-slam");
  scenario.env.max_steps = 60;
  const NavEnv prototype = scenario.make_env();
  VecEnv original(prototype, 3, {.threads = 2});
  original.set_goal_distance_range(2.0, 4.0);
  (void)original.reset(99);
  std::vector<std::vector<Twist>> open(3);  // each slot's open episode's commands
  std::vector<Twist> actions(3);
  const auto step = [&](VecEnv& vec, int s, std::vector<std::vector<Twist>>* record) {
    for (int i = 0; i < 3; ++i) actions[static_cast<std::size_t>(i)] = restore_action(i, s);
    std::vector<StepResult> results = vec.step(actions);
    for (std::size_t i = 0; record != nullptr && i < results.size(); ++i) {
      (*record)[i].push_back(actions[i]);
      if (results[i].terminated || results[i].truncated) (*record)[i].clear();
    }
    return results;
  };
  for (int s = 0; s < 130; ++s) {
    if (s == 70) original.set_goal_distance_range(3.0, 6.0);  // the curriculum moves on midway
    (void)step(original, s, &open);
  }
  const std::vector<VecEnvSlotState> states = original.slot_states();
  VecEnv restored(prototype, 3, {.threads = 1});
  restored.set_goal_distance_range(3.0, 6.0);
  const std::vector<Observation> now = restored.restore(original.seed(), states, open);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(now[static_cast<std::size_t>(i)].scan, original.env(i).observation().scan) << "slot " << i;
    EXPECT_EQ(restored.env(i).pose().x, original.env(i).pose().x);
    EXPECT_EQ(restored.episodes_started(i), original.episodes_started(i));
  }
  int ends = 0;
  for (int s = 130; s < 260; ++s) {
    const std::vector<StepResult> a = step(original, s, nullptr), b = step(restored, s, nullptr);
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a[i].observation.scan, b[i].observation.scan) << "step " << s << ", slot " << i;
      ASSERT_EQ(a[i].terminated, b[i].terminated);
      ends += a[i].terminated || a[i].truncated ? 1 : 0;
    }
  }
  EXPECT_GT(ends, 3) << "episodes prepared before and after the restore were compared";
  // Commands that end the episode early are not this simulator's record.
  std::vector<std::vector<Twist>> too_long = open;
  too_long[0].assign(200, Twist{0.5, 0.0});
  VecEnv other(prototype, 3);
  EXPECT_THROW((void)other.restore(original.seed(), states, too_long), std::runtime_error);
}

TEST(Scenario, SameSeedSameEpisodeOnOneOrTwoThreads) {
  const Scenario s = resolve_scenario("building");
  const NavEnv prototype = s.make_env();
  std::vector<std::vector<double>> traces;
  for (const int threads : {1, 2}) {
    VecEnv vec(prototype, 3, {.threads = threads});
    vec.reset(77);
    std::vector<double> trace;
    const std::vector<Twist> actions(3, Twist{0.3, 0.2});
    for (int i = 0; i < 60; ++i) {
      for (const StepResult& r : vec.step(actions)) {
        trace.push_back(r.observation.scan[10]);
        trace.push_back(r.observation.scan[300]);
        trace.push_back(r.info.distance_to_goal);
      }
    }
    traces.push_back(trace);
  }
  EXPECT_EQ(traces[0], traces[1]);
}

/// The paper's three scenarios on the real maps (the reference's starts, goals and
/// people) and the development worlds on the other three load, and an episode runs
/// in each.
TEST(Scenario, RealMapWorldsLoadAndRun) {
  if (!fs::exists(kShared / "maps" / "atc.yaml")) GTEST_SKIP() << "../shared/maps is not present";
  for (const char* world :
       {"paper-corridor", "paper-building", "paper-mall", "dev-floor3", "dev-house", "dev-indoor"}) {
    const Scenario s = resolve_scenario(world, {kShared / "maps"});
    EXPECT_EQ(s.env.max_steps, 1000) << world;
    EXPECT_DOUBLE_EQ(s.env.goal_tolerance, 1.0) << world;
    NavEnv env = s.make_env();
    env.reset(1);
    for (int i = 0; i < 100 && !env.episode_over(); ++i) env.step({0.3, 0.0});
    EXPECT_GT(env.steps(), 0) << world;
  }
}

TEST(Scenario, RealMallMapWithScriptedPedestrians) {
  const fs::path atc = kShared / "maps" / "atc.yaml";
  if (!fs::exists(atc)) GTEST_SKIP() << "../shared/maps is not present";
  const std::string yaml =
      "name: atc\nmap: {file: " + atc.string() +
      ", resolution_scale: 1.2, origin: [0, 0]}\n"
      "robot: random\n"
      "humans:\n  - {start: [60.0, 30.0], goal: [45.0, 20.0]}\n  - {start: [30.0, 10.0], goal: [70.0, 12.0]}\n";
  const Scenario s = parse_scenario(yaml, "atc_test.yaml", kData);
  EXPECT_NEAR(s.env.fixed_map->resolution(), 0.06, 1e-12);
  NavEnv env = s.make_env();
  env.reset(3);
  for (int i = 0; i < 50 && !env.episode_over(); ++i) env.step({0.0, 0.2});
  ASSERT_NE(env.population(), nullptr);
  EXPECT_EQ(env.population()->obstacles().circles.size() / 2 + env.population()->obstacles().boxes.size(), 2U);
}

}  // namespace
}  // namespace hrlnav
