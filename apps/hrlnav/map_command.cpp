// hrlnav map info FILE.yaml [--json]
#include <fmt/core.h>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "hrlnav/map/ros_map.hpp"

namespace hrlnav::cli {

void add_map_command(CLI::App& app) {
  auto* map = app.add_subcommand("map", "Inspect occupancy-grid maps");
  map->require_subcommand(1);
  auto* info = map->add_subcommand("info", "Size, resolution, origin and cell counts of a ROS map_server map");
  struct Args {
    std::string file;
    bool json = false;
    std::string unknown_as = "occupied";
    double scale = 1.0;
  };
  auto args = std::make_shared<Args>();
  info->add_option("file", args->file, "map YAML file")->required();
  info->add_flag("--json", args->json, "print JSON");
  info->add_option("--unknown-as", args->unknown_as,
                   "read unknown cells as occupied (walls, as the scenarios do) or free")
      ->check(CLI::IsMember({"occupied", "free"}))
      ->capture_default_str();
  info->add_option("--resolution-scale", args->scale, "multiply the resolution")->check(CLI::PositiveNumber);
  info->callback([args] {
    MapLoadOptions options;
    options.unknown_is_occupied = args->unknown_as == "occupied";
    options.resolution_scale = args->scale;
    const OccupancyGrid grid = load_ros_map(args->file, options);
    const auto counts = grid.counts();
    const GridGeometry& g = grid.geometry();
    if (args->json) {
      nlohmann::json j = {
          {"file", args->file},
          {"width_cells", g.width},
          {"height_cells", g.height},
          {"width_m", g.width_m()},
          {"height_m", g.height_m()},
          {"resolution", g.resolution},
          {"origin", {g.origin.x, g.origin.y}},
          {"free", counts.free},
          {"occupied", counts.occupied},
          {"unknown", counts.unknown},
          {"intermediate", counts.intermediate},
      };
      fmt::print("{}\n", j.dump(2));
      return;
    }
    fmt::print("{}\n", args->file);
    fmt::print("  size        {} x {} cells, {:.2f} x {:.2f} m\n", g.width, g.height, g.width_m(), g.height_m());
    fmt::print("  resolution  {:.4f} m/cell\n", g.resolution);
    fmt::print("  origin      ({:.3f}, {:.3f}) m\n", g.origin.x, g.origin.y);
    fmt::print("  free        {}\n  occupied    {}\n  unknown     {}\n", counts.free, counts.occupied, counts.unknown);
    if (counts.intermediate > 0) fmt::print("  in between  {}\n", counts.intermediate);
  });
}

}  // namespace hrlnav::cli
