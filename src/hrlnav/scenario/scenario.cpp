#include "hrlnav/scenario/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <set>
#include <string_view>
#include <vector>

#include "hrlnav/core/error.hpp"
#include "hrlnav/core/file_reading.hpp"
#include "hrlnav/core/install_paths.hpp"
#include "hrlnav/map/grid_planner.hpp"
#include "hrlnav/map/ros_map.hpp"
#include "hrlnav/scenario/yaml_reader.hpp"

#ifndef HRLNAV_WORLDS_DIR
#define HRLNAV_WORLDS_DIR "worlds"
#endif

namespace hrlnav {

namespace {

/// The map file `name` (relative) along the search path, then in `base_dir`.
std::filesystem::path find_map(const std::filesystem::path& name, const YamlReader& r, const MapSearchPath& map_path,
                               const std::filesystem::path& base_dir) {
  std::vector<std::filesystem::path> dirs = map_path;
  if (const char* env = std::getenv("HRLNAV_MAP_PATH"); env != nullptr) {
    std::string_view rest(env);
    while (!rest.empty()) {
      const std::size_t colon = rest.find(':');
      const std::string_view dir = rest.substr(0, colon);
      if (!dir.empty()) dirs.emplace_back(dir);
      rest = colon == std::string_view::npos ? std::string_view{} : rest.substr(colon + 1);
    }
  }
  dirs.push_back(base_dir);
  std::string searched;
  for (const auto& dir : dirs) {
    const std::filesystem::path candidate = dir / name;
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec)) return candidate;
    searched += (searched.empty() ? "" : ", ") + (dir.empty() ? std::string(".") : dir.string());
  }
  r.fail("map.file", "map file '" + name.string() + "' not found in " + searched +
                         " (add its folder with --map-path DIR or HRLNAV_MAP_PATH; the paper's maps are in the "
                         "maps/ folder of https://github.com/leekwoon/hrl-nav, MIT licence)");
}

