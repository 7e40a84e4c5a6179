#pragma once
// Turning a --world argument (indoor | outdoor | mixed | FILE.yaml) into an
// environment configuration.
#include <string>

#include "hrlnav/map/ros_map.hpp"
#include "hrlnav/sim/nav_env.hpp"

namespace hrlnav::cli {

NavEnvConfig config_for_world(const std::string& world, const MapLoadOptions& map_options = {});

}  // namespace hrlnav::cli
