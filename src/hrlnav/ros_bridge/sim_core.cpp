#include "hrlnav/ros_bridge/sim_core.hpp"

#include <cmath>
#include <stdexcept>

#include "hrlnav/baselines/learned_crowd.hpp"
#include "hrlnav/scenario/scenario.hpp"

namespace hrlnav::ros_bridge {

struct SimCore::Impl {
  SimSettings settings;
  Scenario scenario;
  std::unique_ptr<NavEnv> env;
  std::string status = "running";
  int crashes = 0;
  std::uint64_t episode = 0;
};

SimCore::SimCore(const SimSettings& settings) : impl_(std::make_unique<Impl>()) {
  impl_->settings = settings;
  register_learned_crowd();  // a scenario may steer its people with "learned:POLICY.pt"
  impl_->scenario = resolve_scenario(settings.scenario);
  impl_->scenario.env.end_on_crash = settings.end_on_crash;
  if (!(settings.reverse_max >= 0.0) || !std::isfinite(settings.reverse_max)) {
    throw std::invalid_argument("sim: reverse_max must be a non-negative number of m/s");
  }
  impl_->scenario.env.robot.reverse_max = settings.reverse_max;
  impl_->env = std::make_unique<NavEnv>(impl_->scenario.make_env());
  reset();
}

SimCore::~SimCore() = default;

void SimCore::reset() {
  impl_->env->reset(derive_seed(impl_->settings.seed, 0, impl_->episode++));
  impl_->status = "running";
  impl_->crashes = 0;
}

void SimCore::step(double v, double w) {
  if (impl_->env->episode_over()) return;  // the world stands still after the end
  if (!std::isfinite(v) || !std::isfinite(w)) v = w = 0.0;
  const StepResult r = impl_->env->step({v, w});
  impl_->crashes += r.info.crash ? 1 : 0;
  if (r.info.success)
    impl_->status = "success";
  else if (r.terminated)
    impl_->status = "collision";
  else if (r.truncated)
    impl_->status = "timeout";
}

double SimCore::dt() const { return impl_->env->config().robot.dt; }
double SimCore::time() const { return impl_->env->steps() * dt(); }
void SimCore::pose(double& x, double& y, double& yaw) const {
  const Pose2& p = impl_->env->pose();
  x = p.x;
  y = p.y;
  yaw = p.theta;
}
void SimCore::velocity(double& v, double& w) const {
  v = impl_->env->observation().velocity.v;
  w = impl_->env->observation().velocity.w;
}
void SimCore::goal(double& x, double& y) const {
  x = impl_->env->goal().x;
  y = impl_->env->goal().y;
}
std::string SimCore::status() const { return impl_->status; }
int SimCore::crashes() const { return impl_->crashes; }
const std::vector<float>& SimCore::scan() const { return impl_->env->observation().scan; }
float SimCore::scan_angle_min() const { return static_cast<float>(impl_->env->lidar().angle(0)); }
float SimCore::scan_angle_increment() const { return static_cast<float>(impl_->env->lidar().increment()); }
float SimCore::scan_range_max() const { return static_cast<float>(impl_->env->lidar().config().max_range); }

MapData SimCore::map() const {
  const OccupancyGrid& g = *impl_->env->world().map;
  return {g.width(), g.height(), g.resolution(), g.origin().x, g.origin().y, g.cells()};
}

std::vector<Disc> SimCore::pedestrians() const {
  std::vector<Disc> out;
  if (const Population* p = impl_->env->population()) {
    for (const Circle& c : p->bodies()) out.push_back({c.center.x, c.center.y, c.radius});
  }
  return out;
}

std::vector<std::pair<double, double>> SimCore::footprint(const std::string& which) const {
  const RobotConfig& rc = impl_->env->config().robot;
  const Rect& r = which == "collision" ? rc.collision : (which == "discomfort" ? rc.discomfort : rc.body);
  std::vector<std::pair<double, double>> out;
  for (const Vec2& c : r.corners()) out.emplace_back(c.x, c.y);
  return out;
}

}  // namespace hrlnav::ros_bridge
