# The paper's shopping mall (world (c)): the ATC mall SLAM map, passages widened
# 1.2x, origin at the image's lower-left corner. Start, goal and the eight people's
# routes are the reference's (its examples/test.py). The map is not shipped:
# atc.yaml comes from the maps/ folder of https://github.com/leekwoon/hrl-nav (MIT
# licence); point --map-path or HRLNAV_MAP_PATH at it.
name: paper-mall
map:
  file: atc.yaml
  origin: [0.0, 0.0]
  resolution_scale: 1.2
robot:
  start: [116.4, 24.0, 3.14159265]
  goal: [71.0, 52.4]
  goal_tolerance: 1.0
humans:
  - {start: [84.0, 40.8], goal: [124.3, 20.6]}
  - {start: [91.6, 34.3], goal: [132.1, 18.0]}
  - {start: [89.5, 36.2], goal: [113.0, 25.2]}
  - {start: [79.8, 47.6], goal: [127.2, 23.1]}
  - {start: [100.0, 29.0], goal: [127.5, 22.0]}
  - {start: [89.0, 39.3], goal: [120.5, 20.4]}
  - {start: [110.2, 25.0], goal: [69.0, 54.3]}
  - {start: [102.4, 26.5], goal: [59.6, 55.1]}
max_steps: 1000
