#include "hrlnav/sim/nav_env.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "hrlnav/map/grid_planner.hpp"

namespace hrlnav {

void check_goal_distance_range(double min_distance, double max_distance) {
  if (!(min_distance >= 0.0) || !(max_distance > min_distance) || !std::isfinite(max_distance)) {
    throw std::invalid_argument("NavEnvConfig: need 0 <= min_goal_distance < max_goal_distance");
  }
}

OccupancyGrid generate_world(WorldKind kind, const NavEnvConfig& config, Rng& rng) {
  if (kind == WorldKind::kMixed) {
    // The rooms draw only where rooms are asked for: the paper's mix keeps its draws.
    if (config.rooms_probability > 0.0 && rng.bernoulli(config.rooms_probability)) {
      kind = WorldKind::kRooms;
    } else {
      kind = rng.bernoulli(config.indoor_probability) ? WorldKind::kIndoor : WorldKind::kOutdoor;
    }
  }
  OccupancyGrid grid = [&] {
    switch (kind) {
      case WorldKind::kIndoor: return generate_indoor_world(config.indoor, rng);
      case WorldKind::kOutdoor: return generate_outdoor_world(config.outdoor, rng);
      case WorldKind::kRooms: return generate_rooms_world(config.rooms, rng);
      default: throw std::invalid_argument("generate_world: not a random world kind");
    }
  }();
  add_slam_artifacts(grid, config.slam, rng);  // draws nothing unless asked for
  return grid;
}

namespace {

constexpr int kMaxWorldRegenerations = 20;

void validate(const NavEnvConfig& c) {
  if (c.world == WorldKind::kFixedMap && !c.fixed_map)
    throw std::invalid_argument("NavEnvConfig: kFixedMap needs fixed_map");
  if (!(c.goal_tolerance > 0.0)) throw std::invalid_argument("NavEnvConfig: goal_tolerance must be positive");
  if (c.max_steps < 1) throw std::invalid_argument("NavEnvConfig: max_steps must be >= 1");
  check_goal_distance_range(c.min_goal_distance, c.max_goal_distance);
  if (c.noise_std_max < 0.0) throw std::invalid_argument("NavEnvConfig: noise_std_max must be >= 0");
  if (c.indoor_probability < 0.0 || c.indoor_probability > 1.0) {
    throw std::invalid_argument("NavEnvConfig: indoor_probability must be in [0, 1]");
  }
  if (c.rooms_probability < 0.0 || c.rooms_probability > 1.0) {
    throw std::invalid_argument("NavEnvConfig: rooms_probability must be in [0, 1]");
  }
}

bool any_below(const std::vector<float>& scan, const std::vector<float>& thr) {
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (scan[i] < thr[i]) return true;
  }
  return false;
}

}  // namespace

NavEnv::NavEnv(NavEnvConfig config, std::unique_ptr<Population> population)
    : config_(std::move(config)), lidar_(config_.lidar), population_(std::move(population)) {
  validate(config_);
  collision_thr_ = lidar_.threshold_scan(config_.robot.collision);
  discomfort_thr_ = lidar_.threshold_scan(config_.robot.discomfort);
  if (config_.world == WorldKind::kFixedMap)
    world_ = std::make_shared<const World>(config_.fixed_map, config_.cost_map);
}

NavEnv::NavEnv(const NavEnv& o)
    : config_(o.config_),
      lidar_(o.lidar_),
      collision_thr_(o.collision_thr_),
      discomfort_thr_(o.discomfort_thr_),
      population_(o.population_ ? o.population_->clone() : nullptr),
      world_(o.world_),
      rng_(o.rng_),
      pose_(o.pose_),
      goal_(o.goal_),
      last_action_(o.last_action_),
      noise_std_(o.noise_std_),
      steps_(o.steps_),
      done_(o.done_),
      clipped_actions_(o.clipped_actions_),
      observation_(o.observation_),
      trail_(o.trail_),
      reference_path_(o.reference_path_) {}

NavEnv::~NavEnv() = default;

const World& NavEnv::world() const {
  if (!world_) throw std::logic_error("NavEnv: no world before the first reset()");
  return *world_;
}

