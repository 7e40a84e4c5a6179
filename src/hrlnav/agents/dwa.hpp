#pragma once
// The dynamic window approach (Fox, Burgard, Thrun 1997) on the LiDAR scan, the
// paper's classical baseline: sample velocities reachable within one control period,
// roll each out with the robot's own kinematics, drop those whose collision
// footprint would touch a scan point, and score the rest by progress to the goal,
// heading, clearance and speed. No global planner, as in the paper.
#include <string>
#include <vector>

#include "hrlnav/agents/agent.hpp"
#include "hrlnav/agents/footprint_rollout.hpp"

namespace hrlnav {

struct DwaConfig {
  // Defaults tuned on the built-in worlds (docs/experiments/2026-12-12-dwas-parameters.md); the ROS
  // dwa_local_planner's were the starting point (sim time 1.7 s, 20 angular samples).
  double sim_time = 2.5;  ///< s of look-ahead per trajectory
  double sim_step = 0.2;  ///< s between checked poses
  int v_samples = 6;
  int w_samples = 21;          ///< odd, so that w = 0 is sampled
  double acc_v = 1.0;          ///< m/s^2: the window is v ± acc_v * dt
  double acc_w = 2.0;          ///< rad/s^2
  double goal_bias = 2.0;      ///< per metre of remaining distance at the trajectory's end
  double heading_bias = 1.0;   ///< per radian of goal bearing at the end
  double obstacle_bias = 0.5;  ///< times 1 / clearance (m) along the trajectory
  double speed_bias = 1.0;     ///< per m/s of forward speed
  double safety_margin = 0.1;  ///< m added around the collision footprint
  /// Per metre that scan points at the trajectory's end intrude into the circle the
  /// collision footprint sweeps when turning in place: ending where the robot can no
  /// longer turn is how DWA traps itself (it cannot reverse).
  double turn_room_bias = 20.0;
  double scan_range = 4.0;  ///< m: scan points farther than this are ignored
  /// Recovery (ROS pairs its local planner with recovery behaviours; with no global
  /// planner DWA needs one to leave local minima in front of obstacles): if the goal
  /// distance improved by less than stuck_progress over stuck_time, drive sideways
  /// to the freer side, keeping that direction, for escape_distance.
  double stuck_time = 4.0;       ///< s
  double stuck_progress = 0.25;  ///< m
  double escape_distance = 3.0;  ///< m
  double escape_time = 12.0;     ///< s, at most
};

/// Parses "key=value,key=value" overrides of DwaConfig; throws std::invalid_argument.
DwaConfig parse_dwa_config(const std::string& overrides);

class DwaAgent : public Agent {
 public:
  DwaAgent(const DwaConfig& config, const AgentContext& context, std::string spec = "dwa");
  std::string spec() const override { return spec_; }
  void reset(std::uint64_t seed) override;
  Twist act(const Observation& observation) override;
  std::unique_ptr<Agent> clone() const override { return std::make_unique<DwaAgent>(*this); }

  /// The window of the last act(): [v_lo, v_hi] x [w_lo, w_hi].
  struct Window {
    double v_lo, v_hi, w_lo, w_hi;
  };
  const Window& last_window() const noexcept { return window_; }
  const DwaConfig& config() const noexcept { return config_; }
  bool escaping() const noexcept { return escaping_; }

 private:
  /// Smallest distance from the (margin-grown) collision footprint to the points
  /// along the rollout of (v, w); negative when a point gets inside.
  double rollout_clearance(double v, double w, Pose2& end) const;
  /// How far scan points reach into the turning circle at `pose` (0 if none).
  double turn_room_deficit(const Pose2& pose) const;

  void update_recovery(const Observation& obs);

  DwaConfig config_;
  AgentContext context_;
  std::string spec_;
  FootprintRollout rollout_;  ///< the scan points near the robot, and the collision check
  Window window_{};
  // Recovery state, in an odometry frame integrated from the applied velocities.
  Pose2 odom_;
  std::vector<double> recent_goal_distance_;
  bool escaping_ = false;
  double escape_heading_ = 0.0;  ///< odometry-frame direction to drive while escaping
  Vec2 escape_start_;
  int escape_steps_ = 0;
};

}  // namespace hrlnav
