#include "hrlnav/render/scene.hpp"

#include <cmath>

namespace hrlnav {

Scene scene_of(const NavEnv& env) {
  Scene s;
  s.map = env.world().map.get();
  const RobotConfig& rc = env.config().robot;
  s.robot = RobotView{env.pose(), rc.body, rc.collision, rc.discomfort};
  s.goal = env.goal();
  s.goal_tolerance = env.config().goal_tolerance;
  s.trail = env.trail();
  s.planned_path = env.reference_path();
  const auto& scan = env.observation().scan;
  const Lidar& lidar = env.lidar();
  const auto max_range = static_cast<float>(lidar.config().max_range);
  for (int i = 0; i < lidar.rays(); ++i) {
    const float r = scan[static_cast<std::size_t>(i)];
    if (r >= max_range) continue;
    const double a = env.pose().theta + lidar.angle(i);
    s.scan_hits.push_back(env.pose().position() + Vec2{std::cos(a), std::sin(a)} * r);
  }
  if (const Population* pop = env.population()) {
    const DynamicObstacles dyn = pop->obstacles();
    s.circles.assign(dyn.circles.begin(), dyn.circles.end());
    s.boxes.assign(dyn.boxes.begin(), dyn.boxes.end());
  }
  return s;
}

}  // namespace hrlnav
