# `training-doors` with goals up to 50 m away instead of 20 m (PAPER.md §3: 10-20 m):
# the evaluation worlds' goals lie farther (the mall's 52 m from its start), and a
# high level trained only on near goals does not set out for them. For phase 2
# (docs/training/high_cpu_doors_far.yaml, docs/TRAINING.md).
name: training-doors-far
map:
  generate: {type: mixed, rooms_probability: 0.4, indoor_probability: 0.7, corridor_radius: [2, 4], door_width: [1.6, 2.6]}
robot: {random: true, min_goal_distance: 10, max_goal_distance: 50}
humans: {count: [5, 15]}
planning_inflation: 0.5  # kRoomsPlanningInflation (src/hrlnav/map/rooms_world.hpp)
max_steps: 1500
