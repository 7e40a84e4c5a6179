# U-turn check: an open 20 m square, no pedestrians, the goal 6 m straight behind the robot
# (docs/experiments/2026-12-17-doors-and-narrow-worlds.md). Deterministic: one episode is the whole result.
name: open_goal_behind
map:
  file: open.yaml
robot:
  start: [13.0, 10.0, 0.0]
  goal: [7.0, 10.0]
  goal_tolerance: 1.0
humans: []
max_steps: 300
