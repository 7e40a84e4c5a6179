# Ablation: the building world with pedestrians that keep 0.4 m (not 0.2 m) from the disc
# round the robot's body, the least that keeps them out of its collision footprint
# (docs/experiments/2026-12-17-a-safety-shield.md). Everything else as worlds/building/scenario.yaml.
# The building world: an office floor with a cross of corridors and twelve offices;
# the robot drives from a south-west office to a north-east one (paper: world (b)).
name: building-polite
map:
  file: ../../../worlds/building/map.yaml
robot:
  start: [4.5, 9.5, 1.5708]
  goal: [37.0, 25.0]
  goal_tolerance: 1.0
humans:
  - {start: [2.0, 14.0], goal: [38.0, 14.0]}
  - {start: [37.0, 14.5], goal: [3.0, 13.5]}
  - {start: [20.5, 2.0], goal: [20.5, 26.0]}
  - {start: [21.0, 25.0], goal: [20.5, 1.8]}
  - {start: [9.5, 9.0], goal: [9.5, 20.0]}
  - {start: [31.5, 9.0], goal: [25.0, 24.0]}
  - {start: [15.8, 24.0], goal: [34.0, 14.0]}
  - {start: [28.0, 14.0], goal: [16.0, 5.0]}
  - {start: [37.0, 9.0], goal: [37.0, 20.0]}
human_speed: [0.2, 0.6]
planning_inflation: 0.5
max_steps: 1500
human_robot_clearance: 0.4
