# Ablation: the mall world with pedestrians that keep 0.4 m (not 0.2 m) from the disc
# round the robot's body, the least that keeps them out of its collision footprint
# (docs/experiments/2026-12-17-a-safety-shield.md). Everything else as worlds/mall/scenario.yaml.
# The mall world: a 60 m hall with pillars, an atrium, kiosks and open shop fronts;
# the robot crosses it from east to west through shoppers (paper: world (c)).
name: mall-polite
map:
  file: ../../../worlds/mall/map.yaml
robot:
  start: [56.0, 20.0, 3.1416]
  goal: [4.0, 15.0]
  goal_tolerance: 1.0
humans:
  - {start: [5.0, 20.0], goal: [55.0, 22.0]}
  - {start: [50.0, 15.0], goal: [8.0, 26.0]}
  - {start: [20.0, 8.5], goal: [20.0, 31.0]}
  - {start: [40.0, 31.0], goal: [40.0, 9.0]}
  - {start: [30.0, 26.0], goal: [30.0, 14.0]}
  - {start: [11.5, 35.5], goal: [41.5, 4.0]}
  - {start: [52.0, 30.0], goal: [15.0, 10.0]}
  - {start: [25.0, 12.5], goal: [55.0, 28.0]}
human_speed: [0.2, 0.6]
planning_inflation: 0.5
max_steps: 1500
human_robot_clearance: 0.4