void parse_map(const YAML::Node& node, const YamlReader& r, const std::filesystem::path& base_dir,
               const MapSearchPath& map_path, Scenario& s) {
  if (node.IsMap() && node["unknown_is_occupied"]) {
    r.fail("map.unknown_is_occupied", "renamed: use unknown_as: occupied or free");
  }
  r.only_keys(node, "map", {"file", "resolution_scale", "origin", "unknown_as", "generate"});
  if (node["generate"]) {
    if (node["file"]) r.fail("map", "give either 'file' or 'generate', not both");
    const YAML::Node gen = node["generate"];
    r.only_keys(gen, "map.generate",
                {"type", "seed", "indoor_probability", "rooms_probability", "corridor_radius", "door_width", "slam"});
    const std::string type = gen["type"] ? r.text(gen["type"], "map.generate.type") : "mixed";
    WorldKind kind = WorldKind::kMixed;
    if (type == "indoor")
      kind = WorldKind::kIndoor;
    else if (type == "outdoor")
      kind = WorldKind::kOutdoor;
    else if (type == "rooms")
      kind = WorldKind::kRooms;
    else if (type != "mixed")
      r.fail("map.generate.type", "unknown world type '" + type + "' (indoor, outdoor, rooms or mixed)");
    const auto probability = [&](const char* key, double& out) {
      if (!gen[key]) return;
      const std::string field = std::string("map.generate.") + key;
      if (kind != WorldKind::kMixed) r.fail(field, "only for type: mixed");
      out = r.number(gen[key], field);
      if (!(out >= 0.0 && out <= 1.0)) r.fail(field, "must be in [0, 1]");
    };
    probability("indoor_probability", s.env.indoor_probability);
    probability("rooms_probability", s.env.rooms_probability);
    if (gen["door_width"]) {  // m, rooms worlds
      const auto [lo, hi] = r.range(gen["door_width"], "map.generate.door_width");
      const RoomsWorldConfig& rooms = s.env.rooms;
      const double widest = rooms.min_room - 2.0 * rooms.door_margin;
      if (!(lo > 0.0) || hi > widest) {
        char message[64];
        std::snprintf(message, sizeof message, "expected widths in (0, %.1f] m", widest);
        r.fail("map.generate.door_width", message);
      }
      s.env.rooms.min_door = lo;
      s.env.rooms.max_door = hi;
    }
    if (gen["corridor_radius"]) {  // half-widths in coarse cells (0.5 m each by default), drawn per world
      const auto [lo, hi] = r.range(gen["corridor_radius"], "map.generate.corridor_radius");
      const int limit = s.env.indoor.coarse_size / 4;
      if (lo < 1 || hi > limit || lo != std::floor(lo) || hi != std::floor(hi)) {
        r.fail("map.generate.corridor_radius", "expected whole numbers in 1.." + std::to_string(limit));
      }
      s.env.indoor.min_corridor_radius = static_cast<int>(lo);
      s.env.indoor.max_corridor_radius = static_cast<int>(hi);
    }
    if (const YAML::Node slam = gen["slam"]) {  // SLAM-like clutter, drawn per world
      r.only_keys(slam, "map.generate.slam", {"probability", "ragged", "speckle", "speckle_band", "clutter_per_100m2"});
      SlamArtifactsConfig& c = s.env.slam;
      const auto value = [&](const char* key, double& out, double hi) {
        if (slam[key]) out = r.number_in(slam[key], std::string("map.generate.slam.") + key, 0.0, hi);
      };
      value("probability", c.probability, 1.0);
      value("ragged", c.ragged, 1.0);
      value("speckle", c.speckle, 1.0);
      value("speckle_band", c.speckle_band_m, 10.0);
      if (!(c.speckle_band_m > 0.0)) r.fail("map.generate.slam.speckle_band", "must be in (0, 10] m");
      value("clutter_per_100m2", c.clutter_per_100m2, 100.0);
    }
    if (gen["seed"]) {  // one fixed world
      const auto seed = static_cast<std::uint64_t>(r.integer(gen["seed"], "map.generate.seed"));
      Rng rng(seed);
      s.env.fixed_map = std::make_shared<const OccupancyGrid>(generate_world(kind, s.env, rng));
      s.env.world = WorldKind::kFixedMap;
    } else {
      s.env.world = kind;  // a new world every episode
    }
    return;
  }
  if (!node["file"]) r.fail("map", "needs 'file' (a map_server YAML) or 'generate'");
  MapLoadOptions options;
  if (node["resolution_scale"]) {
    options.resolution_scale = r.number(node["resolution_scale"], "map.resolution_scale");
    if (options.resolution_scale < kMinResolutionScale || options.resolution_scale > kMaxResolutionScale) {
      r.fail("map.resolution_scale", "must be in 0.01-100");
    }
  }
  if (node["origin"]) options.origin = r.point(node["origin"], "map.origin");
  if (node["unknown_as"]) {
    const std::string as = r.text(node["unknown_as"], "map.unknown_as");
    if (as != "occupied" && as != "free") r.fail("map.unknown_as", "expected occupied or free, got '" + as + "'");
    options.unknown_is_occupied = as == "occupied";
  }
  std::filesystem::path file = r.text(node["file"], "map.file");
  if (file.is_relative()) {
    file = find_map(file, r, map_path, base_dir);
  } else if (!std::filesystem::exists(file)) {
    r.fail("map.file", "map file '" + file.string() + "' does not exist");
  }
  s.env.fixed_map = std::make_shared<const OccupancyGrid>(load_ros_map(file, options));
  s.env.world = WorldKind::kFixedMap;
}

