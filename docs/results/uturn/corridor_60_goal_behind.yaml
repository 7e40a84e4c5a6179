# U-turn check: a 6.0 m wide corridor, no pedestrians, the goal 6 m straight behind the robot
# (docs/experiments/2026-12-17-doors-and-narrow-worlds.md). Deterministic: one episode is the whole result.
name: corridor_60_goal_behind
map:
  file: corridor_60.yaml
robot:
  start: [20.0, 3.2, 0.0]
  goal: [14.0, 3.2]
  goal_tolerance: 1.0
humans: []
max_steps: 300
