# Ablation: the corridor world with pedestrians that keep 0.4 m (not 0.2 m) from the disc
# round the robot's body, the least that keeps them out of its collision footprint
# (docs/experiments/2026-12-17-a-safety-shield.md). Everything else as worlds/corridor/scenario.yaml.
# The corridor world: two 3 m corridors joined only at the far end, so a long wall
# stands between start and goal and forces a ~60 m detour (paper: world (a)).
name: corridor-polite
map:
  file: ../../../worlds/corridor/map.yaml
robot:
  start: [2.5, 2.5, 0.0]
  goal: [2.5, 11.5]
  goal_tolerance: 1.0
humans:
  - {start: [6.0, 2.5], goal: [28.0, 2.5]}
  - {start: [25.0, 2.0], goal: [5.0, 3.2]}
  - {start: [32.0, 3.0], goal: [32.0, 11.5]}
  - {start: [28.0, 11.5], goal: [6.0, 11.0]}
human_speed: [0.2, 0.6]
planning_inflation: 0.5
max_steps: 1500
human_robot_clearance: 0.4