void parse_robot(const YAML::Node& node, const YamlReader& r, Scenario& s) {
  if (node.IsScalar()) {
    if (r.text(node, "robot") != "random") r.fail("robot", "expected 'random' or a mapping with start and goal");
    return;  // sampled as in training
  }
  r.only_keys(node, "robot", {"start", "goal", "goal_tolerance", "random", "min_goal_distance", "max_goal_distance"});
  const bool random = node["random"] && r.boolean(node["random"], "robot.random");
  if (node["goal_tolerance"]) {
    s.env.goal_tolerance = r.number(node["goal_tolerance"], "robot.goal_tolerance");
    if (s.env.goal_tolerance <= 0.0 || s.env.goal_tolerance > kMaxGoalTolerance) {
      r.fail("robot.goal_tolerance", "must be in (0, 10] m");
    }
  }
  if (node["min_goal_distance"])
    s.env.min_goal_distance = r.number(node["min_goal_distance"], "robot.min_goal_distance");
  if (node["max_goal_distance"])
    s.env.max_goal_distance = r.number(node["max_goal_distance"], "robot.max_goal_distance");
  if (s.env.min_goal_distance < 0.0 || s.env.max_goal_distance <= s.env.min_goal_distance) {
    r.fail("robot.max_goal_distance", "need 0 <= min_goal_distance < max_goal_distance");
  }
  if (random) {
    if (node["start"] || node["goal"]) r.fail("robot", "a random robot takes no start or goal");
    return;
  }
  if (!node["start"]) r.fail("robot.start", "missing ([x, y, heading])");
  if (!node["goal"]) r.fail("robot.goal", "missing ([x, y])");
  const auto start = r.numbers(node["start"], "robot.start", 2, 3);
  s.env.start = Pose2{start[0], start[1], start.size() == 3 ? start[2] : 0.0};
  s.env.goal = r.point(node["goal"], "robot.goal");
  s.env.goal_tolerance = node["goal_tolerance"] ? s.env.goal_tolerance : 1.0;  // the paper's evaluation tolerance
}

void parse_humans(const YAML::Node& node, const YamlReader& r, Scenario& s) {
  s.has_humans = true;
  if (node.IsSequence()) {
    // A list is the whole crowd: `humans: []` means nobody, not the random default.
    s.humans.min_count = s.humans.max_count = 0;
    if (node.size() > static_cast<std::size_t>(kMaxHumans)) {
      r.fail("humans", "lists " + std::to_string(node.size()) + " people, at most 200");
    }
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string key = "humans[" + std::to_string(i) + "]";
      r.only_keys(node[i], key, {"start", "goal", "speed"});
      if (!node[i]["start"] || !node[i]["goal"]) r.fail(key, "needs start and goal");
      ScriptedPedestrian p;
      p.start = r.point(node[i]["start"], key + ".start");
      p.goal = r.point(node[i]["goal"], key + ".goal");
      if (node[i]["speed"]) {
        p.speed = r.number(node[i]["speed"], key + ".speed");
        if (*p.speed < 0.0) r.fail(key + ".speed", "must be >= 0");
      }
      s.humans.scripted.push_back(p);
    }
    return;
  }
  r.only_keys(node, "humans", {"count", "legs_fraction", "toward_robot"});
  if (!node["count"]) r.fail("humans", "expected a list of {start, goal} or {count: N | [lo, hi]}");
  const auto [lo, hi] = r.range(node["count"], "humans.count");
  if (lo < 0 || lo != std::floor(lo) || hi != std::floor(hi) || hi > kMaxHumans) {
    r.fail("humans.count", "expected whole numbers in 0..200");
  }
  s.humans.min_count = static_cast<int>(lo);
  s.humans.max_count = static_cast<int>(hi);
  if (node["legs_fraction"])
    s.humans.legs_fraction = r.number_in(node["legs_fraction"], "humans.legs_fraction", 0.0, 1.0);
  if (node["toward_robot"])
    s.humans.toward_robot_share = r.number_in(node["toward_robot"], "humans.toward_robot", 0.0, 1.0);
}

