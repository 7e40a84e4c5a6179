#pragma once
// What a picture of the simulator shows, independent of how it is drawn.
#include <optional>
#include <string>
#include <vector>

#include "hrlnav/geometry/shapes.hpp"
#include "hrlnav/map/occupancy_grid.hpp"
#include "hrlnav/sim/nav_env.hpp"

namespace hrlnav {

struct RobotView {
  Pose2 pose;
  Rect body;
  Rect collision;
  Rect discomfort;
};

/// A coloured line drawn over the map (e.g. one episode's trajectory in a report).
struct Overlay {
  std::vector<Vec2> points;
  double r = 0.0, g = 0.0, b = 0.0, a = 1.0;
  double width_px = 2.0;
};

/// A short tag pinned to a world point (e.g. "A" for a notable moment), drawn
/// last as a white disc with the text upright, whatever the scale.
struct Label {
  Vec2 at;
  std::string text;
};

struct Scene {
  const OccupancyGrid* map = nullptr;
  std::optional<RobotView> robot;
  std::optional<Vec2> goal;
  double goal_tolerance = 0.0;
  std::vector<Vec2> scan_hits;     ///< world points where LiDAR rays returned
  std::vector<Vec2> trail;         ///< path driven so far
  std::vector<Vec2> planned_path;  ///< e.g. the A* reference route
  std::vector<Circle> circles;     ///< dynamic obstacles
  std::vector<OrientedBox> boxes;
  std::vector<Overlay> overlays;  ///< drawn above the map, below everything else
  std::vector<Label> labels;      ///< drawn above everything
};

/// The current state of an environment (after reset()).
Scene scene_of(const NavEnv& env);

}  // namespace hrlnav
