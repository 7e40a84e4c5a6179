#include "hrlnav/crowd/pedestrians.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "hrlnav/geometry/shapes.hpp"
#include "hrlnav/map/grid_planner.hpp"

namespace hrlnav {

Pedestrians::Pedestrians(PedestrianConfig config, std::unique_ptr<CrowdModel> model)
    : config_(std::move(config)), model_(std::move(model)) {
  if (!model_) throw std::invalid_argument("Pedestrians: null crowd model");
  if (config_.min_count < 0 || config_.max_count < config_.min_count) {
    throw std::invalid_argument("PedestrianConfig: need 0 <= min_count <= max_count");
  }
  if (config_.min_speed < 0.0 || config_.max_speed < config_.min_speed) {
    throw std::invalid_argument("PedestrianConfig: need 0 <= min_speed <= max_speed");
  }
  if (!(config_.toward_robot_share >= 0.0 && config_.toward_robot_share <= 1.0)) {
    throw std::invalid_argument("PedestrianConfig: need 0 <= toward_robot_share <= 1");
  }
}

Pedestrians::Pedestrians(const Pedestrians& o)
    : Population(o),
      config_(o.config_),
      model_(o.model_->clone()),
      people_(o.people_),
      circles_(o.circles_),
      boxes_(o.boxes_),
      last_robot_(o.last_robot_) {}  // no planner: each copy makes its own for its world

double Pedestrians::radius() const noexcept {
  const Rect& f = config_.footprint;
  return 0.5 * std::hypot(f.x_max - f.x_min, f.y_max - f.y_min);
}

bool Pedestrians::plan_route(Person& p, const World& world, Vec2 goal) {
  // One planner per world: its scratch buffers are as large as the cost map.
  if (!planner_ || !planner_->serves(world.cost_map)) planner_.emplace(world.cost_map, Connectivity::kEight);
  GridPlanner& planner = *planner_;
  const auto path = planner.plan(p.position, goal);
  if (!path) return false;
  std::vector<Vec2> pts = planner.to_world(*path);
  pts.front() = p.position;
  pts.back() = goal;
  p.waypoints = extract_waypoints(pts, config_.waypoint_spacing);
  p.next_waypoint = 0;
  p.route_goal = goal;
  p.stuck_timer = 0.0;
  p.stuck_anchor = p.position;
  return true;
}

bool Pedestrians::random_route(Person& p, const World& world, Rng& rng) {
  for (int attempt = 0; attempt < 30; ++attempt) {
    const Vec2 goal = world.cost_map.random_free_point(rng);
    if (distance(goal, p.position) < config_.min_goal_distance) continue;
    if (plan_route(p, world, goal)) return true;
  }
  return false;
}

bool Pedestrians::position_is_clear(const World& world, Vec2 pos, std::size_t self) const {
  const double r = radius();
  for (std::size_t j = 0; j < people_.size(); ++j) {
    if (j != self && distance(people_[j].position, pos) < 2.0 * r) return false;
  }
  // No obstacle cell within the disc.
  const OccupancyGrid& map = *world.map;
  const GridGeometry& g = map.geometry();
  const CellIndex lo = g.world_to_cell(pos - Vec2{r, r});
  const CellIndex hi = g.world_to_cell(pos + Vec2{r, r});
  for (int y = lo.y; y <= hi.y; ++y) {
    for (int x = lo.x; x <= hi.x; ++x) {
      const CellIndex c{x, y};
      if (!g.contains(c) || !map.is_obstacle(c)) continue;
      // Distance from the disc centre to the cell square.
      const Vec2 corner = g.cell_center(c);
      const double dx = std::max(std::abs(pos.x - corner.x) - 0.5 * g.resolution, 0.0);
      const double dy = std::max(std::abs(pos.y - corner.y) - 0.5 * g.resolution, 0.0);
      if (dx * dx + dy * dy < r * r) return false;
    }
  }
  return true;
}

bool Pedestrians::keeps_out_of_robot(const Pose2& robot, Vec2 from, Vec2 to) const {
  if (!config_.keep_out_of_robot) return true;
  const double r = radius() + config_.robot_keep_out_margin;
  const double after = squared_distance_to_rect(robot.inverse_transform(to), config_.robot_keep_out);
  if (after >= r * r) return true;
  return after > squared_distance_to_rect(robot.inverse_transform(from), config_.robot_keep_out);
}

Vec2 Pedestrians::slide_past_robot(const Pose2& robot, Vec2 at, Vec2 velocity) const {
  const Vec2 local = robot.inverse_transform(at);
  const Rect& k = config_.robot_keep_out;
  const Vec2 nearest = robot.transform({std::clamp(local.x, k.x_min, k.x_max), std::clamp(local.y, k.y_min, k.y_max)});
  const Vec2 away = at - nearest;
  const double n = away.norm();
  if (n < 1e-9) return {};
  const Vec2 normal = away * (1.0 / n);
  const double closing = velocity.dot(normal);
  return closing < 0.0 ? velocity - normal * closing : velocity;
}

void Pedestrians::reset(const World& world, const Pose2& robot_start, Rng& rng) {
  people_.clear();
  model_->reset();
  last_robot_ = robot_start;
  const auto make_person = [&](Vec2 at, std::optional<double> speed) {
    Person p;
    p.position = at;
    p.speed = speed.value_or(rng.uniform(config_.min_speed, config_.max_speed));
    p.legs = rng.bernoulli(config_.legs_fraction);
    p.gait_phase = rng.uniform(0.0, 2.0 * std::numbers::pi);
    p.heading = rng.uniform(-std::numbers::pi, std::numbers::pi);
    return p;
  };
  if (!config_.scripted.empty()) {
    for (const ScriptedPedestrian& s : config_.scripted) {
      Person p = make_person(s.start, s.speed);
      p.scripted = true;
      p.home = s.start;
      if (!plan_route(p, world, s.goal)) {
        // The caller validated the scenario; a blocked route means a standing person.
        p.waypoints = {s.start};
        p.route_goal = s.start;
      }
      people_.push_back(std::move(p));
    }
  } else if (!world.cost_map.free_cells().empty()) {
    const auto count = rng.uniform_int(config_.min_count, config_.max_count);
    for (std::int64_t i = 0; i < count; ++i) {
      // Drawn only when asked for, so that crowds without it keep their random streams.
      const bool toward_robot = config_.toward_robot_share > 0.0 && rng.bernoulli(config_.toward_robot_share);
      const double min_robot_distance = toward_robot
                                            ? std::max(config_.spawn_min_robot_distance, config_.min_goal_distance)
                                            : config_.spawn_min_robot_distance;
      for (int attempt = 0; attempt < config_.max_spawn_attempts; ++attempt) {
        const Vec2 at = world.cost_map.random_free_point(rng);
        if (distance(at, robot_start.position()) < min_robot_distance) continue;
        if (!position_is_clear(world, at, people_.size())) continue;
        Person p = make_person(at, std::nullopt);
        if (toward_robot ? !plan_route(p, world, robot_start.position()) : !random_route(p, world, rng)) continue;
        people_.push_back(std::move(p));
        break;
      }
    }
  }
  for (Person& p : people_) {
    if (p.next_waypoint < p.waypoints.size()) {
      const Vec2 d = p.waypoints[p.next_waypoint] - p.position;
      if (d.norm() > 1e-9) p.heading = std::atan2(d.y, d.x);
    }
  }
  update_shapes();
}

void Pedestrians::step(const World& world, const Pose2& robot, double dt, Rng& rng) {
  // Preferred velocities along the routes.
  std::vector<CrowdAgent> agents(people_.size());
  const double r = radius();
  for (std::size_t i = 0; i < people_.size(); ++i) {
    Person& p = people_[i];
    while (p.next_waypoint < p.waypoints.size() &&
           distance(p.position, p.waypoints[p.next_waypoint]) < config_.waypoint_reached) {
      ++p.next_waypoint;
    }
    if (p.next_waypoint >= p.waypoints.size()) {  // arrived: a new route
      bool planned = false;
      if (p.scripted) {
        const Vec2 target = p.home;  // walk back to where this leg of the route began
        p.home = p.route_goal;
        planned = plan_route(p, world, target);
      } else {
        planned = random_route(p, world, rng);
      }
      if (!planned) p.waypoints.clear();
    }
    Vec2 preferred;
    if (p.next_waypoint < p.waypoints.size()) {
      const Vec2 d = p.waypoints[p.next_waypoint] - p.position;
      const double n = d.norm();
      if (n > 1e-9) preferred = d * (std::min(p.speed, n / dt) / n);
    }
    if (config_.preferred_jitter > 0.0 && p.speed > 0.0) {
      const double a = rng.uniform(-std::numbers::pi, std::numbers::pi);
      preferred = preferred + Vec2{std::cos(a), std::sin(a)} * rng.uniform(0.0, config_.preferred_jitter);
    }
    agents[i] = {p.position, p.velocity, preferred, r, p.speed, p.heading, std::nullopt};
    if (p.next_waypoint < p.waypoints.size()) agents[i].waypoint = p.waypoints[p.next_waypoint];
  }
  CrowdContext context;
  context.map = &world.cost_map;
  context.dt = dt;
  context.caster = &world.caster;
  for (const Person& p : people_)
    context.bodies.push_back({{p.position.x, p.position.y, p.heading}, config_.footprint});
  context.robot = OrientedBox{robot, config_.robot_body};
  const Circle disc = bounding_circle(OrientedBox{robot, config_.robot_body});  // what pedestrians avoid
  const Vec2 robot_velocity = last_robot_ ? (robot.position() - last_robot_->position()) * (1.0 / dt) : Vec2{};
  context.others.push_back({disc.center, robot_velocity, disc.radius + config_.robot_clearance, 1.0});
  last_robot_ = robot;

  const std::vector<Vec2> v = model_->velocities(agents, context);
  for (std::size_t i = 0; i < people_.size(); ++i) {
    Person& p = people_[i];
    // Hard rule on top of the model: never into a wall, another person or the robot.
    // Blocked by the robot alone, a person slides along it (the part of the velocity
    // that does not close in) instead of standing in front of it.
    const auto allowed = [&](Vec2 vel) {
      const Vec2 next = p.position + vel * dt;
      return vel.norm() > 1e-9 && position_is_clear(world, next, i) && keeps_out_of_robot(robot, p.position, next);
    };
    Vec2 vel = v[i];
    if (!allowed(vel)) vel = slide_past_robot(robot, p.position, vel);
    if (allowed(vel)) {
      p.position = p.position + vel * dt;
      p.velocity = vel;
      const double speed = vel.norm();
      if (speed > 0.05) p.heading = std::atan2(vel.y, vel.x);
      p.gait_phase =
          std::fmod(p.gait_phase + 2.0 * std::numbers::pi * speed * dt / config_.stride, 2.0 * std::numbers::pi);
    } else {
      p.velocity = {};
    }
    // Stuck for too long (a dead end, a crowd jam): walk somewhere else.
    p.stuck_timer += dt;
    if (distance(p.position, p.stuck_anchor) > 0.5) {
      p.stuck_timer = 0.0;
      p.stuck_anchor = p.position;
    } else if (p.stuck_timer > config_.stuck_time && p.speed > 0.05) {
      if (p.scripted && config_.turn_back_when_stuck) {
        const Vec2 target = p.home;
        p.home = p.route_goal;
        plan_route(p, world, target);
      } else if (p.scripted) {
        plan_route(p, world, p.route_goal);
      } else {
        random_route(p, world, rng);
      }
      p.stuck_timer = 0.0;
      p.stuck_anchor = p.position;
    }
  }
  update_shapes();
}

std::vector<Circle> Pedestrians::bodies() const {
  std::vector<Circle> out;
  out.reserve(people_.size());
  for (const Person& p : people_) out.push_back({p.position, radius()});
  return out;
}

void Pedestrians::update_shapes() {
  circles_.clear();
  boxes_.clear();
  for (const Person& p : people_) {
    if (!p.legs) {
      boxes_.push_back({{p.position.x, p.position.y, p.heading}, config_.footprint});
      continue;
    }
    // Two legs side by side, swinging forward and back in opposite phase.
    const double swing = 0.25 * config_.stride * std::sin(p.gait_phase);
    const Pose2 frame{p.position.x, p.position.y, p.heading};
    circles_.push_back({frame.transform({swing, 0.5 * config_.leg_separation}), config_.leg_radius});
    circles_.push_back({frame.transform({-swing, -0.5 * config_.leg_separation}), config_.leg_radius});
  }
}

}  // namespace hrlnav