/// Fixed start/goal and scripted routes must be usable: checked once, here.
void validate_fixed_world(const YamlReader& r, Scenario& s) {
  if (s.env.world != WorldKind::kFixedMap) return;
  const OccupancyGrid& map = *s.env.fixed_map;
  const World world(s.env.fixed_map, s.env.cost_map);
  const GridGeometry& g = map.geometry();
  const auto inside = [&](Vec2 p) { return g.contains(g.world_to_cell(p)); };
  if (s.env.start) {
    const Vec2 start = s.env.start->position();
    if (!inside(start)) r.fail("robot.start", "outside the map");
    const Lidar lidar(s.env.lidar);
    std::vector<float> scan(static_cast<std::size_t>(lidar.rays()));
    lidar.scan(world.caster, *s.env.start, {}, scan);
    const auto thr = lidar.threshold_scan(s.env.robot.collision);
    for (std::size_t i = 0; i < scan.size(); ++i) {
      if (scan[i] < thr[i]) r.fail("robot.start", "the robot's footprint overlaps an obstacle there");
    }
  }
  if (s.env.goal) {
    if (!inside(*s.env.goal)) r.fail("robot.goal", "outside the map");
    if (map.is_obstacle(*s.env.goal)) r.fail("robot.goal", "inside an obstacle");
  }
  if (s.env.start && s.env.goal) {
    // Reachable for a robot as wide as its collision footprint.
    const double half_width = 0.5 * (s.env.robot.collision.y_max - s.env.robot.collision.y_min);
    const CostMap narrow(map, {s.env.cost_map.resolution, half_width});
    GridPlanner planner(narrow, Connectivity::kEight);
    if (!planner.plan(s.env.start->position(), *s.env.goal)) {
      r.fail("robot.goal", "unreachable from robot.start (no path as wide as the robot's collision footprint)");
    }
  }
  GridPlanner planner(world.cost_map, Connectivity::kEight);
  for (std::size_t i = 0; i < s.humans.scripted.size(); ++i) {
    const std::string key = "humans[" + std::to_string(i) + "]";
    const ScriptedPedestrian& p = s.humans.scripted[i];
    if (!inside(p.start)) r.fail(key + ".start", "outside the map");
    if (!inside(p.goal)) r.fail(key + ".goal", "outside the map");
    if (world.cost_map.is_blocked(world.cost_map.geometry().world_to_cell(p.start))) {
      r.fail(key + ".start", "inside an obstacle or too close to one (within planning_inflation)");
    }
    if (world.cost_map.is_blocked(world.cost_map.geometry().world_to_cell(p.goal))) {
      r.fail(key + ".goal", "inside an obstacle or too close to one (within planning_inflation)");
    }
    if (!planner.plan(p.start, p.goal)) r.fail(key + ".goal", "no walkable route from the start");
  }
}

}  // namespace

NavEnv Scenario::make_env() const {
  std::unique_ptr<Population> crowd;
  if (has_humans) {
    PedestrianConfig pc = humans;
    pc.robot_body = env.robot.body;
    pc.robot_keep_out = env.robot.collision;
    crowd = std::make_unique<Pedestrians>(std::move(pc), make_crowd_model(crowd_model));
  }
  return NavEnv(env, std::move(crowd));
}

