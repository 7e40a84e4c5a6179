# U-turn check: a 4.5 m wide corridor, no pedestrians, the goal 6 m straight behind the robot
# (docs/experiments/2026-12-17-doors-and-narrow-worlds.md). Deterministic: one episode is the whole result.
name: corridor_45_goal_behind
map:
  file: corridor_45.yaml
robot:
  start: [20.0, 2.45, 0.0]
  goal: [14.0, 2.45]
  goal_tolerance: 1.0
humans: []
max_steps: 300
