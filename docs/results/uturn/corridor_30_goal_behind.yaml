# U-turn check: a 3.0 m wide corridor, no pedestrians, the goal 6 m straight behind the robot
# (docs/experiments/2026-12-17-doors-and-narrow-worlds.md). Deterministic: one episode is the whole result.
name: corridor_30_goal_behind
map:
  file: corridor_30.yaml
robot:
  start: [20.0, 1.7, 0.0]
  goal: [14.0, 1.7]
  goal_tolerance: 1.0
humans: []
max_steps: 300
