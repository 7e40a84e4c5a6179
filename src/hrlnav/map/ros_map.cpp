#include "hrlnav/map/ros_map.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <string>

#include "hrlnav/core/error.hpp"
#include "hrlnav/core/file_reading.hpp"

namespace hrlnav {

namespace {

template <typename T>
T scalar(const YAML::Node& node, const char* field, const std::string& source) {
  if (!node.IsScalar()) throw InputError(source, field, "expected a scalar value");
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw InputError(source, field, "cannot read '" + node.Scalar() + "' as a number");
  }
}

double finite_number(const YAML::Node& node, const char* field, const std::string& source) {
  const auto v = scalar<double>(node, field, source);
  if (!std::isfinite(v)) throw InputError(source, field, "must be a finite number");
  return v;
}

}  // namespace

RosMapMetadata parse_ros_map_yaml(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(source, "yaml", "invalid YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) throw InputError(source, "", "the map YAML must be a mapping of keys to values");
  // yaml-cpp keeps both entries of a repeated key and finds the first: refuse it.
  std::set<std::string> seen;
  for (const auto& kv : root) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("(non-scalar key)");
    if (!seen.insert(key).second) throw InputError(source, key, "duplicate key");
  }

  RosMapMetadata meta;
  const YAML::Node image = root["image"];
  if (!image) throw InputError(source, "image", "missing (the image file of the map)");
  meta.image = scalar<std::string>(image, "image", source);
  if (meta.image.empty()) throw InputError(source, "image", "is empty");

  const YAML::Node res = root["resolution"];
  if (!res) throw InputError(source, "resolution", "missing");
  meta.resolution = finite_number(res, "resolution", source);
  if (meta.resolution <= 0.0) throw InputError(source, "resolution", "must be positive, got " + res.Scalar());
  if (meta.resolution < kMinResolution || meta.resolution > kMaxResolution) {
    throw InputError(source, "resolution", "is " + res.Scalar() + " m/cell, outside the plausible 0.001-10 m/cell");
  }

  const YAML::Node origin = root["origin"];
  if (!origin) throw InputError(source, "origin", "missing ([x, y, yaw])");
  if (!origin.IsSequence() || origin.size() < 2 || origin.size() > 3) {
    throw InputError(source, "origin", "expected a list [x, y, yaw]");
  }
  meta.origin = {finite_number(origin[0], "origin", source), finite_number(origin[1], "origin", source)};
  if (origin.size() == 3) meta.origin_yaw = finite_number(origin[2], "origin", source);
  if (std::abs(meta.origin_yaw) > 1e-9) {
    throw InputError(source, "origin", "a rotated map origin (yaw != 0) is not supported");
  }

  if (const YAML::Node negate = root["negate"]) {
    const std::string text = scalar<std::string>(negate, "negate", source);
    if (text == "0" || text == "false")
      meta.negate = false;
    else if (text == "1" || text == "true")
      meta.negate = true;
    else
      throw InputError(source, "negate", "must be 0 or 1, got '" + text + "'");
  }
  if (const YAML::Node occ = root["occupied_thresh"])
    meta.occupied_thresh = finite_number(occ, "occupied_thresh", source);
  if (const YAML::Node fr = root["free_thresh"]) meta.free_thresh = finite_number(fr, "free_thresh", source);
  if (meta.occupied_thresh < 0.0 || meta.occupied_thresh > 1.0) {
    throw InputError(source, "occupied_thresh", "must be in [0, 1]");
  }
  if (meta.free_thresh < 0.0 || meta.free_thresh > 1.0) throw InputError(source, "free_thresh", "must be in [0, 1]");
  if (meta.free_thresh > meta.occupied_thresh) {
    throw InputError(source, "free_thresh", "must not exceed occupied_thresh");
  }
  if (const YAML::Node mode = root["mode"]) {
    const std::string m = scalar<std::string>(mode, "mode", source);
    if (m == "trinary")
      meta.mode = RosMapMetadata::Mode::kTrinary;
    else if (m == "scale")
      meta.mode = RosMapMetadata::Mode::kScale;
    else if (m == "raw")
      meta.mode = RosMapMetadata::Mode::kRaw;
    else
      throw InputError(source, "mode", "unknown mode '" + m + "' (expected trinary, scale or raw)");
  }
  return meta;
}

OccupancyGrid occupancy_from_image(const GrayImage& image, const RosMapMetadata& meta, const MapLoadOptions& options,
                                   const std::string& source) {
  if (!(options.resolution_scale >= kMinResolutionScale && options.resolution_scale <= kMaxResolutionScale)) {
    throw InputError(source, "resolution_scale", "must be a number in 0.01-100");
  }
  GridGeometry g;
  g.width = image.width;
  g.height = image.height;
  g.resolution = meta.resolution * options.resolution_scale;
  g.origin = options.origin.value_or(meta.origin);
  OccupancyGrid grid(g, OccupancyGrid::kUnknown);

  for (int row = 0; row < image.height; ++row) {
    const int y = image.height - 1 - row;  // image top row is the grid's last row
    for (int x = 0; x < image.width; ++x) {
      const std::size_t i =
          static_cast<std::size_t>(row) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x);
      double color = image.value[i];  // float -> double: exact
      if (meta.negate) color = 255.0 - color;
      const bool opaque = image.opaque.empty() || image.opaque[i];
      std::int8_t v = OccupancyGrid::kUnknown;
      if (meta.mode == RosMapMetadata::Mode::kRaw) {
        const double raw = std::round(color);
        v = raw <= 100.0 ? static_cast<std::int8_t>(raw) : OccupancyGrid::kUnknown;
      } else {
        const double occ = (255.0 - color) / 255.0;
        if (occ > meta.occupied_thresh)
          v = OccupancyGrid::kOccupied;
        else if (occ < meta.free_thresh)
          v = OccupancyGrid::kFree;
        else if (meta.mode == RosMapMetadata::Mode::kTrinary || !opaque)
          v = OccupancyGrid::kUnknown;
        else {
          const double ratio = (occ - meta.free_thresh) / (meta.occupied_thresh - meta.free_thresh);
          v = static_cast<std::int8_t>(1.0 + 98.0 * ratio);
        }
      }
      if (v == OccupancyGrid::kUnknown && options.unknown_is_occupied) v = OccupancyGrid::kOccupied;
      grid.set({x, y}, v);
    }
  }
  return grid;
}

OccupancyGrid load_ros_map(const std::filesystem::path& yaml_path, const MapLoadOptions& options) {
  const std::string source = yaml_path.string();
  const RosMapMetadata meta = parse_ros_map_yaml(read_file(yaml_path), source);
  std::filesystem::path image_path = meta.image;
  if (image_path.is_relative()) image_path = yaml_path.parent_path() / image_path;
  if (!std::filesystem::exists(image_path)) {
    throw InputError(source, "image", "image file '" + image_path.string() + "' does not exist");
  }
  return occupancy_from_image(load_gray_image(image_path), meta, options, source);
}

}  // namespace hrlnav
