# The paper's corridor (world (a)): the KETI 4th-floor SLAM map, passages widened
# 1.5x, origin at the image's lower-left corner. Start, goal and the four people's
# routes are the reference's (its examples/test.py); a long wall stands between
# start and goal. The map is not shipped: keti4floor.yaml comes from the maps/ folder
# of https://github.com/leekwoon/hrl-nav (MIT licence); point --map-path or
# HRLNAV_MAP_PATH at it.
name: paper-corridor
map:
  file: keti4floor.yaml
  origin: [0.0, 0.0]
  resolution_scale: 1.5
robot:
  start: [10.0, 23.4, 0.0]
  goal: [16.2, 40.0]
  goal_tolerance: 1.0
humans:
  - {start: [30.0, 19.0], goal: [10.0, 23.4]}
  - {start: [28.0, 19.0], goal: [16.2, 40.0]}
  - {start: [16.2, 40.0], goal: [10.0, 23.4]}
  - {start: [34.0, 35.5], goal: [20.7, 20.5]}
max_steps: 1000
