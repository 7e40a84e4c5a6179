#pragma once
// Loading ROS map_server maps (a YAML file naming a PGM or PNG image).
#include <filesystem>
#include <optional>
#include <string>

#include "hrlnav/map/gray_image.hpp"
#include "hrlnav/map/occupancy_grid.hpp"

namespace hrlnav {

/// Plausible map resolutions (m/cell) and resolution scales; files outside are refused.
inline constexpr double kMinResolution = 1e-3;
inline constexpr double kMaxResolution = 10.0;
inline constexpr double kMinResolutionScale = 0.01;
inline constexpr double kMaxResolutionScale = 100.0;

struct MapLoadOptions {
  /// Unknown cells become obstacles (the paper's reference does this: any pixel
  /// darker than free counts as wall).
  bool unknown_is_occupied = true;
  /// Multiplies the map's resolution (the paper widens passages with 1.2 .. 2.0).
  double resolution_scale = 1.0;
  /// Replaces the map's origin (the paper moved it to the image's lower-left corner, (0, 0)).
  std::optional<Vec2> origin;
};

/// The parsed YAML of a map_server map.
struct RosMapMetadata {
  std::string image;  ///< as written in the YAML (relative to the YAML's folder)
  double resolution = 0.0;
  Vec2 origin;
  double origin_yaw = 0.0;
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  enum class Mode { kTrinary, kScale, kRaw } mode = Mode::kTrinary;
};

/// Parses map YAML text; `source` names it in errors.
RosMapMetadata parse_ros_map_yaml(const std::string& yaml_text, const std::string& source);

/// Converts an image to occupancy values exactly as map_server does (image row 0 is
/// the top; grid row 0 the bottom), then applies `options`.
OccupancyGrid occupancy_from_image(const GrayImage& image, const RosMapMetadata& meta, const MapLoadOptions& options,
                                   const std::string& source);

/// Loads a map_server YAML file and its image.
OccupancyGrid load_ros_map(const std::filesystem::path& yaml_path, const MapLoadOptions& options = {});

}  // namespace hrlnav
