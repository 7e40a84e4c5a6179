# Ablation: the corridor-wide world with pedestrians that keep 0.4 m (not 0.2 m) from the disc
# round the robot's body, the least that keeps them out of its collision footprint
# (docs/experiments/2026-12-17-a-safety-shield.md). Everything else as worlds/corridor-wide/scenario.yaml.
# The corridor world with its map's resolution multiplied by 1.5, as the paper
# widened the passages of its corridor (keti4floor, x1.5) map (PAPER.md §8): every passage, door and
# distance 1.5x, the same people on the same routes; twice the steps for the longer way.
name: corridor-wide-polite
map:
  file: ../../../worlds/corridor/map.yaml
  resolution_scale: 1.5
robot:
  start: [3.75, 3.75, 0]
  goal: [3.75, 17.25]
  goal_tolerance: 1.0
humans:
  - {start: [9, 3.75], goal: [42, 3.75]}
  - {start: [37.5, 3], goal: [7.5, 4.8]}
  - {start: [48, 4.5], goal: [48, 17.25]}
  - {start: [42, 17.25], goal: [9, 16.5]}
human_speed: [0.2, 0.6]
planning_inflation: 0.5
max_steps: 3000
human_robot_clearance: 0.4
