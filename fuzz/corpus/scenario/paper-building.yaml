# The paper's building (world (b)): the ASL office floor (asl_office_j), passages
# widened 2x, origin at the image's lower-left corner. Start, goal and the nine
# people's routes are the reference's (its examples/test.py). The map is not
# shipped: asl_office_j.yaml comes from the maps/ folder of
# https://github.com/leekwoon/hrl-nav (MIT licence); point --map-path or
# HRLNAV_MAP_PATH at it.
name: paper-building
map:
  file: asl_office_j.yaml
  origin: [0.0, 0.0]
  resolution_scale: 2.0
robot:
  start: [21.9, 16.0, 0.0]
  goal: [93.3, 30.0]
  goal_tolerance: 1.0
humans:
  - {start: [20.0, 20.0], goal: [46.6, 17.2]}
  - {start: [42.2, 24.5], goal: [18.1, 14.5]}
  - {start: [53.5, 19.6], goal: [20.6, 17.6]}
  - {start: [66.1, 20.5], goal: [18.1, 14.0]}
  - {start: [97.1, 24.5], goal: [42.1, 24.2]}
  - {start: [67.0, 34.2], goal: [96.8, 26.5]}
  - {start: [41.2, 30.8], goal: [97.7, 26.0]}
  - {start: [84.2, 22.3], goal: [41.7, 26.9]}  # reference: [84.2, 21.8], within 0.5 m of a wall here
  - {start: [63.0, 33.6], goal: [71.3, 20.2]}
max_steps: 1000
