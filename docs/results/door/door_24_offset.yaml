# Door check (docs/experiments/2026-12-17-doors-and-narrow-worlds.md): a 2.4 m door in a wall across a 20 m x 10 m room,
# the robot 3 m to one side of the door, the goal 3 m to the other, 5 m beyond it; no pedestrians. Deterministic: one episode is the whole result.
name: door_24_offset
map:
  file: door_24.yaml
robot:
  start: [5.0, 2.0, 0.0]
  goal: [15.0, 8.0]
  goal_tolerance: 1.0
humans: []
max_steps: 300
