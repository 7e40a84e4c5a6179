#include "hrlnav/deploy/deployment_profile.hpp"

#include <algorithm>

#include "hrlnav/hierarchy/hrl_agent.hpp"

#include <yaml-cpp/yaml.h>

#include <set>
#include <stdexcept>
#include <variant>

#include "hrlnav/core/error.hpp"
#include "hrlnav/core/file_reading.hpp"
#include "hrlnav/scenario/yaml_reader.hpp"

namespace hrlnav {

namespace {

// One table of (key, field) per layer serves reading, writing and --set, so that the
// schema cannot drift from the configs.
using Target = std::variant<double*, int*, bool*>;
struct Field {
  const char* key;
  Target target;
};

std::vector<Field> fields_of(RouteGuideConfig& c) {
  return {{"inflation_m", &c.inflation_m},     {"near_wall_weight", &c.near_wall_weight},
          {"lookahead_m", &c.lookahead_m},     {"replan_distance_m", &c.replan_distance_m},
          {"snap_radius_m", &c.snap_radius_m}, {"clearance_m", &c.clearance_m}};
}
std::vector<Field> fields_of(RotationShimConfig& c) {
  return {{"start_angle_rad", &c.start_angle_rad},
          {"stop_angle_rad", &c.stop_angle_rad},
          {"turn_when_blocked", &c.turn_when_blocked},
          {"turn_rate", &c.turn_rate},
          {"margin_m", &c.margin_m},
          {"horizon_s", &c.horizon_s},
          {"min_goal_distance_m", &c.min_goal_distance_m},
          {"scan_range_m", &c.scan_range_m}};
}
std::vector<Field> fields_of(SafetyShieldConfig& c) {
  return {{"horizon_s", &c.horizon_s}, {"margin_m", &c.margin_m},   {"scan_range_m", &c.scan_range_m},
          {"v_samples", &c.v_samples}, {"w_samples", &c.w_samples}, {"noise_margin_factor", &c.noise_margin_factor}};
}
std::vector<Field> fields_of(BackUpConfig& c) {
  return {{"stuck_time_s", &c.stuck_time_s},
          {"stuck_distance_m", &c.stuck_distance_m},
          {"stuck_turn_rad", &c.stuck_turn_rad},
          {"speed", &c.speed},
          {"distance_m", &c.distance_m},
          {"turn_rate", &c.turn_rate},
          {"margin_m", &c.margin_m},
          {"horizon_s", &c.horizon_s},
          {"scan_range_m", &c.scan_range_m},
          {"people_wait_s", &c.people_wait_s}};
}

const std::set<std::string> kLayers = {"route", "rotation_shim", "shield", "back_up"};

// The stack behind the best deployment results (docs/RESULTS.md), written in the
// schema so that it goes through the one parser.
constexpr const char* kFull = R"(route: {lookahead_m: 3}
rotation_shim: {}
shield: {margin_m: 0.1, noise_margin_factor: 3}
back_up: {people_wait_s: 4}
)";

template <class Config>
std::optional<Config> read_layer(const YamlReader& r, const YAML::Node& node, const std::string& key,
                                 const std::string& source) {
  if (node.IsScalar()) {
    if (!r.boolean(node, key)) return std::nullopt;
    return Config{};
  }
  Config config;
  std::vector<Field> fields = fields_of(config);
  std::set<std::string> allowed;
  for (const Field& f : fields) allowed.insert(f.key);
  if (node.IsNull()) return config;
  r.only_keys(node, key, allowed);
  for (const Field& f : fields) {
    const YAML::Node v = node[f.key];
    if (!v) continue;
    const std::string name = key + "." + f.key;
    std::visit(
        [&](auto* target) {
          using T = std::remove_pointer_t<decltype(target)>;
          if constexpr (std::is_same_v<T, double>)
            *target = r.number(v, name);
          else if constexpr (std::is_same_v<T, int>)
            *target = r.integer(v, name);
          else
            *target = r.boolean(v, name);
        },
        f.target);
  }
  try {
    validate(config);
  } catch (const std::invalid_argument& e) {
    // The layers say "<layer>: <field> <problem>"; name the field in the profile's terms.
    const std::string what = e.what();
    const auto colon = what.find(": ");
    const std::string rest = colon == std::string::npos ? what : what.substr(colon + 2);
    const auto space = rest.find(' ');
    const std::string field = rest.substr(0, space);
    if (space == std::string::npos || allowed.count(field) == 0) throw InputError(source, key, what);
    throw InputError(source, key + "." + field, rest.substr(space + 1));
  }
  return config;
}

template <class Config>
void write_layer(YAML::Emitter& out, const char* key, std::optional<Config> layer) {
  if (!layer) return;
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
  for (const Field& f : fields_of(*layer)) {
    out << YAML::Key << f.key << YAML::Value;
    std::visit([&](auto* target) { out << *target; }, f.target);
  }
  out << YAML::EndMap;
}

// "LAYER.KEY=VALUE", "LAYER=on|off" applied to a profile's YAML tree.
void apply_setting(YAML::Node& root, const std::string& setting, const std::string& source) {
  const auto eq = setting.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError(source, setting, "expected LAYER.KEY=VALUE or LAYER=on|off");
  }
  const std::string path = setting.substr(0, eq), value = setting.substr(eq + 1);
  const auto dot = path.find('.');
  const std::string layer = path.substr(0, dot);
  if (kLayers.count(layer) == 0) {
    throw InputError(source, layer, "unknown layer (expected one of: back_up, rotation_shim, route, shield)");
  }
  if (dot == std::string::npos) {
    if (value != "on" && value != "off") throw InputError(source, path, "expected on or off, got '" + value + "'");
    if (value == "off") {
      root.remove(layer);
    } else if (!root[layer] || root[layer].IsScalar()) {
      root[layer] = YAML::Node(YAML::NodeType::Map);
    }
    return;
  }
  const std::string key = path.substr(dot + 1);
  if (key.empty() || key.find('.') != std::string::npos) {
    throw InputError(source, path, "expected LAYER.KEY (one level)");
  }
  if (!root[layer] || !root[layer].IsMap()) root[layer] = YAML::Node(YAML::NodeType::Map);
  root[layer][key] = value;
}

}  // namespace