void NavEnv::build_world() {
  if (config_.world == WorldKind::kFixedMap) return;
  auto grid = std::make_shared<const OccupancyGrid>(generate_world(config_.world, config_, rng_));
  world_ = std::make_shared<const World>(std::move(grid), config_.cost_map);
}

std::string NavEnv::StartGoalRejections::describe(const NavEnvConfig& c) const {
  return fmt::format(
      "{} free cells; of {} attempts, {} starts had an obstacle inside the discomfort zone, {} found no free goal "
      "{:.1f}-{:.1f} m away in 50 draws, {} had no path or one longer than {:.1f} x the straight line",
      free_cells, attempts, start_too_close, no_goal_in_range, c.min_goal_distance, c.max_goal_distance, no_short_path,
      c.max_path_ratio);
}

bool NavEnv::sample_start_goal(StartGoalRejections& why) {
  const CostMap& cost = world_->cost_map;
  why.free_cells = cost.free_cells().size();
  if (cost.free_cells().empty() && (!config_.start || !config_.goal)) return false;
  GridPlanner planner(cost, Connectivity::kFour);
  const auto random_point = [&] { return cost.random_free_point(rng_); };
  std::vector<float> scan(static_cast<std::size_t>(lidar_.rays()));
  for (int attempt = 0; attempt < config_.max_sampling_attempts; ++attempt) {
    ++why.attempts;
    Pose2 start;
    if (config_.start) {
      start = *config_.start;
    } else {
      const Vec2 p = random_point();
      start = {p.x, p.y, rng_.uniform(-std::numbers::pi, std::numbers::pi)};
    }
    if (!config_.start) {
      lidar_.scan(world_->caster, start, {}, scan);
      if (any_below(scan, discomfort_thr_)) {  // must not start in the discomfort zone
        ++why.start_too_close;
        continue;
      }
    }
    Vec2 goal;
    if (config_.goal) {
      goal = *config_.goal;
    } else {
      bool found = false;
      for (int k = 0; k < 50 && !found; ++k) {
        goal = random_point();
        const double d = distance(goal, start.position());
        found = d > config_.min_goal_distance && d < config_.max_goal_distance;
      }
      if (!found) {
        ++why.no_goal_in_range;
        continue;
      }
    }
    const auto path = planner.plan(start.position(), goal);
    const double straight = distance(goal, start.position());
    if (!config_.goal || !config_.start) {
      if (!path || path->length_m > config_.max_path_ratio * straight) {
        ++why.no_short_path;
        continue;
      }
    }
    pose_ = start;
    goal_ = goal;
    reference_path_.clear();
    if (path) {
      reference_path_ = planner.to_world(*path);
      reference_path_.front() = start.position();
      reference_path_.back() = goal;
    }
    return true;
  }
  return false;
}

void NavEnv::set_goal_distance_range(double min_distance, double max_distance) {
  check_goal_distance_range(min_distance, max_distance);
  config_.min_goal_distance = min_distance;
  config_.max_goal_distance = max_distance;
}

Observation NavEnv::reset(std::uint64_t seed) {
  rng_.reseed(seed);
  bool sampled = false;
  StartGoalRejections why;
  for (int attempt = 0; attempt < kMaxWorldRegenerations && !sampled; ++attempt) {
    build_world();
    noise_std_ = rng_.uniform(0.0, config_.noise_std_max);
    why = {};
    sampled = sample_start_goal(why);
    if (config_.world == WorldKind::kFixedMap) break;
  }
  if (!sampled) throw std::runtime_error("NavEnv::reset: no valid start/goal pair found: " + why.describe(config_));
  if (population_) population_->reset(*world_, pose_, rng_);
  steps_ = 0;
  done_ = false;
  last_action_ = {};
  trail_.assign(1, pose_.position());
  sense(observation_);
  return observation_;
}

void aim_at(Observation& observation, const Pose2& pose, Vec2 target) {
  const Vec2 rel = target - pose.position();
  observation.goal_distance = rel.norm();
  observation.goal_angle = wrap_angle(std::atan2(rel.y, rel.x) - pose.theta);
}

void NavEnv::fill_goal(Observation& obs) const {
  aim_at(obs, pose_, goal_);
  obs.velocity = last_action_;
}

