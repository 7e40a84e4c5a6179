#include "hrlnav/crowd/crowd_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "hrlnav/crowd/social_force.hpp"

namespace hrlnav {

std::vector<Vec2> OrcaCrowd::velocities(const std::vector<CrowdAgent>& agents, const CrowdContext& context) {
  std::vector<Vec2> out(agents.size());
  const double nd_sq = config_.neighbour_distance * config_.neighbour_distance;
  OrcaParams params = config_.orca;
  params.dt = context.dt;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const CrowdAgent& a = agents[i];
    neighbours_.clear();
    for (std::size_t j = 0; j < agents.size(); ++j) {
      if (j == i) continue;
      const CrowdAgent& b = agents[j];
      if ((b.position - a.position).dot(b.position - a.position) > nd_sq) continue;
      neighbours_.push_back({b.position, b.velocity, b.radius, 0.5});
    }
    for (const OrcaNeighbour& o : context.others) {
      if ((o.position - a.position).dot(o.position - a.position) <= nd_sq) neighbours_.push_back(o);
    }
    walls_.clear();
    if (context.map != nullptr) {
      const GridGeometry& g = context.map->geometry();
      const CellIndex c = g.world_to_cell(a.position);
      const int reach = static_cast<int>(std::ceil((config_.wall_distance + a.radius) / g.resolution));
      const double cell_radius = g.resolution * std::numbers::sqrt2 * 0.5;
      const double limit = config_.wall_distance + a.radius + cell_radius;
      for (int y = c.y - reach; y <= c.y + reach; ++y) {
        for (int x = c.x - reach; x <= c.x + reach; ++x) {
          const CellIndex cell{x, y};
          if (!g.contains(cell) || !context.map->is_obstacle(cell)) continue;
          const Vec2 centre = g.cell_center(cell);
          if (distance(centre, a.position) > limit) continue;
          walls_.push_back({centre, cell_radius});
        }
      }
    }
    out[i] =
        orca_velocity(a.position, a.velocity, a.radius, a.preferred_velocity, a.max_speed, neighbours_, walls_, params);
  }
  return out;
}

namespace {

std::vector<std::pair<std::string, CrowdModelFactory>>& registered() {
  static std::vector<std::pair<std::string, CrowdModelFactory>> factories;
  return factories;
}

const CrowdModelFactory* factory_of(const std::string& name, std::string& argument) {
  for (auto it = registered().begin(); it != registered().end(); ++it) {
    const std::string prefix = it->first + ":";
    if (name.rfind(prefix, 0) == 0 && name.size() > prefix.size()) {
      argument = name.substr(prefix.size());
      return &it->second;
    }
  }
  return nullptr;
}

}  // namespace

std::string crowd_model_choices() {
  std::string list = "orca, social-force";
  for (const auto& [prefix, _] : registered()) list += ", " + prefix + ":...";
  return list;
}

void register_crowd_model(const std::string& prefix, CrowdModelFactory factory) {
  for (auto& [known, f] : registered()) {
    if (known == prefix) {
      f = std::move(factory);
      return;
    }
  }
  registered().emplace_back(prefix, std::move(factory));
}

bool is_crowd_model(const std::string& name) {
  std::string argument;
  return std::find(kCrowdModelNames.begin(), kCrowdModelNames.end(), name) != kCrowdModelNames.end() ||
         factory_of(name, argument) != nullptr;
}

std::unique_ptr<CrowdModel> make_crowd_model(const std::string& name) {
  if (name == "orca") return std::make_unique<OrcaCrowd>();
  if (name == "social-force") return std::make_unique<SocialForceCrowd>();
  std::string argument;
  if (const CrowdModelFactory* factory = factory_of(name, argument)) return (*factory)(argument);
  throw std::invalid_argument("unknown crowd model '" + name + "' (" + crowd_model_choices() + ")");
}

}  // namespace hrlnav