std::string to_yaml(const DeploymentProfile& profile) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  write_layer(out, "route", profile.route);
  write_layer(out, "rotation_shim", profile.layers.rotation_shim);
  write_layer(out, "shield", profile.layers.shield);
  write_layer(out, "back_up", profile.layers.back_up);
  out << YAML::EndMap;
  return out.c_str();
}

DeploymentProfile parse_deployment_profile(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(source, "yaml", e.what());
  }
  DeploymentProfile p;
  p.source = source;
  if (root.IsNull()) return p;  // an empty file: no layer
  const YamlReader r(source);
  r.only_keys(root, "", kLayers);
  if (root["route"]) p.route = read_layer<RouteGuideConfig>(r, root["route"], "route", source);
  if (root["rotation_shim"]) {
    p.layers.rotation_shim = read_layer<RotationShimConfig>(r, root["rotation_shim"], "rotation_shim", source);
  }
  if (root["shield"]) p.layers.shield = read_layer<SafetyShieldConfig>(r, root["shield"], "shield", source);
  if (root["back_up"]) p.layers.back_up = read_layer<BackUpConfig>(r, root["back_up"], "back_up", source);
  return p;
}

DeploymentProfile load_deployment_profile(const std::string& name, const std::vector<std::string>& settings) {
  std::string text;
  if (name == "none") {
    text = "{}";
  } else if (name == "full") {
    text = kFull;
  } else {
    text = read_file(name);
  }
  DeploymentProfile profile = parse_deployment_profile(text, name);
  if (settings.empty()) return profile;
  // Each setting goes into the profile's own YAML and through the same parser, so
  // that an error names the setting that caused it.
  std::string applied;
  for (const std::string& s : settings) {
    YAML::Node root = YAML::Load(to_yaml(profile));
    apply_setting(root, s, name + " with " + s);
    YAML::Emitter out;
    out.SetDoublePrecision(17);
    out << root;
    profile = parse_deployment_profile(out.c_str(), name + " with " + s);
    applied += (applied.empty() ? "" : ", ") + s;
  }
  profile.source = name + " with " + applied;
  return profile;
}

RobotConfig deployed_robot(RobotConfig robot, const DeploymentProfile& profile) {
  if (profile.layers.back_up) robot.reverse_max = std::max(robot.reverse_max, profile.layers.back_up->speed);
  return robot;
}

std::unique_ptr<Agent> make_deployed_agent(const std::string& spec, const AgentContext& context,
                                           const DeploymentProfile& profile) {
  return with_layers(make_navigation_agent(spec, context), profile.layers, context);
}

}  // namespace hrlnav