void NavEnv::sense(Observation& obs) {
  obs.scan.resize(static_cast<std::size_t>(lidar_.rays()));
  const DynamicObstacles dyn = population_ ? population_->obstacles() : DynamicObstacles{};
  lidar_.scan(world_->caster, pose_, dyn, obs.scan);
  lidar_.add_noise(obs.scan, noise_std_, rng_);
  fill_goal(obs);
}

bool NavEnv::pedestrian_inside_footprint(const std::vector<float>& scan) const {
  if (!population_) return false;
  // Crashes are rare: two noiseless casts, with and without the people, tell them apart.
  std::vector<float> with_people(scan.size());
  std::vector<float> map_only(scan.size());
  lidar_.scan(world_->caster, pose_, population_->obstacles(), with_people);
  lidar_.scan(world_->caster, pose_, {}, map_only);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (scan[i] < collision_thr_[i] && with_people[i] < map_only[i]) return true;
  }
  return false;
}

StepResult NavEnv::step(const Twist& action) {
  if (done_) throw std::logic_error("NavEnv::step: the episode is over; call reset()");
  const ClippedTwist cmd = clip_twist(action, config_.robot);
  if (cmd.clipped) ++clipped_actions_;
  const Pose2 previous = pose_;
  const double previous_distance = distance(goal_, previous.position());

  last_action_ = cmd.twist;
  pose_ = integrate(pose_, cmd.twist, config_.robot);
  if (population_) population_->step(*world_, pose_, config_.robot.dt, rng_);
  ++steps_;

  StepResult r;
  sense(r.observation);
  const bool crash = any_below(r.observation.scan, collision_thr_);
  const bool crash_with_pedestrian = crash && pedestrian_inside_footprint(r.observation.scan);
  bool discomfort = false;
  double disc_penalty = 0.0;
  if (!crash) {
    double worst = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < r.observation.scan.size(); ++i) {
      const double thr = collision_thr_[i];
      const double span = discomfort_thr_[i] - thr;
      if (r.observation.scan[i] < discomfort_thr_[i] && span > 0.0) {
        worst = std::min(worst, (r.observation.scan[i] - thr) / span);
      }
    }
    discomfort = std::isfinite(worst);
    if (discomfort) disc_penalty = 1.0 - worst;
  }
  const bool put_back = crash && config_.restore_pose_on_crash;
  if (put_back) {
    pose_ = previous;
    sense(r.observation);
  }
  trail_.push_back(pose_.position());

  const double dist = distance(goal_, pose_.position());
  const bool success = dist < config_.goal_tolerance;
  r.terms.success = success ? 1.0 : 0.0;
  r.terms.crash = crash ? 1.0 : 0.0;
  r.terms.progress = previous_distance - dist;
  // Put back with the episode going on, the robot did not move: no forward bonus, or
  // driving into a wall for ever would pay as much as driving anywhere.
  r.terms.forward = put_back && !config_.end_on_crash ? 0.0 : cmd.twist.v;
  r.terms.rotation = cmd.twist.w * cmd.twist.w;
  r.terms.discomfort = disc_penalty;
  r.terminated = success || (crash && config_.end_on_crash);
  r.truncated = !r.terminated && steps_ >= config_.max_steps;
  r.info = {dist, success, crash, crash_with_pedestrian, discomfort, cmd.clipped, steps_};
  done_ = r.terminated || r.truncated;
  observation_ = r.observation;
  return r;
}

std::vector<BoxSpace> NavEnv::observation_space() const {
  const auto rays = lidar_.rays();
  const RobotConfig& rc = config_.robot;
  return {
      {"scan",
       {rays},
       std::vector<double>(static_cast<std::size_t>(rays), 0.0),
       std::vector<double>(static_cast<std::size_t>(rays), lidar_.config().max_range)},
      {"velocity", {2}, {rc.v_min, -rc.w_max}, {rc.v_max, rc.w_max}},
      {"goal_polar", {2}, {0.0, -std::numbers::pi}, {std::numeric_limits<double>::infinity(), std::numbers::pi}},
  };
}

BoxSpace NavEnv::action_space() const {
  const RobotConfig& rc = config_.robot;
  return {"velocity_command", {2}, {rc.v_min, -rc.w_max}, {rc.v_max, rc.w_max}};
}

}  // namespace hrlnav
