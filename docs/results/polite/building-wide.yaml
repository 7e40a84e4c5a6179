# Ablation: the building-wide world with pedestrians that keep 0.4 m (not 0.2 m) from the disc
# round the robot's body, the least that keeps them out of its collision footprint
# (docs/experiments/2026-12-17-a-safety-shield.md). Everything else as worlds/building-wide/scenario.yaml.
# The building world with its map's resolution multiplied by 2, as the paper
# widened the passages of its building (asl_office_j, x2.0) map (PAPER.md §8): every passage, door and
# distance 2x, the same people on the same routes; twice the steps for the longer way.
# (One pedestrian of the original is left out: at this scale its goal has no walkable route.)
name: building-wide-polite
map:
  file: ../../../worlds/building/map.yaml
  resolution_scale: 2
robot:
  start: [9, 19, 1.5708]
  goal: [74, 50]
  goal_tolerance: 1.0
humans:
  - {start: [4, 28], goal: [76, 28]}
  - {start: [74, 29], goal: [6, 27]}
  - {start: [41, 4], goal: [41, 52]}
  - {start: [42, 50], goal: [41, 3.6]}
  - {start: [19, 18], goal: [19, 40]}
  - {start: [31.6, 48], goal: [68, 28]}
  - {start: [56, 28], goal: [32, 10]}
  - {start: [74, 18], goal: [74, 40]}
human_speed: [0.2, 0.6]
planning_inflation: 0.5
max_steps: 3000
human_robot_clearance: 0.4
