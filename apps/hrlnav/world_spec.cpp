#include "world_spec.hpp"

#include <memory>

#include "hrlnav/map/rooms_world.hpp"

namespace hrlnav::cli {

NavEnvConfig config_for_world(const std::string& world, const MapLoadOptions& map_options) {
  NavEnvConfig config;
  if (world == "indoor") {
    config.world = WorldKind::kIndoor;
  } else if (world == "outdoor") {
    config.world = WorldKind::kOutdoor;
  } else if (world == "rooms") {
    config.world = WorldKind::kRooms;
    config.cost_map.inflation_radius = kRoomsPlanningInflation;
  } else if (world == "mixed") {
    config.world = WorldKind::kMixed;
  } else {
    config.world = WorldKind::kFixedMap;
    config.fixed_map = std::make_shared<const OccupancyGrid>(load_ros_map(world, map_options));
  }
  return config;
}

}  // namespace hrlnav::cli
