# Door check (docs/experiments/2026-12-17-doors-and-narrow-worlds.md): a 3.0 m door in a wall across a 20 m x 10 m room,
# the door straight ahead of the robot, the goal 5 m beyond it; no pedestrians. Deterministic: one episode is the whole result.
name: door_30_straight
map:
  file: door_30.yaml
robot:
  start: [5.0, 5.0, 0.0]
  goal: [15.0, 5.0]
  goal_tolerance: 1.0
humans: []
max_steps: 300