Scenario parse_scenario(const std::string& yaml_text, const std::string& source, const std::filesystem::path& base_dir,
                        const MapSearchPath& map_path) {
  const YamlReader r(source);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    r.fail("yaml", "invalid YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) r.fail("", "a scenario must be a mapping of keys to values");
  r.only_keys(
      root, "",
      {"name", "map", "robot", "humans", "human_speed", "human_robot_clearance", "human_keep_out_of_robot",
       "human_turn_back_when_stuck", "crowd", "max_steps", "end_on_crash", "planning_inflation", "scan_noise_max"});
  Scenario s;
  s.source = source;
  s.name = root["name"] ? r.text(root["name"], "name") : std::filesystem::path(source).stem().string();
  s.env.goal_tolerance = 0.5;
  if (root["planning_inflation"]) {
    s.env.cost_map.inflation_radius = r.number(root["planning_inflation"], "planning_inflation");
    if (s.env.cost_map.inflation_radius < 0.0) r.fail("planning_inflation", "must be >= 0");
  }
  if (!root["map"]) r.fail("map", "missing");
  parse_map(root["map"], r, base_dir, map_path, s);
  if (root["robot"]) parse_robot(root["robot"], r, s);
  if (root["humans"]) parse_humans(root["humans"], r, s);
  if (root["human_speed"]) {
    const auto [lo, hi] = r.range(root["human_speed"], "human_speed");
    if (lo < 0.0 || hi > 5.0) r.fail("human_speed", "must lie in [0, 5] m/s");
    s.humans.min_speed = lo;
    s.humans.max_speed = hi;
  }
  if (root["human_robot_clearance"]) {
    s.humans.robot_clearance = r.number(root["human_robot_clearance"], "human_robot_clearance");
    if (s.humans.robot_clearance < 0.0 || s.humans.robot_clearance > 5.0) {
      r.fail("human_robot_clearance", "must lie in [0, 5] m");
    }
  }
  if (root["human_keep_out_of_robot"]) {
    s.humans.keep_out_of_robot = r.boolean(root["human_keep_out_of_robot"], "human_keep_out_of_robot");
  }
  if (root["human_turn_back_when_stuck"]) {
    s.humans.turn_back_when_stuck = r.boolean(root["human_turn_back_when_stuck"], "human_turn_back_when_stuck");
  }
  if (root["crowd"]) {
    const YAML::Node crowd = root["crowd"];
    if (!crowd.IsMap()) r.fail("crowd", "expected a mapping, e.g. {model: social-force}");
    r.only_keys(crowd, "crowd", {"model"});
    if (!crowd["model"]) r.fail("crowd.model", "missing");
    s.crowd_model = r.text(crowd["model"], "crowd.model");
    if (!is_crowd_model(s.crowd_model)) {
      r.fail("crowd.model", "unknown crowd model '" + s.crowd_model + "' (" + crowd_model_choices() + ")");
    }
  }
  if (root["max_steps"]) {
    s.env.max_steps = r.integer(root["max_steps"], "max_steps");
    if (s.env.max_steps < 1 || s.env.max_steps > kMaxSteps) r.fail("max_steps", "must be in 1-1000000");
  }
  if (root["end_on_crash"]) s.env.end_on_crash = r.boolean(root["end_on_crash"], "end_on_crash");
  if (root["scan_noise_max"]) {
    s.env.noise_std_max = r.number(root["scan_noise_max"], "scan_noise_max");
    if (s.env.noise_std_max < 0.0 || s.env.noise_std_max > 1.0) r.fail("scan_noise_max", "must lie in [0, 1] m");
  }
  validate_fixed_world(r, s);
  return s;
}

Scenario load_scenario(const std::filesystem::path& file, const MapSearchPath& map_path) {
  return parse_scenario(read_file(file), file.string(), file.parent_path(), map_path);
}

Scenario training_scenario() {
  Scenario s;
  s.name = "training";
  s.source = "built-in";
  s.has_humans = true;
  return s;
}

std::filesystem::path worlds_dir() { return data_dir("HRLNAV_WORLDS", "worlds", HRLNAV_WORLDS_DIR); }

std::vector<std::string> builtin_worlds() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(worlds_dir(), ec)) {
    if (std::filesystem::is_regular_file(entry.path() / "scenario.yaml", ec))
      names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

Scenario resolve_scenario(const std::string& name_or_file, const MapSearchPath& map_path) {
  if (name_or_file == "training") return training_scenario();
  const std::filesystem::path builtin = worlds_dir() / name_or_file / "scenario.yaml";
  if (name_or_file.find('/') == std::string::npos && name_or_file.find(".yaml") == std::string::npos) {
    if (!std::filesystem::exists(builtin)) {
      std::string known;
      for (const auto& n : builtin_worlds()) known += n + ", ";
      throw InputError(name_or_file, "scenario",
                       "no built-in world of that name in " + worlds_dir().string() + " (" + known + "training)");
    }
    return load_scenario(builtin, map_path);
  }
  return load_scenario(name_or_file, map_path);
}

}  // namespace hrlnav
